// Compile a .ksy (given as JSON on stdin: the compiler's JavaScript build takes the
// parsed YAML) for one language, writing its files into a folder:
//   node compile.js NODE_MODULES LANGUAGE OUT_DIR < ob3d.json
"use strict";
const fs = require("fs");
const path = require("path");
const compiler = require(require.resolve("kaitai-struct-compiler", { paths: [process.argv[2]] }));
const ksy = JSON.parse(fs.readFileSync(0, "utf8"));
compiler.compile(process.argv[3], ksy, null, false).then((files) => {
  for (const [name, text] of Object.entries(files)) fs.writeFileSync(path.join(process.argv[4], name), text);
  console.log(`kaitai-struct-compiler ${compiler.version}: ${Object.keys(files).join(" ")}`);
}).catch((e) => {
  console.error(String((e && e.stack) || e).split("\n")[0]);
  process.exit(1);
});
