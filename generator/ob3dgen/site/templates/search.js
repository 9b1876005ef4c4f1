// Search over names, tag values and doc text.  The index is embedded above,
// so the search works from file:// with no request.
(function () {
  "use strict";
  var input = document.getElementById("q");
  var list = document.getElementById("results");
  if (!input || !list || !window.OB3D_INDEX) { return; }
  function norm(s) { return String(s).toLowerCase(); }
  function search(q) {
    q = norm(q.trim());
    if (!q) { return []; }
    var hex = q.replace(/^0x/, "");
    var scored = [];
    window.OB3D_INDEX.forEach(function (item) {
      var name = norm(item.n), value = norm(item.v).replace(/^0x/, ""), doc = norm(item.d);
      var score = 0;
      if (name === q || (hex && value === hex)) { score = 3; }
      else if (name.indexOf(q) >= 0 || (hex.length >= 3 && value.indexOf(hex) >= 0)) { score = 2; }
      else if (doc.indexOf(q) >= 0) { score = 1; }
      if (score) { scored.push([score, item]); }
    });
    scored.sort(function (a, b) { return b[0] - a[0] || (a[1].n < b[1].n ? -1 : 1); });
    return scored.slice(0, 12).map(function (s) { return s[1]; });
  }
  input.addEventListener("input", function () {
    while (list.firstChild) { list.removeChild(list.firstChild); }
    search(input.value).forEach(function (item) {
      var li = document.createElement("li");
      var a = document.createElement("a");
      a.href = item.u;
      a.textContent = item.n + (item.v ? " " + item.v : "");
      li.appendChild(a);
      var kind = document.createElement("span");
      kind.className = "kind";
      kind.textContent = " " + item.k;
      li.appendChild(kind);
      list.appendChild(li);
    });
  });
}());
