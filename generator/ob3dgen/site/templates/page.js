// What every page does once laid out.  A table wider than its column scrolls
// on its own (style.css) and is then a region the keyboard must reach: it takes
// a tab stop while it scrolls, and gives it up when a wider window shows it whole.
(function () {
  "use strict";
  function mark() {
    var tables = document.querySelectorAll("main table");
    for (var i = 0; i < tables.length; i++) {
      var t = tables[i];
      if (t.scrollWidth > t.clientWidth + 1) { t.setAttribute("tabindex", "0"); }
      else { t.removeAttribute("tabindex"); }
    }
  }
  mark();
  window.addEventListener("resize", mark);
}());
