// Search over every name (tags, chunks, fields, enum members, float kinds and
// variants, PREF variables, errata, messages), tag values and the prose.  The
// index is embedded above, so the search works from file:// with no request.
// Every word of the query must occur, in any order; results show where.
// A pasted error line finds its message, a PREF line its variable, a tag
// value (hex, or as four bytes) its tag or its family.  Keys: "/" goes to the
// search, Down and Up move through the results, Enter opens the first (or
// the one chosen), Escape clears.
(function () {
  "use strict";
  var input = document.getElementById("q");
  var list = document.getElementById("results");
  if (!input || !list || !window.OB3D_INDEX) { return; }
  var SHOWN = 20;  // results listed at once; the list scrolls, and says how many more matched
  function norm(s) { return String(s).toLowerCase(); }
  function words(q) { return norm(q).split(/[\s,;=]+/).filter(function (w) { return w.length > 0; }); }
  // The spec and the schema write British English; a reader may not.  A word
  // matches in either spelling.
  var SPELLINGS = [["colour", "color"], ["grey", "gray"], ["centre", "center"], ["metre", "meter"],
    ["behaviour", "behavior"], ["neighbour", "neighbor"], ["licence", "license"], ["favour", "favor"],
    ["normalis", "normaliz"], ["initialis", "initializ"], ["optimis", "optimiz"], ["organis", "organiz"],
    ["recognis", "recogniz"], ["analys", "analyz"], ["modell", "model"], ["labell", "label"]];
  function spellings(w) {
    var out = [w];
    SPELLINGS.forEach(function (pair) {
      for (var k = 0; k < 2; k++) {
        var from = pair[k], to = pair[1 - k];
        if (w.indexOf(from) >= 0 && (k === 0 || w.indexOf(pair[0]) < 0)) { out.push(w.replace(from, to)); }
      }
    });
    return out;
  }
  // A tag value as a reader pastes it: 0x00080001, 00080001, or bytes "00 08 00 01".
  function hexValue(q) {
    var t = q.trim();
    if (/^([0-9a-f]{2}[ ]){3}[0-9a-f]{2}$/i.test(t)) { return norm(t.replace(/ /g, "")); }
    if (/^(0x)?[0-9a-f]{8}$/i.test(t)) { return norm(t).replace(/^0x/, ""); }
    return null;
  }
  // A field's name is a common word (diffuse, cols): it ranks below the tags and
  // chunks that hold the word in their names.
  function score(item, alts, whole, hex) {
    var name = norm(item.n), value = norm(item.v).replace(/^0x/, ""), doc = norm(item.d);
    var field = item.k === "field" || item.k === "record count";
    if (!field && name === whole) { return 100; }
    if (hex && item.k === "tag" && value === hex) { return 100; }
    var total = 0;
    for (var i = 0; i < alts.length; i++) {
      var best = 0;
      alts[i].forEach(function (w) {
        var h = w.replace(/^0x/, ""), s = 0;
        if (name === w) { s = field ? 12 : 40; }
        else if (name.indexOf(w) === 0) { s = field ? 10 : 25; }
        else if (name.indexOf(w) >= 0) { s = field ? 8 : 15; }
        else if (h.length >= 3 && value.indexOf(h) >= 0) { s = 15; }
        else if (doc.indexOf(w) >= 0) { s = 3; }
        if (s > best) { best = s; }
      });
      if (!best) { return 0; }  // every word must occur somewhere
      total += best;
    }
    return total;
  }
  // A pasted line: an error line matches its message's pattern (the message
  // first, then the category, errata and chunks it names); NAME=VALUE is a
  // PREF line (the variable first, then the value).  Either is matched by the
  // names it holds, not by every word.
  function pasted(q) {
    var found = [];
    window.OB3D_INDEX.forEach(function (item) {
      if (item.p && new RegExp(item.p, "i").test(q)) { found.push([200 + item.l, item]); }
    });
    var pref = /^\s*([A-Za-z][A-Za-z0-9_]*)\s*=\s*(\S+)\s*$/.exec(q);
    if (!found.length && !pref) { return null; }
    var tokens = {};
    q.split(/[^A-Za-z0-9_-]+/).forEach(function (t) { if (t) { tokens[norm(t)] = true; } });
    window.OB3D_INDEX.forEach(function (item) {
      var name = norm(item.n);
      if (item.p || item.k === "field" || !tokens[name]) { return; }
      if (pref && name === norm(pref[1]) && item.k === "PREF variable") { found.push([300, item]); }
      else { found.push([item.k === "error category" ? 150 : 100, item]); }
    });
    return found;
  }
  function search(q) {
    var ws = words(q);
    if (!ws.length) { return []; }
    var scored = pasted(q);
    if (!scored || !scored.length) {
      var whole = norm(q.trim()), hex = hexValue(q), alts = hex ? [[hex]] : ws.map(spellings);
      scored = [];
      window.OB3D_INDEX.forEach(function (item) {
        var s = score(item, alts, whole, hex);
        if (s) { scored.push([s, item]); }
      });
      if (hex && !scored.some(function (s) { return s[0] === 100; })) {
        // no tag has the value: the base below it, in its family, says where it would be
        var v = parseInt(hex, 16), base = null;
        window.OB3D_INDEX.forEach(function (item) {
          var b = item.k === "tag base" ? parseInt(item.v, 16) : NaN;
          if (b <= v && b >>> 16 === v >>> 16 && (!base || b > parseInt(base.v, 16))) { base = item; }
          if (item.k === "reserved range" && parseInt(item.v, 16) <= v && v <= parseInt(item.e, 16)) {
            scored.push([95, item]);
          }
        });
        if (base) {
          var offset = "0x" + (v - parseInt(base.v, 16)).toString(16);
          scored.push([90, {n: base.n, v: base.v, k: "tag base", u: base.u,
            d: "No tag has the value 0x" + hex + ": it is " + base.n + " + " + offset + ". " + base.d}]);
        }
      }
    }
    scored.sort(function (a, b) { return b[0] - a[0] || (a[1].n < b[1].n ? -1 : a[1].n > b[1].n ? 1 : 0); });
    return scored.map(function (s) { return s[1]; });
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
  function note(text, cls) {
    var li = document.createElement("li");
    li.className = cls;
    li.textContent = text;
    list.appendChild(li);
  }
  function show() {
    while (list.firstChild) { list.removeChild(list.firstChild); }
    if (!input.value.trim()) { return; }
    var ws = [];
    words(input.value).forEach(function (w) { ws = ws.concat(spellings(w)); });
    var found = search(input.value);
    if (!found.length) { note("No matches for \u201c" + input.value.trim() + "\u201d", "none"); return; }
    found.slice(0, SHOWN).forEach(function (item) {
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
    if (found.length > SHOWN) { note((found.length - SHOWN) + " more: add a word to narrow the search", "more"); }
    // the list ends within the window, wherever the header put the box, and scrolls
    list.style.maxHeight = Math.max(120, window.innerHeight - list.getBoundingClientRect().top - 8) + "px";
  }
  function links() { return Array.prototype.slice.call(list.querySelectorAll("a")); }
  input.addEventListener("input", show);
  // "/" anywhere but in a text box goes to the search, as on most documentation sites
  document.addEventListener("keydown", function (e) {
    var t = e.target, typing = t && (t.tagName === "INPUT" || t.tagName === "TEXTAREA" || t.isContentEditable);
    if (e.key === "/" && !typing && !e.ctrlKey && !e.metaKey && !e.altKey) { e.preventDefault(); input.focus(); }
  });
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
