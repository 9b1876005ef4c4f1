// What every page does once laid out.  A table wider than its column scrolls
// on its own (style.css) and is then a region the keyboard must reach: it takes
// a tab stop while it scrolls, and gives it up when a wider window shows it whole.
// The sidebar keeps below the sticky header, however many lines the header takes.
(function () {
  "use strict";
  function mark() {
    var header = document.querySelector("header.top");
    if (header) { document.documentElement.style.setProperty("--header", header.offsetHeight + "px"); }
    var tables = document.querySelectorAll("main table");
    for (var i = 0; i < tables.length; i++) {
      var t = tables[i];
      if (t.scrollWidth > t.clientWidth + 1) { t.setAttribute("tabindex", "0"); }
      else { t.removeAttribute("tabindex"); }
    }
  }
  mark();
  window.addEventListener("resize", mark);
  window.ob3dMarkTables = mark;  // for a page that shows a table later (the inspector's data inspector)
  // the sidebar opens at this page's own entry
  var bar = document.querySelector(".sidebar"), here = bar && bar.querySelector('[aria-current="page"]');
  if (here && bar.scrollHeight > bar.clientHeight) { bar.scrollTop = Math.max(0, here.offsetTop - bar.clientHeight / 3); }
}());
