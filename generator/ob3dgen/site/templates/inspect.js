// The inspector: open or drop a file, and it is decoded here, in the browser,
// by the generated TypeScript codec (ob3d-codec.js, the global OB3D), offline.
// It shows the chunk/record/tag tree, the bytes annotated field by field (each
// range linked to its schema page), the OB3D-JSON with a download, and the
// validation findings; for a broken file, the error with its byte marked.
// Schema-independent: what it knows of the format is OB3D_LAYOUT
// (inspect-layout.js, made from the schema like every page).
(function () {
  "use strict";
  var L = window.OB3D_LAYOUT;
  var ROW = 22; // px: one line of the hex view
  var TALL = 1 << 24; // px: the tallest the hex view's scroll area is made
  var SLICE_MS = 30; // decode in slices this long, so the page stays responsive
  var PAGE = 50; // records shown at a time in the tree
  var JSON_SHOWN = 1 << 18; // characters of OB3D-JSON shown (all of it is downloadable)
  var FINDINGS_SHOWN = 1000; // findings drawn as list items; the rest are counted
  var CHUNKS_PAGE = 1000; // chunk nodes put in the tree at a time: a tree of every chunk was laid out again
  // after each slice of the decode, which made a file of many small chunks quadratic
  var VALIDATE_AT_ONCE = 4 << 20; // bytes: a larger file is validated when asked
  var $ = function (id) { return document.getElementById(id); };
  var run = 0; // which file is being shown; an older run stops when a newer starts

  function el(tag, cls, text) {
    var e = document.createElement(tag);
    if (cls) e.className = cls;
    if (text !== undefined) e.textContent = text;
    return e;
  }
  // A reference page opens beside the inspector, in one tab kept for them all, so
  // reading about a field never loses the file being inspected.
  function link(href, text) {
    var a = el("a", "", text);
    a.href = href;
    a.target = "ob3d-reference";
    a.rel = "noopener";
    return a;
  }
  function hex2(b) { return (b < 16 ? "0" : "") + b.toString(16); }
  function later(f) { setTimeout(f, 0); }

  // ---------------------------------------------------------------- values

  function shortest32(x) {
    for (var p = 1; p <= 9; p++) {
      var s = Number(x.toPrecision(p));
      if (Math.fround(s) === x) return String(s);
    }
    return String(x);
  }
  function floatText(v) {
    if (v instanceof OB3D.CharString) return JSON.stringify(v.text) + (v.value === null ? " (not a number)" : "");
    if (v instanceof OB3D.IeeeSingle) return shortest32(v.value);
    if (v instanceof OB3D.UInt8 || v instanceof OB3D.UInt16 || v instanceof OB3D.UInt32) return String(v.n);
    return String(v.value);
  }
  function enumText(name, n) {
    var e = L.enums[name];
    if (!e) return String(n);
    if (e.kind === "flags") {
      var names = [];
      Object.keys(e.values).forEach(function (k) { if (Number(k) !== 0 && (n & Number(k)) === Number(k)) names.push(e.values[k]); });
      return "0x" + (n >>> 0).toString(16).padStart(8, "0") + (names.length ? " " + names.join(" | ") : "");
    }
    return e.values[String(n)] !== undefined ? e.values[String(n)] + " (" + n + ")" : n + " (no name)";
  }
  function valueText(f, v) {
    if (Array.isArray(v)) {
      var shown = v.slice(0, 12).map(function (x) { return f.kind === "float" ? floatText(x) : String(x); });
      return "[" + shown.join(", ") + (v.length > 12 ? ", … " + v.length + " in all" : "") + "]";
    }
    if (f.kind === "text") return JSON.stringify(v);
    if (f.kind === "float") return floatText(v);
    return f.enum ? enumText(f.enum, v) : String(v);
  }

  // ---------------------------------------------------------------- the tree

  function fieldItems(parent, fields, obj) {
    fields.forEach(function (f) {
      if (f.prop === null) return; // a length or count: the data says it
      if (f.kind === "tags") {
        var tags = obj[f.prop];
        var li = el("li");
        li.appendChild(el("span", "name", f.name + " (" + tags.length + ")"));
        var ul = el("ul");
        tags.forEach(function (t) { ul.appendChild(tagItem(t)); });
        li.appendChild(ul);
        parent.appendChild(li);
        return;
      }
      var item = el("li");
      item.appendChild(el("span", "name", f.name + " = "));
      item.appendChild(el("span", "value", valueText(f, obj[f.prop])));
      parent.appendChild(item);
    });
  }
  var tagByName = {};
  Object.keys(L.tags).forEach(function (v) { tagByName[L.tags[v].name] = L.tags[v]; });
  function tagItem(t) {
    var info = tagByName[t.tag];
    var li = el("li", "tag");
    li.appendChild(link(info.href, t.tag));
    var ul = el("ul");
    fieldItems(ul, info.fields, t);
    if (ul.childNodes.length) li.appendChild(ul);
    return li;
  }
  // What names a record, for its summary: the first text its tags hold (a name, in
  // OB3D's case), cut short; "" when none has one.
  function recordName(info, r) {
    var list = info.fields.filter(function (f) { return f.kind === "tags"; })[0];
    var tags = list ? r[list.prop] || [] : [];
    for (var i = 0; i < tags.length; i++) {
      var t = tagByName[tags[i].tag];
      var text = t ? t.fields.filter(function (f) { return f.kind === "text" && f.prop !== null; })[0] : null;
      if (text && typeof tags[i][text.prop] === "string") {
        var v = tags[i][text.prop];
        return t.name + " " + JSON.stringify(v.length > 40 ? v.slice(0, 40) + "…" : v);
      }
    }
    return "";
  }
  function recordsInto(box, c, info, from, index) {
    var upto = Math.min(c.records.length, from + PAGE);
    for (var i = from; i < upto; i++) {
      var d = el("details", "record");
      var named = recordName(info, c.records[i]);
      var s = el("summary", "", "record " + i);
      if (named) s.appendChild(el("span", "note", ": " + named));
      d.appendChild(s);
      (function (d, r, ri) {
        d.addEventListener("toggle", function (e) {
          if (d.open && d.childNodes.length === 1) {
            var ul = el("ul");
            fieldItems(ul, info.fields, r);
            d.appendChild(ul);
          }
          if (d.open && treeOpened && !quietly(d, e)) treeOpened(index, ri);
        });
      })(d, c.records[i], i);
      box.appendChild(d);
    }
    if (upto < c.records.length) {
      var more = el("button", "more", "Show records " + upto + "–" + Math.min(c.records.length, upto + PAGE) + " of " + c.records.length);
      more.type = "button";
      more.addEventListener("click", function () {
        more.remove();
        recordsInto(box, c, info, upto, index);
        var next = box.querySelectorAll("details.record")[upto];
        if (next) next.querySelector("summary").focus();
      });
      box.appendChild(more);
    }
  }
  function chunkNode(c, index) {
    var d = el("details", "chunk");
    var s = el("summary");
    var info = "raw" in c ? null : L.chunks[c.id];
    s.appendChild(el("span", "", index + ": "));
    s.appendChild(info ? link(info.href, c.id) : el("span", "", JSON.stringify(c.id)));
    var note = el("span", "note");
    s.appendChild(note);
    d.appendChild(s);
    var body = el("div", "chunk-body");
    d.appendChild(body);
    function fill() {
      note.textContent = info === null ? " kept verbatim, " + c.raw.length + " bytes" : info.layout === "counted" ? " " + c.records.length + " records" : "";
    }
    fill();
    d.addEventListener("toggle", function (e) {
      if (d.open && treeOpened && !quietly(d, e)) treeOpened(index, -1);
      if (!d.open || body.childNodes.length) return;
      if (info === null) body.appendChild(el("p", "", "Unknown to the schema: its bytes are kept and written back as they are (R3)."));
      else if (info.layout === "counted") recordsInto(body, c, info, 0, index);
      else {
        var ul = el("ul");
        fieldItems(ul, info.fields, c);
        body.appendChild(ul);
      }
    });
    return { node: d, refresh: fill };
  }

  // ---------------------------------------------------------------- the byte walk

  function u(buf, at, size) {
    var v = 0;
    for (var k = 0; k < size; k++) v = v * 256 + buf[at + k];
    return v;
  }
  function evaluate(e, state, local) {
    if (typeof e === "number") return e;
    if (e[0] === "ctx") return state[e[1]];
    if (e[0] === "field") return local[e[1]];
    var a = evaluate(e[1], state, local), b = evaluate(e[2], state, local);
    if (a === null || a === undefined || b === null || b === undefined) return null;
    return e[0] === "+" ? a + b : a * b;
  }
  // The variant of each float kind: the codec's own reading of the PREF chunk.
  function prefVariants(settings) {
    var out = {};
    Object.keys(L.kinds).forEach(function (k) {
      var kind = L.kinds[k];
      out[k] = kind.variants[settings.values.get(kind.pref)] || kind.variants[kind.default];
    });
    return out;
  }

  // Every byte range of a valid file, in order: [start, end, label, href].
  // Items marked {mark: [chunk, record, pos]} are where a record starts (not ranges).
  function* spans(buf, heads, variants, fromChunk, fromRecord, fromPos) {
    if (fromChunk === 0 && fromRecord < 0) {
      yield [0, 4, "FORM", "container.html#container"];
      yield [4, 8, "ckSize " + u(buf, 4, 4), "container.html#container"];
      yield [8, 12, "form type " + L.form.type, "container.html#container"];
    }
    for (var ci = fromChunk; ci < heads.length; ci++) {
      var h = heads[ci], info = L.chunks[h.id];
      var href = info ? info.href : "json.html#raw";
      var resume = ci === fromChunk && fromRecord >= 0;
      // a place to start again from, as at each record: a file of many small chunks has few records
      if (ci > fromChunk || fromRecord < 0) yield { mark: [ci, -1, 0] };
      if (!resume) {
        yield [h.at, h.at + 4, "chunk " + ci + " " + h.id, href];
        yield [h.at + 4, h.at + 8, "ckSize " + h.size, "container.html#container"];
      }
      if (!info) {
        yield [h.body, h.body + h.size, "unknown chunk data, kept verbatim (R3)", "errata.html#R3"];
      } else if (info.layout === "counted") {
        var pos = h.body, count = u(buf, pos, info.countSize), first = 0;
        if (resume) {
          pos = fromPos;
          first = fromRecord;
        } else {
          yield [pos, pos + info.countSize, info.countName + " " + count, href + "#record"];
          pos += info.countSize;
        }
        for (var ri = first; ri < count; ri++) {
          yield { mark: [ci, ri, pos] };
          var out = [];
          pos = fields(buf, variants, info.fields, pos, Object.assign({}, L.state), href + "#record", "record " + ri + ": ", out);
          for (var k = 0; k < out.length; k++) yield out[k];
        }
      } else {
        var single = [];
        fields(buf, variants, info.fields, h.body, Object.assign({}, L.state), href + "#record", "", single);
        for (var j = 0; j < single.length; j++) yield single[j];
      }
      if (h.size & 1) yield [h.body + h.size, h.body + h.size + 1, "pad byte (R1)", "errata.html#R1"];
    }
  }
  function fields(buf, variants, list, pos, state, href, prefix, out) {
    var local = {};
    list.forEach(function (f) {
      var start = pos;
      if (f.kind === "tags") {
        var n = u(buf, pos, f.size);
        out.push([pos, pos + f.size, prefix + f.name + " count " + n, href]);
        pos += f.size;
        prefix = "";
        for (var i = 0; i < n; i++) {
          var value = u(buf, pos, 4), tag = L.tags[String(value)];
          out.push([pos, pos + 4, "tag " + tag.name + " (0x" + value.toString(16).padStart(8, "0") + ")", tag.href]);
          pos = fields(buf, variants, tag.fields, pos + 4, state, tag.href + "#fields", "", out);
        }
        return;
      }
      var n1 = f.count === undefined ? 1 : evaluate(f.count, state, local);
      if (f.kind === "float") {
        var v = variants[f.floatKind];
        for (var k = 0; k < n1; k++) {
          var size = v.size ? v.size : 2 + u(buf, pos, 2);
          var name = f.count === undefined ? f.name : f.name + "[" + k + "]";
          out.push([pos, pos + size, prefix + name + " (" + f.floatKind + " " + v.encoding + ")", href]);
          prefix = "";
          pos += size;
        }
        return;
      }
      if (f.kind === "text") pos += n1;
      else {
        if (f.count === undefined) local[f.name] = f.signed ? (u(buf, pos, f.size) << (32 - 8 * f.size)) >> (32 - 8 * f.size) : u(buf, pos, f.size);
        pos += n1 * f.size;
      }
      (f.sets || []).forEach(function (s) { state[s] = local[f.name]; });
      var shown = f.name in local ? " = " + (f.enum ? enumText(f.enum, local[f.name]) : local[f.name]) : "";
      out.push([start, pos, prefix + f.name + " (" + f.what + ")" + shown, href]);
      prefix = "";
    });
    return pos;
  }

  // ---------------------------------------------------------------- the hex view

  // A virtual list: only the rows on screen exist in the page, so a file of
  // millions of ranges scrolls as one of ten.
  function HexView(box, count, row) {
    var spacer = el("div", "hex-spacer");
    box.innerHTML = "";
    box.appendChild(spacer);
    var self = { count: count, total: 0, highlight: -1 };
    // Browsers cap an element's height (Chromium near 2**25 px): beyond TALL the
    // scroll position stands for a row in proportion, not row for row.
    function factor() {
      var want = self.count * ROW, have = Math.min(want, TALL), ch = box.clientHeight;
      return want > have && have > ch ? (want - ch) / (have - ch) : 1;
    }
    function draw() {
      spacer.style.height = Math.min(self.count * ROW, TALL) + "px";
      var at = (box.scrollTop * factor()) / ROW; // the row at the top of the screen
      var first = Math.max(0, Math.floor(at) - 5);
      var last = Math.min(self.count, first + Math.ceil(box.clientHeight / ROW) + 10);
      // the rows are made again on every scroll: a row's link the keyboard is on is
      // remade focused, or Tab past the drawn rows dropped the focus (after ~18 rows)
      var held = document.activeElement, was = -1;
      if (held && spacer.contains(held) && held.closest(".hex-row")) was = Number(held.closest(".hex-row").dataset.i);
      while (spacer.firstChild) spacer.removeChild(spacer.firstChild);
      var rows = row(first, last);
      rows.forEach(function (r, k) {
        r.style.top = box.scrollTop + (first + k - at) * ROW + "px";
        r.dataset.i = String(first + k);
        if (first + k === self.highlight) r.classList.add("at");
        spacer.appendChild(r);
        if (first + k === was) {
          var again = r.querySelector("a");
          if (again) again.focus({ preventScroll: true });
        }
      });
    }
    box.addEventListener("scroll", function () { window.requestAnimationFrame(draw); });
    self.draw = draw;
    self.scrollTo = function (i) {
      box.scrollTop = Math.max(0, (i * ROW - box.clientHeight / 3) / factor());
      draw();
    };
    return self;
  }
  function hexBytes(buf, start, end) {
    var s = "";
    for (var i = start; i < Math.min(end, start + 16); i++) s += (i > start ? " " : "") + hex2(buf[i]);
    return s + (end - start > 16 ? " … " + (end - start) + " bytes" : "");
  }
  function spanRow(buf, s) {
    var r = el("div", "hex-row");
    r.appendChild(el("code", "off", String(s[0])));
    r.appendChild(el("code", "bytes", hexBytes(buf, s[0], s[1])));
    r.appendChild(link(s[3], s[2]));
    return r;
  }
  // The ranges of a valid file, walked once to count them and to note where
  // records start, so that any row is found again by walking from the nearest note.
  function indexSpans(buf, heads, variants, token, done) {
    var it = spans(buf, heads, variants, 0, -1, 0);
    var notes = [[0, 0, -1, 0]], k = 0, lastNote = 0;
    function step() {
      if (token !== run) return;
      var until = performance.now() + SLICE_MS;
      for (;;) {
        var n = it.next();
        if (n.done) return done(k, notes, true);
        var s = n.value;
        if (s.mark) {
          if (k - lastNote >= 256) {
            notes.push([k, s.mark[0], s.mark[1], s.mark[2]]);
            lastNote = k;
          }
          continue;
        }
        k++;
        if ((k & 1023) === 0 && performance.now() > until) {
          done(k, notes, false);
          return later(step);
        }
      }
    }
    step();
  }
  // Where chunk ci, or its record ri, starts; and which chunk and record hold a byte; and
  // the byte range [start, end, label] holding it: each walked from the chunk's start.
  function chunkOf(heads, off) {
    var lo = 0, hi = heads.length - 1;  // the chunks stand in file order: the last at or before off
    while (lo < hi) {
      var mid = (lo + hi + 1) >> 1;
      if (heads[mid].at <= off) lo = mid;
      else hi = mid - 1;
    }
    var h = heads[lo];
    return h && off >= h.at && off < h.body + h.size + (h.size & 1) ? lo : -1;
  }
  function placeOf(buf, heads, variants, ci, ri) {
    if (ri < 0) return heads[ci] ? heads[ci].at : -1;
    var it = spans(buf, heads, variants, ci, -1, 0);
    for (var n = it.next(); !n.done; n = it.next()) {
      var m = n.value.mark;
      if (m && m[0] !== ci) break;
      if (m && m[1] === ri) return m[2];
    }
    return -1;
  }
  function whereIs(buf, heads, variants, off) {
    var ci = chunkOf(heads, off), ri = -1;
    if (ci < 0) return null;
    var it = spans(buf, heads, variants, ci, -1, 0);
    for (var n = it.next(); !n.done; n = it.next()) {
      var m = n.value.mark;
      if (m && m[0] !== ci) break;
      if (m && m[1] >= 0 && m[2] <= off) ri = m[1];
      if (!m && n.value[0] > off) break;
    }
    return [ci, ri];
  }
  function spanOf(buf, heads, variants, off) {
    var ci = chunkOf(heads, off);
    var it = spans(buf, heads, variants, ci < 0 ? 0 : ci, -1, 0);
    for (var n = it.next(); !n.done; n = it.next()) {
      if (n.value.mark) continue;
      if (n.value[0] <= off && off < n.value[1]) return n.value;
    }
    return [off, off + 1, "byte " + off];
  }

  // The index of the range holding byte `off`: from the last note at or before it, walked.
  function spanAt(buf, heads, variants, notes, off) {
    var lo = 0, hi = notes.length - 1;
    while (lo < hi) {
      var mid = (lo + hi + 1) >> 1;
      if (notes[mid][3] <= off) lo = mid;
      else hi = mid - 1;
    }
    var note = notes[lo], k = note[0], last = k;
    var it = spans(buf, heads, variants, note[1], note[2], note[3]);
    for (var n = it.next(); !n.done; n = it.next()) {
      if (n.value.mark) continue;
      if (n.value[0] > off) break;
      last = k;
      if (off < n.value[1]) return k;
      k++;
    }
    return last;
  }
  function spansFrom(buf, heads, variants, notes, first, last) {
    var lo = 0, hi = notes.length - 1;
    while (lo < hi) {
      var mid = (lo + hi + 1) >> 1;
      if (notes[mid][0] <= first) lo = mid;
      else hi = mid - 1;
    }
    var note = notes[lo], k = note[0], out = [];
    var it = spans(buf, heads, variants, note[1], note[2], note[3]);
    for (var n = it.next(); !n.done && k < last; n = it.next()) {
      if (n.value.mark) continue;
      if (k >= first) out.push(n.value);
      k++;
    }
    return out;
  }
  // Sixteen bytes a line with their ASCII beside them, the byte an error names
  // marked with what it says; an error past the last byte (the file ends where a
  // field wanted more) marks the last byte, which is where the file stops short.
  function rawRows(buf, mark, why) {
    var shown = mark >= buf.length ? buf.length - 1 : mark;
    return function (first, last) {
      var rows = [];
      for (var line = first; line < last; line++) {
        var r = el("div", "hex-row"), at = line * 16;
        r.appendChild(el("code", "off", String(at)));
        var bytes = el("code", "bytes"), text = "";
        for (var i = at; i < Math.min(buf.length, at + 16); i++) {
          var b = el(i === shown ? "mark" : "span", "", hex2(buf[i]));
          if (i === mark) b.id = "error-byte";
          if (i === shown) b.dataset.error = shown === mark ? why : "the file ends here: " + why;
          bytes.appendChild(b);
          bytes.appendChild(document.createTextNode(" "));
          text += buf[i] >= 0x20 && buf[i] < 0x7f ? String.fromCharCode(buf[i]) : ".";
        }
        r.appendChild(bytes);
        r.appendChild(el("code", "ascii", text));
        rows.push(r);
      }
      return rows;
    };
  }

  // ---------------------------------------------------------------- OB3D-JSON

  // The canonical text in pieces (a record a piece), made in slices; done(pieces).
  function jsonPieces(doc, token, done) {
    var pieces = ['{"format":"' + OB3D.FORMAT + '","chunks":['];
    var ci = 0, ri = -1;
    function step() {
      if (token !== run) return;
      var until = performance.now() + SLICE_MS;
      for (var n = 0; ci < doc.chunks.length; n++) {
        if ((n & 1023) === 1023 && performance.now() > until) return later(step);
        var c = doc.chunks[ci];
        var counted = !("raw" in c) && L.chunks[c.id].layout === "counted";
        if (ri < 0) {
          pieces.push(ci ? ",\n" : "\n");
          if (!counted) {
            pieces.push(OB3D.chunkToJson(c));
            ci++;
            continue;
          }
          pieces.push('{"id":' + JSON.stringify(c.id) + ',"records":[');
          ri = 0;
        }
        if (ri < c.records.length) {
          pieces.push((ri ? ",\n" : "\n") + OB3D.recordToJson(c.id, c.records[ri]));
          ri++;
          continue;
        }
        pieces.push(c.records.length ? "\n]}" : "]}");
        ci++;
        ri = -1;
      }
      pieces.push(doc.chunks.length ? "\n]}\n" : "]}\n");
      done(pieces);
    }
    step();
  }

  // Each finding with a button to its bytes (and so to its node in the tree); each
  // chunk of the tree says how many findings stand in it.
  function validateInto(doc, heads) {
    var list = $("findings");
    list.innerHTML = "";
    var findings = OB3D.validate(doc);
    if (!findings.length) list.appendChild(el("li", "", "No findings: every index, presence and order rule holds."));
    // a few thousand lines are what a reader reads; hundreds of thousands of list items
    // froze the page for half a minute, so the rest is counted, not drawn
    var shown = document.createDocumentFragment();
    findings.slice(0, FINDINGS_SHOWN).forEach(function (f) {
      var li = el("li", f.severity);
      li.appendChild(el("span", "line", String(f)));
      var go = el("button", "to-bytes", "its bytes");
      go.type = "button";
      go.addEventListener("click", function () {
        if (selectBytes) selectBytes(f.offset); else goTo(String(f.offset));
      });
      li.appendChild(document.createTextNode(" "));
      li.appendChild(go);
      shown.appendChild(li);
    });
    var per = {};
    findings.forEach(function (f) { var ci = chunkOf(heads, f.offset); if (ci >= 0) per[ci] = (per[ci] || 0) + 1; });
    var chunks = document.querySelectorAll("#tree details.chunk > summary");
    Object.keys(per).forEach(function (ci) {
      if (chunks[ci]) chunks[ci].appendChild(el("span", "findings-note", " · " + per[ci] + (per[ci] === 1 ? " finding" : " findings")));
    });
    if (findings.length > FINDINGS_SHOWN) {
      shown.appendChild(el("li", "more", "… and " + (findings.length - FINDINGS_SHOWN) + " more: `ob3d validate FILE` lists them all."));
    }
    list.appendChild(shown);
    return findings.length;
  }

  // ---------------------------------------------------------------- a file

  function status(text) { $("status").textContent = text; }

  // What `ob3d info` says first of a file: its size and chunks, the records of each
  // kind of chunk, and the PREF settings its floats are read with.
  function summary(name, buf, doc, settings) {
    var counts = new Map();
    doc.chunks.forEach(function (c) {
      var n = c.records ? c.records.length : 1;
      counts.set(c.id, (counts.get(c.id) || 0) + n);
    });
    var parts = [];
    counts.forEach(function (n, id) {
      var info = L.chunks[id];
      parts.push(info && info.layout === "counted" ? id + " " + n + " record" + (n === 1 ? "" : "s") : id);
    });
    var prefs = {}, chosen = L.kindOrder.map(function (k) {
      var kind = L.kinds[k], given = settings.values.get(kind.pref);
      prefs[kind.pref] = true;
      return kind.pref + "=" + (given !== undefined && kind.variants[given] ? given : kind.default);
    });
    settings.values.forEach(function (v, k) { if (!prefs[k]) chosen.push(k + "=" + v); });
    var hasPref = doc.chunks.some(function (c) { return c.id === L.pref; });
    return [
      name + ": FORM " + L.form.type + ", " + buf.length + " bytes, " + doc.chunks.length + " chunks",
      "  chunks: " + (parts.join(", ") || "none"),
      "  settings: " + chosen.join(", ") + (hasPref ? "" : " (no " + L.pref + " chunk: the defaults)"),
    ];
  }

  // The file shown is kept for this tab's session (when small enough to be kept),
  // so that Back, or a reload, shows it again rather than an empty page.
  var KEPT_MAX = 4 << 20;  // bytes
  function keep(name, buf) {
    try {
      if (buf.length > KEPT_MAX) { window.sessionStorage.removeItem("ob3d-inspect"); return; }
      var bin = "";
      for (var i = 0; i < buf.length; i += 8192) bin += String.fromCharCode.apply(null, buf.subarray(i, i + 8192));
      window.sessionStorage.setItem("ob3d-inspect", JSON.stringify({ name: name, bytes: window.btoa(bin) }));
    } catch (e) { /* storage full or refused: the file is simply not kept */ }
  }
  function fromBase64(text) {  // the bytes, or null where the text is not base64
    var bin;
    try { bin = window.atob(text); } catch (e) { return null; }
    var buf = new Uint8Array(bin.length);
    for (var i = 0; i < bin.length; i++) buf[i] = bin.charCodeAt(i);
    return buf;
  }
  function kept() {
    var held;
    try { held = JSON.parse(window.sessionStorage.getItem("ob3d-inspect") || "null"); } catch (e) { held = null; }
    if (!held || typeof held.name !== "string" || typeof held.bytes !== "string" || held.bytes.length > LINKED_MAX * 6) return false;
    var buf = fromBase64(held.bytes);
    if (buf === null) return false;
    show(held.name.slice(0, 200), buf);
    return true;
  }

  // What the error line means, linked: its category's entry in the catalog, and the
  // errata its message cites ("(R17)").
  function explain(e) {
    var box = $("error-links");
    box.textContent = "";
    box.appendChild(document.createTextNode("The category: "));
    box.appendChild(link("messages.html#category-" + encodeURIComponent(e.category), e.category));
    var cited = e.message.match(/\(R[0-9]+[a-z]?\)/g) || [];
    cited.forEach(function (c, k) {
      var rid = c.slice(1, -1);
      box.appendChild(document.createTextNode(k === 0 ? "; the erratum it cites: " : ", "));
      box.appendChild(link("errata.html#" + rid, rid));
    });
    box.appendChild(document.createTextNode("."));
  }

  var last = null;  // the file shown, shown again when the lenient box changes
  function show(name, buf) {
    last = [name, buf];
    keep(name, buf);
    located = null;
    foundAt = -1;
    treeOpened = null;
    selectBytes = null;
    said("");
    $("data-inspector").hidden = true;
    var token = ++run;
    var started = performance.now();
    document.body.dataset.state = "decoding";
    ["tree", "findings", "json", "summary"].forEach(function (id) { $(id).innerHTML = ""; });
    $("error").hidden = true;
    $("lenient-note").textContent = "";
    $("download").hidden = true;
    $("inspection").hidden = false;
    status("Decoding " + name + " (" + buf.length + " bytes)…");
    var doc = { chunks: [] }, nodes = [], current = null, items = null;
    var heads = []; // where each chunk stands, as the stream met it
    var settings = OB3D.DEFAULT_SETTINGS;
    try {
      items = OB3D.stream(buf);
    } catch (e) {
      return failed(e);
    }
    function failed(e) {
      if (!(e instanceof OB3D.Ob3dError)) throw e;
      document.body.dataset.state = "error";
      $("error").hidden = false;
      $("error-line").textContent = e.message;
      explain(e);
      status(name + " is not a valid file.");
      if ($("lenient").checked) lenient();
      var mark = e.offset === null ? -1 : e.offset;
      var view = HexView($("hex"), Math.ceil(buf.length / 16), rawRows(buf, mark, e.message));
      located = { view: view, buf: buf, size: buf.length, row: function (off) { return Math.floor(off / 16); } };
      view.draw();
      if (mark >= 0) view.scrollTo(Math.floor(Math.min(mark, buf.length - 1) / 16));
      $("hex-note").textContent = mark >= buf.length
        ? "The bytes, sixteen to a line with their ASCII; the error is past the end, so the last byte is marked."
        : "The bytes, sixteen to a line with their ASCII; the error's offset is marked.";
    }
    // R17's lenient reading: a chunk that cannot be read is kept whole, as raw bytes,
    // and what follows it is read; shown as OB3D-JSON beside the strict error.
    function lenient() {
      var kept;
      try { kept = OB3D.decode(buf, { strict: false }); } catch (x) {
        if (!(x instanceof OB3D.Ob3dError)) throw x;
        $("lenient-note").textContent = "Read leniently too, it fails: " + x.message;
        return;
      }
      var raw = kept.chunks.filter(function (c) { return c.raw !== undefined; }).length;
      var text = OB3D.toJson(kept);
      $("inspection").hidden = false;
      $("json").textContent = text.length > JSON_SHOWN ? text.slice(0, JSON_SHOWN) + "\n…" : text;
      $("lenient-note").textContent = "Read leniently (R17): " + kept.chunks.length + " chunks, " + raw +
        " kept as raw bytes; their OB3D-JSON is below.";
    }
    function step() {
      if (token !== run) return;
      var until = performance.now() + SLICE_MS;
      try {
        for (var k = 0; ; k++) {
          var n = items.next();
          if (n.done) return decoded();
          var item = n.value;
          if (item.kind === "chunk") {
            var c = item.value !== null ? item.value : { id: item.id, records: [] };
            doc.chunks.push(c);
            heads.push({ at: item.offset, id: item.id, body: item.offset + 8, size: item.size });
            settings = item.settings;
            current = c;
            var made = chunkNode(c, item.index);
            nodes.push(made);
            if (nodes.length <= treeShown) $("tree").appendChild(made.node);
            if (nodes.length === 1) document.body.dataset.treeMs = String(Math.round(performance.now() - started));
          } else {
            current.records.push(item.record);
          }
          if ((k & 255) === 255 && performance.now() > until) break;
        }
      } catch (e) {
        return failed(e);
      }
      refresh();
      status("Decoding " + name + "… " + doc.chunks.length + " chunks so far");
      later(step);
    }
    // the nodes this slice made, and the one before them, whose records it may have added to:
    // refreshing every node each slice was quadratic in the chunks (184 s for 40,000)
    var refreshed = 0, treeShown = CHUNKS_PAGE, more = null;
    function refresh() {
      for (var i = Math.max(0, refreshed - 1); i < nodes.length; i++) nodes[i].refresh();
      refreshed = nodes.length;
      var left = nodes.length - treeShown;
      if (left > 0 && more === null) {
        more = el("button", "more-chunks", "");
        more.type = "button";
        more.addEventListener("click", function () {
          var page = document.createDocumentFragment(), first = treeShown;
          for (var k = treeShown; k < Math.min(nodes.length, treeShown + CHUNKS_PAGE); k++) page.appendChild(nodes[k].node);
          treeShown += CHUNKS_PAGE;
          $("tree").insertBefore(page, more);
          refresh();
          nodes[first].node.querySelector("summary").focus();
        });
        $("tree").appendChild(more);
      }
      if (more !== null) {
        more.hidden = left <= 0;
        more.textContent = "Show " + Math.min(left, CHUNKS_PAGE) + " more of the " + left + " chunks after these";
      }
    }
    function decoded() {
      refresh();
      $("summary").textContent = summary(name, buf, doc, settings).join("\n");
      if (!nodes.length) document.body.dataset.treeMs = String(Math.round(performance.now() - started));
      document.body.dataset.decodeMs = String(Math.round(performance.now() - started));
      status("Decoded " + name + ": " + doc.chunks.length + " chunks; writing its OB3D-JSON…");
      jsonPieces(doc, token, function (pieces) { written(pieces); });
    }
    function written(pieces) {
      var shown = "", total = 0;
      pieces.forEach(function (p) {
        total += p.length;
        if (shown.length < JSON_SHOWN) shown += p;
      });
      $("json").textContent = shown.length < total ? shown.slice(0, JSON_SHOWN) + "\n…" : shown;
      $("json-note").textContent = shown.length < total ? "The first " + JSON_SHOWN + " of " + total + " characters; the download holds all." : "";
      var dl = $("download");
      dl.hidden = false;
      dl.onclick = function () {
        var a = document.createElement("a");
        a.href = URL.createObjectURL(new Blob(pieces, { type: "application/json" }));
        a.download = name.replace(/\.[^.]*$/, "") + ".json";
        document.body.appendChild(a);
        a.click();
        a.remove();
      };
      // validation is one pass over the whole document: a large one waits to be asked
      var found = "";
      if (buf.length <= VALIDATE_AT_ONCE) {
        found = ", " + validateInto(doc, heads) + " findings";
      } else {
        var ask = el("button", "", "Validate (" + Math.round(buf.length / 1e6) + " MB: the page waits a few seconds)");
        ask.type = "button";
        ask.id = "validate";
        ask.addEventListener("click", function () { ask.remove(); validateInto(doc, heads); });
        var li = el("li");
        li.appendChild(ask);
        $("findings").appendChild(li);
      }
      var variants = prefVariants(settings);
      var view = null;
      indexSpans(buf, heads, variants, token, function (count, notes, complete) {
        if (view === null) view = HexView($("hex"), count, function (first, last) {
          return spansFrom(buf, heads, variants, notes, first, last).map(function (s) { return spanRow(buf, s); });
        });
        located = { view: view, buf: buf, size: buf.length, row: function (off) { return spanAt(buf, heads, variants, notes, off); },
          place: function (ci, ri) { return placeOf(buf, heads, variants, ci, ri); } };
        if (complete) {
          treeOpened = function (ci, ri) {
            var at = placeOf(buf, heads, variants, ci, ri);
            if (at < 0) return;
            goTo(String(at));
            said("Selected " + (ri < 0 ? "chunk " + ci + " " + heads[ci].id : "chunk " + ci + " " + heads[ci].id + ", record " + ri) +
              ": from byte " + at + " (0x" + at.toString(16) + ").");
          };
          selectBytes = function (off) {
            var span = spanOf(buf, heads, variants, off), where = whereIs(buf, heads, variants, off);
            goTo(String(off));
            var node = where ? selectInTree(where[0], where[1]) : null;
            said("Selected bytes " + span[0] + "–" + (span[1] - 1) + " (0x" + span[0].toString(16) + "–0x" + (span[1] - 1).toString(16) +
              "), " + (span[1] - span[0]) + " bytes: " + span[2] + (node ? "; in " + node : "") + ".");
          };
        }
        view.count = count;
        view.draw();
        $("hex-note").textContent = count + " byte ranges" + (complete ? "" : " so far") + ", each linked to the schema's page for it.";
        if (complete) {
          document.body.dataset.state = "done";
          status(name + ": " + doc.chunks.length + " chunks" + found + ".");
        }
      });
    }
    later(step);
  }

  // One selection for the tree and the bytes: opening a chunk or a record in the
  // tree marks its first byte range; clicking a byte range opens and marks its
  // chunk and record in the tree. The line under the bytes says what is selected.
  var treeOpened = null;  // (chunk, record or -1), set for a valid file once its bytes are walked
  var selectBytes = null;  // (offset), likewise
  // A node the bytes' selection opens does not select its first bytes in turn: its
  // toggle (the browser's, which comes later) is quiet, and so is the one sent at
  // once to fill the node in.
  function quietly(d, e) {
    if (!e.isTrusted) return true;
    var quiet = d.dataset.quiet === "1";
    delete d.dataset.quiet;
    return quiet;
  }
  function openQuietly(d) {
    if (!d.open) { d.dataset.quiet = "1"; d.open = true; }
    d.dispatchEvent(new Event("toggle"));
  }
  function selectInTree(ci, ri) {
    var prior = document.querySelectorAll("#tree .selected");
    for (var p = 0; p < prior.length; p++) { prior[p].classList.remove("selected"); prior[p].removeAttribute("aria-current"); }
    var chunk = document.querySelectorAll("#tree details.chunk")[ci];
    if (!chunk) return null;
    openQuietly(chunk);
    var target = chunk;
    if (ri >= 0) {
      var record = chunk.querySelectorAll("details.record")[ri];
      if (record) {
        openQuietly(record);
        target = record;
      }
    }
    var summary = target.querySelector("summary");
    summary.classList.add("selected");
    summary.setAttribute("aria-current", "true");
    summary.scrollIntoView({ block: "nearest" });
    return target === chunk ? "chunk " + ci : "chunk " + ci + ", record " + ri;
  }
  function said(text) { $("selection").textContent = text; }

  // Go to offset: decimal or 0x hex, as a hex dump or an error line gives it.
  var located = null;  // the bytes view of the file shown, and how to find a byte's row in it
  function goTo(text) {
    var t = text.trim(), off = /^0x[0-9a-f]+$/i.test(t) ? parseInt(t, 16) : /^[0-9]+$/.test(t) ? parseInt(t, 10) : NaN;
    if (located === null) { $("goto-note").textContent = "No file yet."; return; }
    // "chunk C" or "chunk C record R", as the tree and the selection line name them
    var named = /^chunk\s+(\d+)(?:\s*,?\s*record\s+(\d+))?$/i.exec(t);
    if (named && located.place) {
      var ci = Number(named[1]), ri = named[2] === undefined ? -1 : Number(named[2]);
      var at = located.place(ci, ri);
      if (at < 0) { $("goto-note").textContent = "The file has no " + t + "."; return; }
      goTo(String(at));
      selectInTree(ci, ri);
      $("goto-note").textContent = t + " starts at byte " + at + " (0x" + at.toString(16) + ").";
      return;
    }
    if (isNaN(off) || off >= located.size) {
      $("goto-note").textContent = "Give an offset from 0 to " + (located.size - 1) + ", in decimal or as 0x hex, or a chunk and record (chunk 1 record 0).";
      return;
    }
    var row = located.row(off);
    located.view.highlight = row;
    located.view.scrollTo(row);
    $("goto-note").textContent = "Byte " + off + " (0x" + off.toString(16) + ") is in the marked row.";
    inspectAt(located.buf, off);
  }

  // The data inspector: what the bytes at an offset read as, in every integer type
  // and every fixed-size float variant of the schema, big-endian; "" where they run
  // past the end.
  function readAt(buf, off, size, encoding, signed) {
    if (off + size > buf.length) return "";
    var d = new DataView(buf.buffer, buf.byteOffset + off, size);
    switch (encoding) {
      case "ieee-single": return shortest32(d.getFloat32(0));
      case "ieee-double": return String(d.getFloat64(0));
      case "m68k-extended": {
        var bits = 0n;
        for (var i = 0; i < 12; i++) bits = (bits << 8n) | BigInt(buf[off + i]);
        return String(OB3D.extendedToNumber(bits));
      }
      default: {
        var v = size === 1 ? (signed ? d.getInt8(0) : d.getUint8(0))
          : size === 2 ? (signed ? d.getInt16(0) : d.getUint16(0))
          : size === 4 ? (signed ? d.getInt32(0) : d.getUint32(0)) : null;
        return v === null ? "" : String(v);
      }
    }
  }
  function inspectAt(buf, off) {
    var body = $("data-inspector").querySelector("tbody");
    body.textContent = "";
    var rows = L.types.map(function (t) { return [t.name, readAt(buf, off, t.size, "int", t.signed)]; })
      .concat(L.variants.map(function (v) { return [v.name, readAt(buf, off, v.size, v.encoding, false)]; }));
    rows.forEach(function (r) {
      var tr = el("tr");
      tr.appendChild(el("th", "", r[0])).setAttribute("scope", "row");
      tr.appendChild(el("td", "", r[1] === "" ? "past the end" : r[1]));
      body.appendChild(tr);
    });
    $("data-inspector").hidden = false;
    $("data-inspector-caption").textContent = "At byte " + off + " (0x" + off.toString(16) + "), big-endian";
  }

  // Find: a tag by name, a 32-bit value (0x...), or bytes as a hex dump writes them
  // ("00 08 00 01"); each Find goes to the next place after the last one, then wraps.
  var foundAt = -1;
  function pattern(text) {
    var t = text.trim();
    function ulong(n) { return [n >>> 24, (n >>> 16) & 255, (n >>> 8) & 255, n & 255]; }
    if (tagByName[t]) return ulong(Number(Object.keys(L.tags).filter(function (k) { return L.tags[k].name === t; })[0]));
    if (/^0x[0-9a-f]{1,8}$/i.test(t)) return ulong(parseInt(t, 16));
    var pairs = t.replace(/\s+/g, "");
    if (pairs.length && pairs.length <= 64 && pairs.length % 2 === 0 && /^[0-9a-f]+$/i.test(pairs)) {
      var out = [];
      for (var i = 0; i < pairs.length; i += 2) out.push(parseInt(pairs.slice(i, i + 2), 16));
      return out;
    }
    return null;
  }
  function find(text) {
    var want = pattern(text);
    if (located === null) { $("goto-note").textContent = "No file yet."; return; }
    if (want === null) { $("goto-note").textContent = "Find a tag's name, a value as 0x hex, or bytes as hex pairs."; return; }
    var buf = located.buf;
    function at(start) {
      for (var i = start; i + want.length <= buf.length; i++) {
        var k = 0;
        while (k < want.length && buf[i + k] === want[k]) k++;
        if (k === want.length) return i;
      }
      return -1;
    }
    var hit = at(foundAt + 1);
    if (hit < 0) hit = at(0);
    if (hit < 0) { $("goto-note").textContent = "Not in the file: " + text.trim(); return; }
    foundAt = hit;
    goTo(String(hit));
    $("goto-note").textContent = "Found at byte " + hit + " (0x" + hit.toString(16) + "); Find again for the next.";
  }

  function open(file) {
    var reader = new FileReader();
    reader.onload = function () { show(file.name, new Uint8Array(reader.result)); };
    reader.onerror = function () { status("The browser could not read " + file.name + "."); };
    reader.readAsArrayBuffer(file);
  }

  document.addEventListener("DOMContentLoaded", function () {
    if (typeof OB3D === "undefined") {
      status("The codec script (ob3d-codec.js) is missing: the reference was built without TypeScript.");
      return;
    }
    $("file").addEventListener("change", function () { if (this.files.length) open(this.files[0]); });
    var drop = $("drop");
    ["dragenter", "dragover"].forEach(function (t) {
      drop.addEventListener(t, function (e) { e.preventDefault(); drop.classList.add("over"); });
    });
    ["dragleave", "drop"].forEach(function (t) {
      drop.addEventListener(t, function () { drop.classList.remove("over"); });
    });
    drop.addEventListener("drop", function (e) {
      e.preventDefault();
      if (e.dataTransfer.files.length) open(e.dataTransfer.files[0]);
    });
    $("lenient").addEventListener("change", function () {
      if (last !== null && document.body.dataset.state === "error") show(last[0], last[1]);
    });
    $("goto").addEventListener("submit", function (e) { e.preventDefault(); goTo($("goto-offset").value); });
    $("find").addEventListener("submit", function (e) { e.preventDefault(); find($("find-what").value); });
    $("hex").addEventListener("click", function (e) {
      var row = e.target.closest ? e.target.closest(".hex-row") : null;
      if (!row || e.target.closest("a") || !selectBytes) return;
      selectBytes(Number(row.querySelector(".off").textContent));
    });
    window.ob3dInspect = show; // for scripts and tests: show(name, Uint8Array)
    document.body.dataset.state = "ready";
    if (!linked()) kept();
    window.addEventListener("hashchange", linked);  // another example opened while here
  });

  // A file the address carries (the reference's worked examples link here so):
  // #name=N.ob3d&bytes=BASE64.  The address is input like any file: its length is
  // bounded before it is decoded, and what is not base64 is said, not thrown.
  var LINKED_MAX = 1 << 20;  // base64 characters: 768 KiB of file
  function linked() {
    var given = new URLSearchParams(window.location.hash.slice(1));
    var b64 = given.get("bytes");
    if (b64 === null) return false;
    var name = (given.get("name") || "linked.ob3d").slice(0, 200);
    if (b64.length > LINKED_MAX) { status("The address holds more than " + LINKED_MAX + " characters of file: open the file instead."); return true; }
    var buf = fromBase64(b64);
    if (buf === null) { status("The address's bytes are not base64: no file to show."); return true; }
    show(name, buf);
    return true;
  }
})();
