// The JavaScript parser kaitai-struct-compiler makes from ob3d.ksy, on files:
//   node run.cjs NODE_MODULES PARSER.js parse FILE...      one line a file: "ok" or "refused: <why>"
//   node run.cjs NODE_MODULES PARSER.js bench FILE REPEAT  the bench's JSON: times after a warm-up, peak memory
"use strict";
const fs = require("fs");
const path = require("path");
const Module = require("module");

const [modules, parserPath, op, ...rest] = process.argv.slice(2);
// the parser requires 'kaitai-struct/KaitaiStream': resolve it from the given node_modules
process.env.NODE_PATH = modules;
Module._initPaths();
const KaitaiStream = require("kaitai-struct/KaitaiStream");
const exported = require(path.resolve(parserPath));
const Root = Object.values(exported).find((v) => typeof v === "function") || exported;

function parse(bytes) {
  return new Root(new KaitaiStream(bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.length)));
}

function peakMib() {
  const line = fs.readFileSync("/proc/self/status", "utf8").split("\n").find((l) => l.startsWith("VmHWM:"));
  return line ? Number(line.split(/\s+/)[1]) / 1024 : 0;
}

if (op === "parse") {
  for (const file of rest) {
    try {
      parse(fs.readFileSync(file));
      console.log("ok");
    } catch (e) {
      console.log(`refused: ${String(e && e.message ? e.message : e).split("\n")[0]}`);
    }
  }
} else if (op === "bench") {
  const [file, repeat] = rest;
  const bytes = fs.readFileSync(file);
  const times = [];
  for (let run = 0; run <= Number(repeat); run++) {
    const start = process.hrtime.bigint();
    try {
      parse(bytes);
    } catch (e) {
      // a file the parser refuses: why, in one line, and no figures
      console.error(`refused: ${String(e && e.message ? e.message : e).split("\n")[0]}`);
      process.exit(1);
    }
    const spent = Number(process.hrtime.bigint() - start) / 1e9;
    if (run > 0) times.push(spent);
  }
  console.log(JSON.stringify({ op: "decode", bytes: bytes.length, times, peak_rss_mib: Math.round(peakMib() * 100) / 100 }));
} else {
  console.error("usage: node run.cjs NODE_MODULES PARSER.js parse FILE... | bench FILE REPEAT");
  process.exit(2);
}
