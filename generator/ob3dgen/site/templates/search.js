// Search over every name (tags, chunks, fields, enum members, float kinds and
// variants, PREF variables, errata, messages), tag values and the prose.  The
// index is embedded above, so the search works from file:// with no request.
// Every word of the query must occur, in any order; results show where.
// Keys: Down and Up move through the results, Enter opens the first (or the
// one chosen), Escape clears.
(function () {
  "use strict";
  var input = document.getElementById("q");
  var list = document.getElementById("results");
  if (!input || !list || !window.OB3D_INDEX) { return; }
  function norm(s) { return String(s).toLowerCase(); }
  function words(q) { return norm(q).split(/[\s,;]+/).filter(function (w) { return w.length > 0; }); }
  // A field's name is a common word (diffuse, cols): it ranks below the tags and
  // chunks that hold the word in their names.
  function score(item, ws, whole) {
    var name = norm(item.n), value = norm(item.v).replace(/^0x/, ""), doc = norm(item.d);
    var hex = whole.replace(/^0x/, ""), field = item.k === "field";
    if (!field && (name === whole || (hex.length >= 3 && value === hex))) { return 100; }
    var total = 0;
    for (var i = 0; i < ws.length; i++) {
      var w = ws[i], h = w.replace(/^0x/, "");
      if (name === w) { total += field ? 12 : 40; }
      else if (name.indexOf(w) === 0) { total += field ? 10 : 25; }
      else if (name.indexOf(w) >= 0) { total += field ? 8 : 15; }
      else if (h.length >= 3 && value.indexOf(h) >= 0) { total += 15; }
      else if (doc.indexOf(w) >= 0) { total += 3; }
      else { return 0; }  // every word must occur somewhere
    }
    return total;
  }
  function search(q) {
    var ws = words(q);
    if (!ws.length) { return []; }
    var whole = norm(q.trim());
    var scored = [];
    window.OB3D_INDEX.forEach(function (item) {
      var s = score(item, ws, whole);
      if (s) { scored.push([s, item]); }
    });
    scored.sort(function (a, b) { return b[0] - a[0] || (a[1].n < b[1].n ? -1 : a[1].n > b[1].n ? 1 : 0); });
    return scored.slice(0, 12).map(function (s) { return s[1]; });
  }
  // A piece of the prose around the first word it holds, the words marked.
  function snippet(doc, ws) {
    var low = norm(doc), at = -1;
    ws.forEach(function (w) { var i = low.indexOf(w); if (i >= 0 && (at < 0 || i < at)) { at = i; } });
    var start = at > 40 ? at - 40 : 0;
    var text = (start ? "…" : "") + doc.slice(start, start + 110) + (doc.length > start + 110 ? "…" : "");
    var span = document.createElement("span");
    span.className = "snippet";
    var pattern = new RegExp("(" + ws.map(function (w) { return w.replace(/[.*+?^${}()|[\]\\]/g, "\\$&"); }).join("|") + ")", "gi");
    text.split(pattern).forEach(function (part, k) {
      if (k % 2) { var m = document.createElement("mark"); m.textContent = part; span.appendChild(m); }
      else if (part) { span.appendChild(document.createTextNode(part)); }
    });
    return span;
  }
  function show() {
    while (list.firstChild) { list.removeChild(list.firstChild); }
    var ws = words(input.value);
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
      if (item.d) { li.appendChild(snippet(item.d, ws)); }
      list.appendChild(li);
    });
  }
  function links() { return Array.prototype.slice.call(list.querySelectorAll("a")); }
  input.addEventListener("input", show);
  input.addEventListener("keydown", function (e) {
    var all = links();
    if (e.key === "Enter" && all.length) { e.preventDefault(); window.location.href = all[0].href; }
    else if (e.key === "ArrowDown" && all.length) { e.preventDefault(); all[0].focus(); }
    else if (e.key === "Escape") { input.value = ""; show(); }
  });
  list.addEventListener("keydown", function (e) {
    var all = links(), at = all.indexOf(document.activeElement);
    if (e.key === "ArrowDown" && at < all.length - 1) { e.preventDefault(); all[at + 1].focus(); }
    else if (e.key === "ArrowUp") { e.preventDefault(); if (at > 0) { all[at - 1].focus(); } else { input.focus(); } }
    else if (e.key === "Escape") { input.focus(); }
  });
}());
