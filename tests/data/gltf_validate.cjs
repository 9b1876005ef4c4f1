// Run the Khronos glTF-Validator on one file; print its issue counts and first messages as JSON.
// Usage: node gltf_validate.cjs FILE NODE_PREFIX (where `npm install --prefix NODE_PREFIX gltf-validator` put it).
// External resources are refused: every glTF the toolkit writes is self-contained.
const fs = require('fs');
const path = require('path');
const validator = require(require.resolve('gltf-validator', { paths: [path.join(process.argv[3], 'node_modules')] }));

validator
  .validateBytes(new Uint8Array(fs.readFileSync(process.argv[2])), {
    uri: process.argv[2],
    externalResourceFunction: (uri) => Promise.reject(new Error('external resource ' + uri)),
  })
  .then((report) => {
    const issues = report.issues;
    console.log(JSON.stringify({ errors: issues.numErrors, warnings: issues.numWarnings, messages: issues.messages.slice(0, 5) }));
  });
