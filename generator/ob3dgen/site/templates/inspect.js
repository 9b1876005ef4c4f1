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
  var AT_ONCE = 4 << 20; // bytes: a larger file is validated, and its OB3D-JSON written, when asked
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

  // The WAI-ARIA tree pattern: #tree is role=tree; each chunk, record, tag and value
  // is an li role=treeitem with its aria-level, aria-expanded where it holds more,
  // and aria-selected; one item at a time is in the Tab order (a roving tabindex),
  // with its own reference link after it. The arrow keys, Home and End move through
  // the items shown, Right and Left open and close, Enter and Space open or act.
  // What an item holds is made when it is first opened.
  var fills = new WeakMap();  // item -> function (group) that makes what it holds
  var acts = new WeakMap();  // item -> what selecting it (or Enter on it) does
  function treeItem(level, cls, parts, fill, act) {
    var li = el("li", cls);
    li.setAttribute("role", "treeitem");
    li.setAttribute("aria-level", String(level));
    li.setAttribute("aria-selected", "false");
    li.tabIndex = -1;
    var row = el("span", "row");
    // the triangle that opens it: a target of its own, as a tag's name is its link
    if (fill) row.appendChild(el("span", "twisty")).setAttribute("aria-hidden", "true");
    parts.forEach(function (p) {
      if (typeof p === "string") p = document.createTextNode(p);
      if (p.tagName === "A") p.tabIndex = -1;  // in the Tab order while its item is
      row.appendChild(p);
    });
    li.appendChild(row);
    if (fill) {
      li.setAttribute("aria-expanded", "false");
      fills.set(li, fill);
    }
    if (act) acts.set(li, act);
    return li;
  }
  function expand(li, open) {
    if (!li.hasAttribute("aria-expanded")) return;
    var group = li.querySelector(":scope > ul");
    if (open && !group) {
      group = el("ul");
      group.setAttribute("role", "group");
      fills.get(li)(group);
      li.appendChild(group);
    }
    if (group) group.hidden = !open;
    li.setAttribute("aria-expanded", String(open));
  }
  function isOpen(li) { return li.getAttribute("aria-expanded") === "true"; }
  // The selected item: the one in the Tab order, and what the bytes show (byUser:
  // chosen in the tree, so the bytes follow; else the bytes chose it).
  function select(li, byUser) {
    var tree = $("tree");
    tree.querySelectorAll('[aria-selected="true"]').forEach(function (p) {
      p.setAttribute("aria-selected", "false");
      p.tabIndex = -1;
      p.querySelector(":scope > .row").classList.remove("selected");
      var a = p.querySelector(":scope > .row a");
      if (a) a.tabIndex = -1;
    });
    tree.querySelectorAll('[role="treeitem"][tabindex="0"]').forEach(function (p) { p.tabIndex = -1; });
    li.setAttribute("aria-selected", "true");
    li.tabIndex = 0;
    li.querySelector(":scope > .row").classList.add("selected");
    var own = li.querySelector(":scope > .row a");
    if (own) own.tabIndex = 0;
    if (byUser) {
      li.focus();
      var act = acts.get(li);
      if (act && !li.classList.contains("more")) act();
    } else li.scrollIntoView({ block: "nearest" });
  }
  function shownItems() {
    return Array.prototype.filter.call($("tree").querySelectorAll('[role="treeitem"]'), function (li) {
      return !li.parentNode.closest("ul[hidden]");
    });
  }
  function treeKey(e) {
    var li = e.target.closest ? e.target.closest('[role="treeitem"]') : null;
    if (!li || e.target.tagName === "A" || e.altKey || e.ctrlKey || e.metaKey) return;
    var items = shownItems(), k = items.indexOf(li), to = null;
    switch (e.key) {
      case "ArrowDown": to = items[k + 1]; break;
      case "ArrowUp": to = items[k - 1]; break;
      case "Home": to = items[0]; break;
      case "End": to = items[items.length - 1]; break;
      case "ArrowRight":
        if (li.hasAttribute("aria-expanded") && !isOpen(li)) expand(li, true);
        else if (isOpen(li)) to = li.querySelector(':scope > ul > [role="treeitem"]');
        break;
      case "ArrowLeft":
        if (isOpen(li)) expand(li, false);
        else to = li.parentNode.closest('[role="treeitem"]');
        break;
      case "Enter":
      case " ":
        if (li.classList.contains("more")) acts.get(li)();
        else expand(li, !isOpen(li));
        break;
      default:
        return;
    }
    e.preventDefault();
    if (to) select(to, true);
  }
  function treeClick(e) {
    var li = e.target.closest ? e.target.closest('[role="treeitem"]') : null;
    if (!li || e.target.closest("a")) return;  // a link opens its page, beside
    if (li.classList.contains("more")) { acts.get(li)(); return; }
    expand(li, !isOpen(li));
    select(li, true);
  }

  function fieldItems(parent, level, fields, obj, act) {
    fields.forEach(function (f) {
      if (f.prop === null) return; // a length or count: the data says it
      if (f.kind === "tags") {
        var tags = obj[f.prop];
        parent.appendChild(treeItem(level, "", [el("span", "name", f.name + " (" + tags.length + ")")], tags.length ? function (ul) {
          tags.forEach(function (t, k) { ul.appendChild(tagItem(t, level + 1, tagSelected(act, k))); });
        } : null, act));
        return;
      }
      parent.appendChild(treeItem(level, "", [el("span", "name", f.name + " = "), el("span", "value", valueText(f, obj[f.prop]))], null, act));
    });
  }
  var tagByName = {};
  Object.keys(L.tags).forEach(function (v) { tagByName[L.tags[v].name] = L.tags[v]; });
  function tagItem(t, level, act) {
    var info = tagByName[t.tag];
    var shown = info.fields.some(function (f) { return f.prop !== null; });
    return treeItem(level, "tag", [link(info.href, t.tag)], shown ? function (ul) { fieldItems(ul, level + 1, info.fields, t, act); } : null, act);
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
  function treeSelected(ci, ri) {
    var act = function () { if (treeOpened) treeOpened(ci, ri); };
    act.where = [ci, ri];  // what a tag under it selects its own bytes by
    return act;
  }
  // A tag's item, and its values', select the tag's own bytes: its value and its fields.
  function tagSelected(act, k) {
    if (!act.where) return act;
    var ci = act.where[0], ri = act.where[1];
    return function () { if (tagOpened) tagOpened(ci, ri, k); };
  }
  // The records a counted chunk holds: a large file keeps only the first page of each
  // chunk's (c.total says how many there are), and reads the others again when shown.
  function recordCount(c) { return c.total !== undefined ? c.total : c.records.length; }
  function recordsInto(box, c, info, from, index, then) {
    var total = recordCount(c), upto = Math.min(total, from + PAGE);
    if (upto <= c.records.length) return shown(c.records.slice(from, upto));
    var wait = treeItem(2, "more", ["Reading records " + from + "–" + (upto - 1) + " from the file again…"], null, null);
    box.appendChild(wait);
    recordsOf(index, from, upto, function (got) {
      wait.remove();
      shown(got);
    });
    function shown(list) {
      list.forEach(function (r, k) {
        var i = from + k, named = recordName(info, r), act = treeSelected(index, i);
        var parts = ["record " + i];
        if (named) parts.push(el("span", "note", ": " + named));
        box.appendChild(treeItem(2, "record", parts, function (ul) { fieldItems(ul, 3, info.fields, r, act); }, act));
      });
      if (upto < total) {
        var more = treeItem(2, "more", ["Show records " + upto + "–" + Math.min(total, upto + PAGE) + " of " + total], null, function () {
          more.remove();
          recordsInto(box, c, info, upto, index, function () { select(box.querySelectorAll(":scope > .record")[upto], true); });
        });
        box.appendChild(more);
      }
      if (then) then();
    }
  }
  // Records from..to-1 of chunk ci of the file shown, read again by the codec's stream
  // (in slices, as the first reading was); done(records), unless another file came.
  function recordsOf(ci, from, to, done) {
    var items = OB3D.stream(last[1]), got = [], token = run;
    function step() {
      if (token !== run) return;
      var until = performance.now() + SLICE_MS;
      for (var k = 0; ; k++) {
        var n = items.next();
        if (n.done) return done(got);
        var item = n.value;
        if (item.kind === "record" && item.chunkIndex === ci && item.index >= from) {
          got.push(item.record);
          if (got.length === to - from) return done(got);
        }
        if ((k & 1023) === 1023 && performance.now() > until) return later(step);
      }
    }
    step();
  }
  function chunkNode(c, index) {
    var info = "raw" in c ? null : L.chunks[c.id];
    var note = el("span", "note");
    var parts = [index + ": ", info ? link(info.href, c.id) : el("span", "", JSON.stringify(c.id)), note];
    var node = treeItem(1, "chunk", parts, function (ul) {
      if (info === null) ul.appendChild(treeItem(2, "", ["Unknown to the schema: its bytes are kept and written back as they are (R3)."], null, null));
      else if (info.layout === "counted") recordsInto(ul, c, info, 0, index);
      else fieldItems(ul, 2, info.fields, c, treeSelected(index, -1));
    }, treeSelected(index, -1));
    function fill() {
      note.textContent = info === null ? " kept verbatim, " + c.raw.length + " bytes" : info.layout === "counted" ? " " + recordCount(c) + (recordCount(c) === 1 ? " record" : " records") : "";
    }
    fill();
    // a broken file's last chunk: how many of the records it claims were read before the failure
    function cut(total) { note.textContent = " " + c.records.length + " of " + total + " records read before the failure"; }
    return { node: node, refresh: fill, cut: cut };
  }

  // ---------------------------------------------------------------- the byte walk

  function u(buf, at, size) {
    var v = 0;
    for (var k = 0; k < size; k++) v = v * 256 + buf[at + k];
    return v;
  }
  function ascii(buf, at, size) {
    var s = "";
    for (var k = at; k < Math.min(buf.length, at + size); k++) s += buf[k] >= 0x20 && buf[k] < 0x7f ? String.fromCharCode(buf[k]) : ".";
    return s;
  }
  function evaluate(e, state, local) {
    if (typeof e === "number") return e;
    if (e[0] === "ctx") return state[e[1]];
    if (e[0] === "field") return local[e[1]];
    var a = evaluate(e[1], state, local), b = evaluate(e[2], state, local);
    if (a === null || a === undefined || b === null || b === undefined) return null;
    return e[0] === "+" ? a + b : a * b;
  }
  // The range of the field a count expression reads (the first it names), to blame
  // when the count claims more than the chunk holds.
  function countedBy(e, stateSpans, localSpans) {
    if (typeof e === "number") return null;
    if (e[0] === "ctx") return stateSpans[e[1]] || null;
    if (e[0] === "field") return localSpans[e[1]] || null;
    return countedBy(e[1], stateSpans, localSpans) || countedBy(e[2], stateSpans, localSpans);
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

  // A walk over a file's bytes: the chunks its container holds (heads), the float
  // variants its PREF chunk chose; for a broken file, where the codec failed (failAt),
  // what of the container could be read after the last whole chunk (tail), and
  // from where on it is bytes alone (rawFrom). A valid file has no failure, no tail.
  var RAW = -2; // a place to resume at in the bytes after a failure: [RAW, -1, offset]
  // R27 steps 1 and 2, as the codec takes them: the FORM header, then every chunk
  // header to the FORM's end; where they do not hold together, the field to blame.
  // failAt is -1 for a file the codec reads.
  function walkOf(buf, variants, failAt) {
    var w = { buf: buf, heads: [], variants: variants, header: false, tail: [], rawFrom: -1, failAt: failAt };
    var n = buf.length, href = "container.html#container";
    function stop(span, at) {
      w.tail.push(span, { stop: span, at: at });
      w.rawFrom = Math.max(at, span[1]);
      return w;
    }
    if (n < 12) return stop([0, n, n + " bytes: a FORM header takes 12", href], 0);
    var id = ascii(buf, 0, 4), size = u(buf, 4, 4), type = ascii(buf, 8, 4);
    if (id !== L.form.id) return stop([0, 4, "chunk ID " + JSON.stringify(id) + ", not " + L.form.id, href], 0);
    w.tail.push([0, 4, L.form.id, href]);
    if (size < 4) return stop([4, 8, "ckSize " + size + ": too small for a form type", href], 4);
    if (8 + size > n) return stop([4, 8, "ckSize " + size + ": claims more than the file holds", href], 4);
    w.tail.push([4, 8, "ckSize " + size, href]);
    if (type !== L.form.type) return stop([8, 12, "form type " + JSON.stringify(type) + ", not " + L.form.type, href], 8);
    w.header = true;
    w.tail = [];
    var end = 8 + size, pos = 12;
    while (pos < end) {
      if (end - pos < 8) return stop([pos, end, (end - pos) + " stray bytes: a chunk header takes 8", href], pos);
      var ci = w.heads.length, cid = ascii(buf, pos, 4), csize = u(buf, pos + 4, 4), info = L.chunks[cid];
      var label = "chunk " + ci + " " + cid, ckHref = info ? info.href : "json.html#raw";
      if (csize > end - pos - 8 || (csize & 1 && csize === end - pos - 8)) {
        w.tail.push([pos, pos + 4, label, ckHref]);
        return stop([pos + 4, pos + 8, "ckSize " + csize + (csize > end - pos - 8 ? ": runs past the FORM's end" : ": odd, and its pad byte is missing"), href],
          csize > end - pos - 8 ? pos + 4 : end);
      }
      w.heads.push({ at: pos, id: cid, body: pos + 8, size: csize });
      pos += 8 + csize + (csize & 1);
    }
    if (end + (size & 1) < n) return stop([end, n, (n - end) + " bytes after the FORM's end", href], end);
    return w;
  }

  // Every byte range of a file, in order: [start, end, label, href], label null for
  // bytes that are only bytes (after a failure). Items {mark: [chunk, record, pos]}
  // are places to start again from; {stop: range, at} is where the bytes do not hold
  // together, the range the field to blame.
  function* spans(w, fromChunk, fromRecord, fromPos) {
    var buf = w.buf, heads = w.heads, variants = w.variants;
    if (fromChunk === RAW) { yield* rawLines(w, fromPos); return; }
    if (fromChunk === 0 && fromRecord < 0 && w.header) {
      yield [0, 4, "FORM", "container.html#container", "/container"];
      yield [4, 8, "ckSize " + u(buf, 4, 4), "container.html#container", "/container"];
      yield [8, 12, "form type " + L.form.type, "container.html#container", "/container"];
    }
    for (var ci = fromChunk; ci < heads.length; ci++) {
      var h = heads[ci], info = L.chunks[h.id];
      var href = info ? info.href : "json.html#raw";
      var resume = ci === fromChunk && fromRecord >= 0, limit = h.body + h.size;
      var sizeSpan = [h.at + 4, h.at + 8, "ckSize " + h.size, "container.html#container", "/container"];
      // a place to start again from, as at each record: a file of many small chunks has few records
      if (ci > fromChunk || fromRecord < 0) yield { mark: [ci, -1, 0] };
      if (!resume) {
        yield [h.at, h.at + 4, "chunk " + ci + " " + h.id, href, info ? "/chunks/" + h.id : "/container"];
        yield sizeSpan;
        if (w.failAt >= h.at && w.failAt < h.body) {  // failed at its header (a second PREF, R4)
          yield* rawLines(w, h.body);
          return;
        }
      }
      var out = [], pos = h.body;
      if (!info) {
        out.push([h.body, limit, "unknown chunk data, kept verbatim (R3)", "errata.html#R3"]);
        pos = limit;
      } else if (info.layout === "counted") {
        var first = 0, count = -1, countSpan = null;
        if (resume) {
          pos = fromPos;
          first = fromRecord;
          count = u(buf, h.body, info.countSize);
          countSpan = [h.body, h.body + info.countSize, info.countName + " " + count, href + "#record", "/chunks/" + h.id];
        } else if (info.countSize > limit - pos) {
          var cut = [pos, limit, info.countName + ": " + info.countSize + " bytes needed, " + (limit - pos) + " left", href + "#record"];
          if (pos < limit) out.push(cut);
          out.push({ stop: pos < limit ? cut : sizeSpan, at: pos });
          pos = -1;
        } else {
          count = u(buf, pos, info.countSize);
          countSpan = [pos, pos + info.countSize, info.countName + " " + count, href + "#record", "/chunks/" + h.id];
          out.push(countSpan);
          pos += info.countSize;
          if (count * info.recordMin > limit - pos) {  // R28: checked before the first record
            out.push({ stop: countSpan, at: pos });
            pos = -1;
          }
        }
        for (var ri = first; pos >= 0 && ri < count; ri++) {
          out.push({ mark: [ci, ri, pos] });
          pos = fields(w, info.fields, pos, limit, Object.assign({}, L.state), {}, countSpan, href + "#record", "/chunks/" + h.id + "/record", "record " + ri + ": ", out);
          if (pos < 0) break;  // what the record gave is yielded below, with its stop
          for (var k = 0; k < out.length; k++) yield out[k];
          out = [];
        }
      } else {
        pos = fields(w, info.fields, pos, limit, Object.assign({}, L.state), {}, sizeSpan, href + "#record", "/chunks/" + h.id + "/record", "", out);
      }
      if (pos >= 0 && pos < limit) {
        var left = [pos, limit, (limit - pos) + " bytes after the chunk's last field (R13)", "errata.html#R13"];
        out.push(left, { stop: left, at: pos });
      }
      for (var j = 0; j < out.length; j++) {
        yield out[j];
        if (out[j].stop && out[j].at === w.failAt) {  // the codec's failure: from here on, bytes alone
          yield* rawLines(w, Math.max(out[j].at, out[j].stop[1]));
          return;
        }
      }
      var stopped = out.length && out[out.length - 1].stop ? out[out.length - 1] : null;
      if (stopped) yield* rawLines(w, Math.max(stopped.at, stopped.stop[1]), limit + (h.size & 1));
      else if (h.size & 1) yield [limit, limit + 1, "pad byte (R1)", "errata.html#R1"];
      if (w.failAt >= h.at && w.failAt < limit + (h.size & 1)) {  // failed here, by a rule the walk does not check
        yield* rawLines(w, limit + (h.size & 1));
        return;
      }
    }
    for (var t = 0; t < w.tail.length; t++) yield w.tail[t];
    if (w.rawFrom >= 0) yield* rawLines(w, w.rawFrom);
  }
  // Sixteen bytes a line from `from` to `to` (the file's end), after a failure; a
  // place to start again from every 256 lines.
  function* rawLines(w, from, to) {
    var end = to === undefined ? w.buf.length : Math.min(to, w.buf.length);
    for (var at = from, k = 0; at < end; at += 16, k++) {
      if (to === undefined && (k & 255) === 0) yield { mark: [RAW, -1, at] };
      yield [at, Math.min(end, at + 16), null, null];
    }
  }
  // The fields of a record or a tag from pos, their ranges pushed to out; the offset
  // after them, or -1 where they do not fit (a stop pushed, blaming the whole field:
  // the count or length that claimed the missing bytes, the four bytes of an unknown
  // tag, a field cut short; `owner` when nothing at all is left for a field).
  function fields(w, list, pos, limit, state, stateSpans, owner, href, path, prefix, out) {
    var buf = w.buf, local = {}, localSpans = {};
    function stop(span, at, fresh) {  // fresh: a range not yet given, given here
      if (fresh) out.push(span);
      out.push({ stop: span, at: at });
      return -1;
    }
    function short(f, need, at) {
      var span = at < limit ? [at, limit, prefix + f.name + ": " + need + " bytes needed, " + (limit - at) + " left", href] : owner;
      return stop(span, at, at < limit);
    }
    for (var fi = 0; fi < list.length; fi++) {
      var f = list[fi], start = pos, label = "";
      if (f.kind === "tags") {
        if (f.size > limit - pos) return short(f, f.size, pos);
        var n = u(buf, pos, f.size), countSpan = [pos, pos + f.size, prefix + f.name + " count " + n, href, path + "/" + fi];
        out.push(countSpan);
        pos += f.size;
        prefix = "";
        if (n * 4 > limit - pos) return stop(countSpan, pos);  // R28: a tag is at least its value
        for (var i = 0; i < n; i++) {
          if (4 > limit - pos) return pos < limit ? short({ name: "tag" }, 4, pos) : stop(countSpan, pos);
          var value = u(buf, pos, 4), tag = L.tags[String(value)], hexValue = "0x" + value.toString(16).padStart(8, "0");
          if (!tag) return stop([pos, pos + 4, "tag " + hexValue + ": not defined by the schema (R17)", "errata.html#R17"], pos, true);
          var tagSpan = [pos, pos + 4, "tag " + tag.name + " (" + hexValue + ")", tag.href, "/tags/" + tag.name];
          out.push(tagSpan);
          pos = fields(w, tag.fields, pos + 4, limit, state, stateSpans, tagSpan, tag.href + "#fields", "/tags/" + tag.name + "/fields", "", out);
          if (pos < 0) return -1;
        }
        continue;
      }
      var n1 = f.count === undefined ? 1 : evaluate(f.count, state, local);
      var counter = Array.isArray(f.count) ? countedBy(f.count, stateSpans, localSpans) : null;
      if (n1 === null || n1 === undefined) return stop(owner, pos);  // a count no field before has given (R18)
      // R28: a count read from the file is bounded by the bytes left, before anything is read
      if (Array.isArray(f.count) && n1 * f.min > limit - pos) return stop(counter || owner, pos);
      if (f.kind === "float") {
        var v = w.variants[f.floatKind];
        // floats of a fixed size are read as one array, so the whole of it must fit
        if (v.size && n1 * v.size > limit - pos) return counter ? stop(counter, pos) : short(f, n1 * v.size, pos);
        for (var k = 0; k < n1; k++) {
          var name = f.count === undefined ? f.name : f.name + "[" + k + "]";
          if ((v.size || 2) > limit - pos) return short({ name: name }, v.size || 2, pos);
          var size = v.size ? v.size : 2 + u(buf, pos, 2);
          if (size > limit - pos) return stop([pos, limit, prefix + name + ": text of " + (size - 2) + " bytes, " + (limit - pos - 2) + " left", href], pos + 2, true);
          // its value is read when the row is drawn (floatText): the walk of a million floats stays a walk
          out.push([pos, pos + size, prefix + name + " (" + f.floatKind + " " + v.encoding + ")", href, path + "/" + fi, v]);
          prefix = "";
          pos += size;
        }
        continue;
      }
      var bytes = f.kind === "text" ? n1 : n1 * f.size;
      if (bytes > limit - pos) return counter ? stop(counter, pos) : short(f, bytes, pos);
      if (f.kind !== "text" && f.count === undefined) {
        local[f.name] = f.signed ? (u(buf, pos, f.size) << (32 - 8 * f.size)) >> (32 - 8 * f.size) : u(buf, pos, f.size);
        label = " = " + (f.enum ? enumText(f.enum, local[f.name]) : local[f.name]);
      }
      pos += bytes;
      var span = [start, pos, prefix + f.name + " (" + f.what + ")" + label, href, path + "/" + fi];
      localSpans[f.name] = span;
      (f.sets || []).forEach(function (s) { state[s] = local[f.name]; stateSpans[s] = span; });
      out.push(span);
      prefix = "";
    }
    return pos;
  }

  // ---------------------------------------------------------------- the hex view

  // A virtual list: only the rows on screen exist in the page, so a file of
  // millions of ranges scrolls as one of ten.
  function HexView(box, count, row) {
    var spacer = el("div", "hex-spacer");
    spacer.setAttribute("role", "rowgroup");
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
      box.setAttribute("aria-rowcount", String(self.count));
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
        // a grid of rows (WAI-ARIA), of which only those on screen exist: each says its place
        r.setAttribute("role", "row");
        r.setAttribute("aria-rowindex", String(first + k + 1));
        r.setAttribute("aria-selected", String(first + k === self.highlight));
        for (var c = 0; c < r.children.length; c++) r.children[c].setAttribute("role", "gridcell");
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
  // The bytes of a range as the row shows them, each its own element: the first
  // sixteen, or the first eight and those round the error's offset when it stands
  // further in; the bytes of the failing field marked, each saying what is wrong.
  // One byte as either view shows it: marked, and saying the error, where it is of the
  // failing field; the error's own byte named.
  function byteEl(w, i, mark) {
    var b = el(mark && i >= mark.from && i < mark.to ? "mark" : "span", "", hex2(w.buf[i]));
    if (b.tagName === "MARK") b.dataset.error = mark.why;
    if (i === w.failAt) b.id = "error-byte";
    return b;
  }
  function bytesCell(w, s, e, mark) {
    var cell = el("code", "bytes"), at = [];
    var fail = w.failAt >= s + 16 && w.failAt < e;
    for (var i = s; i < Math.min(e, s + (fail ? 8 : 16)); i++) at.push(i);
    if (fail) {
      at.push(-1);
      for (var j = Math.max(s + 8, w.failAt - 3); j < Math.min(e, w.failAt + 5); j++) at.push(j);
    }
    at.forEach(function (i, k) {
      if (k) cell.appendChild(document.createTextNode(" "));
      cell.appendChild(i < 0 ? document.createTextNode("…") : byteEl(w, i, mark));
    });
    var last = at.length ? at[at.length - 1] : s;
    if (e - 1 > last) cell.appendChild(document.createTextNode(" … " + (e - s) + " bytes"));
    return cell;
  }
  // A range's label as its row and the selection line say it: a float's with the value
  // its variant reads (the walk leaves it to be read here, for the rows drawn).
  function spanLabel(w, s) {
    var v = s[5];
    if (!v) return s[2];
    if (v.size) return s[2] + " = " + readAt(w.buf, s[0], v.size, v.encoding, false);
    var text = "";
    for (var i = s[0] + 2; i < s[1]; i++) text += String.fromCharCode(w.buf[i]);
    return s[2] + " = " + JSON.stringify(text);
  }
  function spanRow(w, s, mark) {
    var r = el("div", "hex-row");
    r.appendChild(el("code", "off", String(s[0])));
    r.appendChild(bytesCell(w, s[0], s[1], mark));
    r.appendChild(el("code", "ascii", ascii(w.buf, s[0], Math.min(16, s[1] - s[0]))));
    var label = el("span", "label");
    if (s[2] !== null) label.appendChild(link(s[3], spanLabel(w, s)));
    else {
      r.classList.add("unread");
      label.textContent = "not read: after the failure";
    }
    r.appendChild(label);
    return r;
  }
  // The ranges of a file, walked once to count them and to note where records start,
  // so that any row is found again by walking from the nearest note; for a broken
  // file, the walk also finds the field to blame (see `blame`).
  function indexSpans(w, alive, done) {
    var it = spans(w, 0, -1, 0);
    var notes = [[0, 0, -1, 0]], k = 0, lastNote = 0, blame = { stop: null, holding: null, before: null };
    function step() {
      if (!alive()) return;
      var until = performance.now() + SLICE_MS;
      for (;;) {
        var n = it.next();
        if (n.done) return done(k, notes, true, blamed(w, blame));
        var s = n.value;
        if (s.mark) {
          if (k - lastNote >= 256) {
            notes.push([k, s.mark[0], s.mark[1], s.mark[2]]);
            lastNote = k;
          }
          continue;
        }
        if (s.stop) {
          if (s.at === w.failAt && blame.stop === null) blame.stop = s.stop;
          continue;
        }
        if (w.failAt >= 0 && s[2] !== null) {
          if (blame.holding === null && s[0] <= w.failAt && w.failAt < s[1]) blame.holding = s;
          if (s[1] <= w.failAt) blame.before = s;
        }
        k++;
        if ((k & 1023) === 0 && performance.now() > until) {
          done(k, notes, false, null);
          return later(step);
        }
      }
    }
    step();
  }
  // The field a broken file's error blames: where the walk stopped at the offset the
  // codec gives, the field it stopped on; else the labelled range holding the offset
  // (a rule the walk does not check: a PREF line, a line count); else, past the
  // file's end, the last range before it.
  function blamed(w, blame) {
    var s = blame.stop || blame.holding || (w.failAt >= w.buf.length ? blame.before : null);
    return s ? { from: s[0], to: s[1] } : null;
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
  function placeOf(w, ci, ri) {
    if (ri < 0) return w.heads[ci] ? w.heads[ci].at : -1;
    var it = spans(w, ci, -1, 0);
    for (var n = it.next(); !n.done; n = it.next()) {
      var m = n.value.mark;
      if (m && m[0] !== ci) break;
      if (m && m[1] === ri) return m[2];
    }
    return -1;
  }
  function whereIs(w, off) {
    var ci = chunkOf(w.heads, off), ri = -1;
    if (ci < 0) return null;
    var it = spans(w, ci, -1, 0);
    for (var n = it.next(); !n.done; n = it.next()) {
      var m = n.value.mark;
      if (m && m[0] !== ci) break;
      if (m && m[1] >= 0 && m[2] <= off) ri = m[1];
      if (!m && !n.value.stop && n.value[0] > off) break;
    }
    return [ci, ri];
  }
  function spanOf(w, off) {
    var ci = chunkOf(w.heads, off);
    var it = spans(w, ci < 0 ? 0 : ci, -1, 0);
    for (var n = it.next(); !n.done; n = it.next()) {
      if (n.value.mark || n.value.stop) continue;
      if (n.value[0] <= off && off < n.value[1]) return n.value;
    }
    return [off, off + 1, "byte " + off];
  }

  // The index of the range holding byte `off`: from the last note at or before it, walked.
  function spanAt(w, notes, off) {
    var lo = 0, hi = notes.length - 1;
    while (lo < hi) {
      var mid = (lo + hi + 1) >> 1;
      if (notes[mid][3] <= off) lo = mid;
      else hi = mid - 1;
    }
    var note = notes[lo], k = note[0], last = k;
    var it = spans(w, note[1], note[2], note[3]);
    for (var n = it.next(); !n.done; n = it.next()) {
      if (n.value.mark || n.value.stop) continue;
      if (n.value[0] > off) break;
      last = k;
      if (off < n.value[1]) return k;
      k++;
    }
    return last;
  }
  function spansFrom(w, notes, first, last) {
    var lo = 0, hi = notes.length - 1;
    while (lo < hi) {
      var mid = (lo + hi + 1) >> 1;
      if (notes[mid][0] <= first) lo = mid;
      else hi = mid - 1;
    }
    var note = notes[lo], k = note[0], out = [];
    var it = spans(w, note[1], note[2], note[3]);
    for (var n = it.next(); !n.done && k < last; n = it.next()) {
      if (n.value.mark || n.value.stop) continue;
      if (k >= first) out.push(n.value);
      k++;
    }
    return out;
  }
  // The classic grid: sixteen bytes a line with their ASCII beside them; the failing
  // field's bytes marked, each saying what is wrong, and the selected range's shaded.
  function gridRows(w, mark, selected) {
    return function (first, last) {
      var rows = [];
      for (var line = first; line < last; line++) {
        var r = el("div", "hex-row"), at = line * 16;
        r.appendChild(el("code", "off", String(at)));
        var bytes = el("code", "bytes");
        for (var i = at; i < Math.min(w.buf.length, at + 16); i++) {
          var b = byteEl(w, i, mark), sel = selected();
          if (sel && i >= sel[0] && i < sel[1]) b.className = "sel";
          b.dataset.at = String(i);
          bytes.appendChild(b);
          bytes.appendChild(document.createTextNode(" "));
        }
        r.appendChild(bytes);
        r.appendChild(el("code", "ascii", ascii(w.buf, at, 16)));
        rows.push(r);
      }
      return rows;
    };
  }

  // ---------------------------------------------------------------- the bytes pane

  // The bytes of the file shown, valid or broken: walked once (see indexSpans), then
  // shown as its ranges or as the classic grid (the "grid" box), with one selection
  // for the tree and the bytes. finished() when the walk is done.
  var pane = null;  // { w, notes, count, mark, selected: [start, end] or null }
  function bytesOf(w, token, why, finished) {
    pane = { w: w, notes: null, count: 0, mark: null, selected: null, view: null };
    var mine = pane;
    indexSpans(w, function () { return token === run && pane === mine; }, function (count, notes, complete, blame) {
      mine.count = count;
      mine.notes = notes;
      if (!complete && w.failAt >= 0) return;  // a broken file is drawn once its failing field is known
      if (complete && w.failAt >= 0) mine.mark = failing(w, blame, why);
      if (mine.view === null && !document.body.dataset.bytesMs) document.body.dataset.bytesMs = String(Math.round(performance.now() - shownAt));
      if (mine.view === null || !complete) drawPane();
      else { mine.view.count = count; mine.view.draw(); }
      if (complete) {
        tagOpened = function (ci, ri, k) {
          var at = placeOf(w, ci, ri), seen = -1, from = -1, to = -1;
          if (at < 0) return;
          // the record's ranges from its start: its k-th tag's value (path /tags/NAME), then that tag's fields
          var it = spans(w, ci, ri, ri < 0 ? 0 : at);
          for (var n = it.next(); !n.done; n = it.next()) {
            var s = n.value;
            if (s.mark) {
              if (s.mark[0] !== ci || (s.mark[1] !== ri && s.mark[1] >= 0)) break;
              continue;
            }
            if (s.stop || s[2] === null) break;
            if (s[4] && s[4].split("/").length === 3 && s[4].indexOf("/tags/") === 0 && ++seen > k) break;
            if (seen === k) {
              if (from < 0) from = s[0];
              to = s[1];
            }
          }
          if (from < 0) return;
          mine.selected = [from, to];
          mine.cursor = from;
          goTo(String(from));
          said("Selected chunk " + ci + " " + w.heads[ci].id + (ri < 0 ? "" : ", record " + ri) + ", tag " + k + ": bytes " + from + "–" + (to - 1) +
            " (0x" + from.toString(16) + "–0x" + (to - 1).toString(16) + "), " + (to - from) + " bytes.");
        };
        treeOpened = function (ci, ri) {
          var at = placeOf(w, ci, ri);
          if (at < 0) return;
          goTo(String(at));
          said("Selected " + (ri < 0 ? "chunk " + ci + " " + w.heads[ci].id : "chunk " + ci + " " + w.heads[ci].id + ", record " + ri) +
            ": from byte " + at + " (0x" + at.toString(16) + ").");
        };
        selectBytes = function (off) {
          var span = spanOf(w, off), where = whereIs(w, off);
          mine.selected = [span[0], span[1]];
          mine.cursor = off;
          goTo(String(off));
          var node = where ? selectInTree(where[0], where[1]) : null;
          said("Selected bytes " + span[0] + "–" + (span[1] - 1) + " (0x" + span[0].toString(16) + "–0x" + (span[1] - 1).toString(16) +
            "), " + (span[1] - span[0]) + " bytes: " + (span[2] === null ? "not read, after the failure" : spanLabel(w, span)) +
            (span[4] ? " (" + span[4] + ")" : "") + (node ? "; in " + node : "") + ".");
        };
        finished();
      }
    });
  }
  // What the bytes pane marks of a broken file: the field to blame, each byte of it
  // saying the error; with none found, the byte the error names (the last byte, when
  // the error stands past the end: where the file stops short).
  function failing(w, blame, why) {
    var n = w.buf.length, past = w.failAt >= n;
    var said = (past ? "the file ends here: " : "") + why;
    if (blame) return { from: blame.from, to: blame.to, why: said };
    if (!n) return null;
    var at = past ? n - 1 : w.failAt;
    return { from: at, to: at + 1, why: said };
  }
  // The view of the pane in the mode chosen: a row a range, or sixteen bytes a row.
  function drawPane() {
    var p = pane, w = p.w, grid = $("grid").checked;
    if (grid) {
      p.view = HexView($("hex"), Math.ceil(w.buf.length / 16), gridRows(w, p.mark, function () { return pane.selected; }));
      p.row = function (off) { return Math.floor(off / 16); };
    } else {
      p.view = HexView($("hex"), p.count, function (first, last) {
        return spansFrom(w, p.notes, first, last).map(function (s) { return spanRow(w, s, p.mark); });
      });
      p.row = function (off) { return spanAt(w, p.notes, off); };
    }
    located = { view: p.view, buf: w.buf, size: w.buf.length, row: p.row, place: function (ci, ri) { return placeOf(w, ci, ri); } };
    // in the new mode, the selection (or the failing field) is where the eye was
    var shown = p.selected ? p.selected[0] : p.mark ? p.mark.from : -1;
    if (shown >= 0 && w.buf.length) {
      p.view.highlight = p.selected ? p.row(p.selected[0]) : -1;
      p.view.scrollTo(p.row(Math.min(shown, w.buf.length - 1)));
    } else p.view.draw();
    var broken = w.failAt >= 0;
    $("hex-note").textContent = grid
      ? "The bytes, sixteen to a line with their ASCII" + (broken ? "; the failing field is marked." : "; click a byte to select its range.")
      : p.count + " byte ranges, each linked to the schema's page for it" +
        (broken ? ", up to the failure; the failing field is marked, and what follows it is bytes alone." : ".");
  }

  // ---------------------------------------------------------------- the preview

  // A flat-shaded picture of the file's polygons, drawn as `ob3d preview` draws them:
  // the vertices and polygons where the schema's roles put them, each vertex placed
  // in the world by its node's chain (R33: a point p of a node is origin + sum of
  // size[i] * p[i] * axes[i] in its parent's), in its "iso" view fitted to the
  // picture, each polygon a fan of triangles lit from the upper left, farthest first.
  // A clone (R35) draws its source's own polygons in its own space. Unlike `ob3d
  // preview`, the picture has one colour: no materials (R34).
  var BACKGROUND = "rgb(245, 245, 242)", BASE = [70, 130, 200], YAW = -35, PITCH = 30;
  function num(v) {
    if (v === null || v === undefined) return null;
    var x = v instanceof OB3D.UInt8 || v instanceof OB3D.UInt16 || v instanceof OB3D.UInt32 ? v.n : v.value;
    return typeof x === "number" && isFinite(x) ? x : null;
  }
  function vec(list) {
    if (!list || list.length < 3) return null;
    var out = [num(list[0]), num(list[1]), num(list[2])];
    return out.every(function (x) { return x !== null; }) ? out : null;
  }
  function chunkRecords(doc, chunk) {
    var out = [];
    doc.chunks.forEach(function (c) {
      if (c.id === chunk && c.records) for (var i = 0; i < c.records.length; i++) out.push(c.records[i]);
    });
    return out;
  }
  function tagsOf(record) {
    var list = null;
    Object.keys(record).forEach(function (k) { if (Array.isArray(record[k]) && list === null) list = record[k]; });
    return list || [];
  }
  function first(tags, role, upto) {
    var r = L.roles[role];
    for (var i = 0; i < (upto === undefined ? tags.length : upto); i++) if (tags[i].tag === r.tag) return tags[i][r.prop];
    return undefined;
  }
  // Each node's matrix to the world: [3x3 by columns, then the origin], its chain
  // followed to a root; a chain that comes round again stops there.
  function worlds(doc) {
    var R = L.roles, nodes = chunkRecords(doc, R["node-name"].chunk).map(function (rec) {
      var tags = tagsOf(rec), cut = tags.findIndex(function (t) { return t.tag === R["node-keyframe"].tag; });
      if (cut < 0) cut = tags.length;
      var origin = vec(first(tags, "node-origin", cut)) || [0, 0, 0], size = vec(first(tags, "node-size", cut)) || [1, 1, 1];
      var a = first(tags, "node-axes", cut), axes = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
      if (a && a.length >= 9) {
        var rows = [vec(a.slice(0, 3)), vec(a.slice(3, 6)), vec(a.slice(6, 9))];
        if (rows.every(Boolean)) axes = rows;
      }
      var m = [];
      for (var i = 0; i < 3; i++) m.push(axes[i][0] * size[i], axes[i][1] * size[i], axes[i][2] * size[i]);
      var name = first(tags, "node-name", cut), parent = first(tags, "node-parent", cut), texture = first(tags, "node-texture", cut);
      var placed = origin.some(Boolean) || size.some(function (x) { return x !== 1; }) ||
        axes.some(function (r, i) { return r.some(function (x, j) { return x !== (i === j ? 1 : 0); }); });
      // a node with no name, a parent, a texture and no placement of its own is a material part of its parent (R34)
      var part = name === undefined && parent !== undefined && texture !== undefined && !placed;
      return { parent: parent, clone: first(tags, "node-clone", cut), part: part, local: m.concat(origin) };
    });
    var out = new Array(nodes.length);
    for (var start = 0; start < nodes.length; start++) {  // each chain walked once, without recursion
      var chain = [], on = {}, n = start;
      while (typeof n === "number" && n >= 0 && n < nodes.length && !out[n] && !on[n]) {
        chain.push(n);
        on[n] = true;
        n = nodes[n].parent;
      }
      var m = typeof n === "number" && out[n] ? out[n] : null;  // a chain that loops has its root where it closes
      for (var k = chain.length - 1; k >= 0; k--) {
        m = m ? compose(m, nodes[chain[k]].local) : nodes[chain[k]].local;
        out[chain[k]] = m;
      }
    }
    return { nodes: nodes, worlds: out };
  }
  function apply(m, p) {
    return [m[0] * p[0] + m[3] * p[1] + m[6] * p[2] + m[9], m[1] * p[0] + m[4] * p[1] + m[7] * p[2] + m[10], m[2] * p[0] + m[5] * p[1] + m[8] * p[2] + m[11]];
  }
  function compose(a, b) {  // a after b: b's axes through a's linear part, b's origin through a
    var linear = a.slice(0, 9).concat([0, 0, 0]);
    return apply(linear, b.slice(0, 3)).concat(apply(linear, b.slice(3, 6)), apply(linear, b.slice(6, 9)), apply(a, b.slice(9, 12)));
  }
  function inverse(m) {  // of an affine matrix, or null where it flattens space
    var a = [[m[0], m[3], m[6]], [m[1], m[4], m[7]], [m[2], m[5], m[8]]];
    var det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
      a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    if (det === 0 || !isFinite(det)) return null;
    var inv = [0, 1, 2].map(function (r) {
      return [0, 1, 2].map(function (c) {
        return (a[(c + 1) % 3][(r + 1) % 3] * a[(c + 2) % 3][(r + 2) % 3] - a[(c + 1) % 3][(r + 2) % 3] * a[(c + 2) % 3][(r + 1) % 3]) / det;
      });
    });
    var t = [0, 1, 2].map(function (r) { return -(inv[r][0] * m[9] + inv[r][1] * m[10] + inv[r][2] * m[11]); });
    return [inv[0][0], inv[1][0], inv[2][0], inv[0][1], inv[1][1], inv[2][1], inv[0][2], inv[1][2], inv[2][2], t[0], t[1], t[2]];
  }
  // The polygons, as lists of world-space points, clones' included; how many were left out.
  function polygons(doc) {
    var R = L.roles, tree = worlds(doc), nodes = tree.nodes, placed = tree.worlds, positions = [];
    function node(n) { return typeof n === "number" && n >= 0 && n < nodes.length ? n : null; }
    chunkRecords(doc, R["vertex-position"].chunk).forEach(function (rec) {
      var tags = tagsOf(rec), p = vec(first(tags, "vertex-position")) || [0, 0, 0], n = node(first(tags, "vertex-node"));
      positions.push(n !== null ? apply(placed[n], p) : p);
    });
    var faces = [], owned = {}, left = 0;
    function owner(n) {  // the node a material part's polygons belong to: up the chain of parts
      var seen = {};
      while (n !== null && nodes[n].part && !seen[n]) { seen[n] = true; n = node(nodes[n].parent); }
      return n;
    }
    chunkRecords(doc, R["polygon-points"].chunk).forEach(function (rec) {
      var tags = tagsOf(rec), pts = first(tags, "polygon-points");
      if (pts === undefined) return;
      if (pts.length < 3 || !pts.every(function (k) { return k >= 0 && k < positions.length; })) { left++; return; }
      var face = pts.map(function (k) { return positions[k]; }), by = String(owner(node(first(tags, "polygon-node"))));
      faces.push(face);
      (owned[by] = owned[by] || []).push(face);
    });
    nodes.forEach(function (n, i) {  // R35: from the world to the source's space, then placed as the clone
      var c = node(n.clone);
      if (c === null || c === i || !owned[String(c)]) return;
      var back = inverse(placed[c]);
      if (back === null) return;
      var move = compose(placed[i], back);
      owned[String(c)].forEach(function (f) { faces.push(f.map(function (p) { return apply(move, p); })); });
    });
    return { faces: faces, left: left };
  }
  function drawScene(doc, canvas) {
    var got = polygons(doc), faces = got.faces, w = canvas.width, h = canvas.height, ctx = canvas.getContext("2d");
    ctx.fillStyle = BACKGROUND;
    ctx.fillRect(0, 0, w, h);
    var lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
    faces.forEach(function (f) {
      f.forEach(function (p) {
        if (!p.every(isFinite)) return;
        for (var i = 0; i < 3; i++) { lo[i] = Math.min(lo[i], p[i]); hi[i] = Math.max(hi[i], p[i]); }
      });
    });
    if (!faces.length || lo[0] === Infinity) return got;
    var yaw = YAW * Math.PI / 180, pitch = PITCH * Math.PI / 180, cy = Math.cos(yaw), sy = Math.sin(yaw), cp = Math.cos(pitch), sp = Math.sin(pitch);
    var centre = [0, 1, 2].map(function (i) { return (lo[i] + hi[i]) / 2; }), extent = 0;
    var moved = faces.map(function (f) {
      return f.map(function (p) {
        var x = p[0] - centre[0], y = p[1] - centre[1], z = p[2] - centre[2];
        var x1 = cy * x + sy * z, z1 = -sy * x + cy * z;  // yaw about y
        var y2 = cp * y - sp * z1, z2 = sp * y + cp * z1;  // pitch about x
        if (isFinite(x1) && isFinite(y2)) extent = Math.max(extent, Math.abs(x1), Math.abs(y2));
        return [x1, y2, z2];
      });
    });
    var scale = 0.45 * Math.min(w, h) / (extent || 1), light = [-0.4, 0.6, 0.7], ln = Math.hypot(light[0], light[1], light[2]);
    light = light.map(function (c) { return c / ln; });
    var triangles = [];
    moved.forEach(function (f) {
      var a = f[0], b = f[1], c = f[2];
      var u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]], v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
      var n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]], nl = Math.hypot(n[0], n[1], n[2]);
      var shade = 0.25 + 0.75 * (nl > 0 ? Math.abs(n[0] * light[0] + n[1] * light[1] + n[2] * light[2]) / nl : light[2]);
      var colour = "rgb(" + BASE.map(function (x) { return Math.min(255, Math.floor(x * shade + 30 * shade)); }).join(",") + ")";
      for (var k = 1; k < f.length - 1; k++) {
        var tri = [f[0], f[k], f[k + 1]], depth = (tri[0][2] + tri[1][2] + tri[2][2]) / 3;
        if (isFinite(depth)) triangles.push([depth, triangles.length, tri, colour]);
      }
    });
    triangles.sort(function (p, q) { return p[0] - q[0] || p[1] - q[1]; });  // the least z is farthest
    triangles.forEach(function (t) {
      ctx.fillStyle = t[3];
      ctx.beginPath();
      t[2].forEach(function (p, k) {
        var x = w / 2 + p[0] * scale, y = h / 2 - p[1] * scale;
        if (k) ctx.lineTo(x, y); else ctx.moveTo(x, y);
      });
      ctx.closePath();
      ctx.fill();
    });
    return got;
  }
  // Drawn at once for a file of a few MB; a larger one when asked.
  function previewInto(doc, large, whole) {
    var canvas = $("preview"), note = $("preview-note"), ask = $("draw");
    function draw(d) {
      var got = drawScene(d, canvas);
      canvas.hidden = !got.faces.length;
      note.textContent = got.faces.length
        ? got.faces.length + " polygons" + (got.left ? " (" + got.left + " left out: fewer than 3 vertices, or a vertex not there)" : "") +
          ", placed by their nodes (R33) and clones (R35), in one colour; `ob3d preview` draws their materials (R34) too."
        : "No polygons to draw" + (got.left ? " (" + got.left + " left out)" : "") + ".";
    }
    canvas.hidden = true;
    ask.hidden = !large;
    note.textContent = "";
    if (!large) return draw(doc);
    ask.onclick = function () { ask.hidden = true; draw(whole()); };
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
    var chunks = document.querySelectorAll("#tree > .chunk > .row");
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
      var n = c.records ? recordCount(c) : 1;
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
  var shownAt = 0;  // when it was given (performance.now())
  function show(name, buf) {
    last = [name, buf];
    keep(name, buf);
    located = null;
    pane = null;
    foundAt = -1;
    treeOpened = null;
    tagOpened = null;
    selectBytes = null;
    said("");
    $("data-inspector").hidden = true;
    var token = ++run;
    var started = performance.now();
    shownAt = started;
    ["bytesMs", "treeMs", "decodeMs"].forEach(function (k) { delete document.body.dataset[k]; });
    document.body.dataset.state = "decoding";
    ["tree", "findings", "json", "summary"].forEach(function (id) { $(id).innerHTML = ""; });
    $("error").hidden = true;
    $("lenient-note").textContent = "";
    $("download").hidden = true;
    $("inspection").hidden = false;
    status("Decoding " + name + " (" + buf.length + " bytes)…");
    var doc = { chunks: [] }, nodes = [], current = null, items = null, bytes = false, got = 0;
    // a large file keeps a page of records a chunk, not all: its tree reads the others again
    // when shown, and validation and the OB3D-JSON decode it whole when asked
    var lazy = buf.length > AT_ONCE;
    $("write-json").hidden = true;
    ["preview", "draw"].forEach(function (id) { $(id).hidden = true; });
    ["summary", "preview"].forEach(function (id) { $(id).closest("section").hidden = false; });
    $("preview-note").textContent = "";
    $("json-note").textContent = "";
    $("progress").hidden = false;
    $("progress").value = 0;
    var heads = []; // where each chunk stands, as the stream met it
    var settings = OB3D.DEFAULT_SETTINGS;
    try {
      items = OB3D.stream(buf);
    } catch (e) {
      return failed(e);
    }
    function failed(e) {
      if (!(e instanceof OB3D.Ob3dError)) throw e;
      $("progress").hidden = true;
      if (nodes.length) refresh();
      var h = heads[heads.length - 1];
      if (h && h.records && nodes.length) nodes[nodes.length - 1].cut(h.records);
      ["summary", "preview"].forEach(function (id) { $(id).closest("section").hidden = true; });
      $("error").hidden = false;
      $("error-line").textContent = e.message;
      explain(e);
      status(name + " is not a valid file; its bytes are being walked to the failure…");
      if ($("lenient").checked) lenient();
      // the chunks before the failure, read with the settings the codec had reached
      var w = walkOf(buf, prefVariants(settings), e.offset === null ? -1 : e.offset);
      bytesOf(w, token, e.message, function () {
        status(name + " is not a valid file.");
        document.body.dataset.state = "error";
      });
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
            if (item.value === null && lazy) c.total = item.records;
            doc.chunks.push(c);
            heads.push({ at: item.offset, id: item.id, body: item.offset + 8, size: item.size, records: item.records });
            got = 0;
            settings = item.settings;
            current = c;
            if (!bytes) startBytes();
            var made = chunkNode(c, item.index);
            nodes.push(made);
            if (nodes.length <= treeShown) $("tree").appendChild(made.node);
            if (nodes.length === 1) made.node.tabIndex = 0;  // where Tab enters the tree
            if (nodes.length === 1) document.body.dataset.treeMs = String(Math.round(performance.now() - started));
          } else {
            if (!lazy || current.records.length < PAGE) current.records.push(item.record);
            got++;
          }
          if ((k & 255) === 255 && performance.now() > until) break;
        }
      } catch (e) {
        return failed(e);
      }
      refresh();
      var h = heads[heads.length - 1];
      $("progress").value = h ? (h.at + (h.records ? h.size * got / h.records : 0)) / buf.length : 0;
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
        more = treeItem(1, "more more-chunks", [""], null, function () {
          var page = document.createDocumentFragment(), first = treeShown;
          for (var k = treeShown; k < Math.min(nodes.length, treeShown + CHUNKS_PAGE); k++) page.appendChild(nodes[k].node);
          treeShown += CHUNKS_PAGE;
          $("tree").insertBefore(page, more);
          refresh();
          select(nodes[first].node, true);
        });
        $("tree").appendChild(more);
      }
      if (more !== null) {
        more.hidden = left <= 0;
        more.querySelector(".row").textContent = "Show " + Math.min(left, CHUNKS_PAGE) + " more of the " + left + " chunks after these";
      }
    }
    // The bytes are shown as soon as the PREF chunk has given the floats' sizes (the
    // stream's first chunk): a large file's bytes need not wait for its tree.
    var bytesDone = false, textDone = false, found = "";
    function startBytes() {
      bytes = true;
      bytesOf(walkOf(buf, prefVariants(settings), -1), token, "", function () { bytesDone = true; finish(); });
    }
    function finish() {
      if (!bytesDone || !textDone || token !== run || document.body.dataset.state === "error") return;
      $("progress").hidden = true;
      document.body.dataset.state = "done";
      status(name + ": " + doc.chunks.length + " chunks" + found + ".");
    }
    // the document whole: a large file's read again for what needs all of it, when asked
    function whole() { return lazy ? OB3D.decode(buf) : doc; }
    function decoded() {
      refresh();
      $("progress").value = 1;
      $("summary").textContent = summary(name, buf, doc, settings).join("\n");
      if (!nodes.length) document.body.dataset.treeMs = String(Math.round(performance.now() - started));
      document.body.dataset.decodeMs = String(Math.round(performance.now() - started));
      if (!bytes) startBytes();
      previewInto(doc, lazy, whole);
      // validation and the OB3D-JSON are a pass over the whole document each: a large one waits to be asked
      if (buf.length <= AT_ONCE) found = ", " + validateInto(doc, heads) + " findings";
      else {
        var ask = el("button", "", "Validate (" + Math.round(buf.length / 1e6) + " MB: the page waits a few seconds)");
        ask.type = "button";
        ask.id = "validate";
        ask.addEventListener("click", function () { ask.remove(); validateInto(whole(), heads); });
        var li = el("li");
        li.appendChild(ask);
        $("findings").appendChild(li);
      }
      if (buf.length <= AT_ONCE) {
        status("Decoded " + name + ": " + doc.chunks.length + " chunks; writing its OB3D-JSON…");
        jsonPieces(doc, token, function (pieces) { written(pieces); textDone = true; finish(); });
        return;
      }
      var write = $("write-json");
      write.hidden = false;
      write.textContent = "Write the OB3D-JSON (of " + Math.round(buf.length / 1e6) + " MB of file: some seconds, and memory)";
      write.onclick = function () {
        write.hidden = true;
        $("json-note").textContent = "Writing the OB3D-JSON…";
        jsonPieces(whole(), token, written);
      };
      textDone = true;
      finish();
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
    }
    later(step);
  }

  // One selection for the tree and the bytes: opening a chunk or a record in the
  // tree marks its first byte range; clicking a byte range opens and marks its
  // chunk and record in the tree. The line under the bytes says what is selected.
  var treeOpened = null;  // (chunk, record or -1), set for a valid file once its bytes are walked
  var tagOpened = null;  // (chunk, record, tag), likewise
  var selectBytes = null;  // (offset), likewise
  // The bytes' selection opens and selects the chunk and record holding it (which
  // selects no bytes in turn).
  function selectInTree(ci, ri) {
    var chunk = $("tree").querySelectorAll(":scope > .chunk")[ci];
    if (!chunk) return null;
    expand(chunk, true);
    var target = chunk;
    if (ri >= 0) {
      var record = chunk.querySelectorAll(":scope > ul > .record")[ri];
      if (record) {
        expand(record, true);
        target = record;
      }
    }
    select(target, false);
    return target === chunk ? "chunk " + ci : "chunk " + ci + ", record " + ri;
  }
  // The arrow keys in the bytes move the selection: a range at a time (a byte at a
  // time, and a line, in the grid); Home and End to the first and the last.
  function hexKey(e) {
    if (!selectBytes || pane === null || e.altKey || e.ctrlKey || e.metaKey) return;
    var n = pane.w.buf.length, grid = $("grid").checked, sel = pane.selected, at = pane.cursor === undefined ? -1 : pane.cursor;
    var moves = grid
      ? { ArrowDown: at + 16, ArrowUp: at - 16, ArrowRight: at + 1, ArrowLeft: at - 1 }
      : { ArrowDown: sel ? sel[1] : 0, ArrowUp: sel ? sel[0] - 1 : 0 };
    moves.Home = 0;
    moves.End = n - 1;
    if (!(e.key in moves)) return;
    e.preventDefault();
    var to = at < 0 && e.key !== "End" ? 0 : moves[e.key];
    if (to < 0 || to >= n) return;
    $("hex").focus({ preventScroll: true });
    selectBytes(to);
    if (!grid) pane.cursor = pane.selected[0];  // a range is entered at its start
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
    if (window.ob3dMarkTables) window.ob3dMarkTables();  // a tab stop, if it scrolls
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
    $("tree").addEventListener("keydown", treeKey);
    $("hex").addEventListener("keydown", hexKey);
    $("tree").addEventListener("click", treeClick);
    $("grid").addEventListener("change", function () { if (pane !== null && pane.notes !== null) drawPane(); });
    $("goto").addEventListener("submit", function (e) { e.preventDefault(); goTo($("goto-offset").value); });
    $("find").addEventListener("submit", function (e) { e.preventDefault(); find($("find-what").value); });
    $("hex").addEventListener("click", function (e) {
      var row = e.target.closest ? e.target.closest(".hex-row") : null;
      if (!row || e.target.closest("a") || !selectBytes) return;
      var at = e.target.dataset && e.target.dataset.at !== undefined ? e.target.dataset.at : row.querySelector(".off").textContent;
      selectBytes(Number(at));
    });
    window.ob3dInspect = show; // for scripts and tests: show(name, Uint8Array)
    window.ob3dSelectBytes = function (off) { if (selectBytes) selectBytes(off); };  // as a click on that byte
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
