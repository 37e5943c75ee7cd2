#!/usr/bin/env node
// SPDX-License-Identifier: BSD-3-Clause
// Validates glTF 2.0 files (.gltf with its .bin, or .glb) with the Khronos glTF Validator (the npm package
// gltf-validator, which tools/install-deps.sh installs into tools/node_modules when npm is present).
// Prints one line per file: errors, warnings, infos, hints, and each error or warning's code and
// pointer. Exits 1 when a file has an error or a warning, 2 when the validator is missing or a file
// cannot be read.
// Usage: tools/validate_gltf.js FILE...
'use strict';
const fs = require('fs');
const path = require('path');

let validator;
try {
  validator = require(path.join(__dirname, 'node_modules', 'gltf-validator'));
} catch (e) {
  try {
    validator = require('gltf-validator');
  } catch (e2) {
    console.error('validate_gltf: the npm package gltf-validator is not installed (tools/install-deps.sh)');
    process.exit(2);
  }
}

async function validate(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 100,
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)), (err, data) =>
          err ? reject(err.toString()) : resolve(new Uint8Array(data)));
      }),
  });
  const i = report.issues;
  const bad = i.messages.filter((m) => m.severity <= 1);
  console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ` +
              `${i.numHints} hints` + bad.map((m) => `; ${m.code} at ${m.pointer}: ${m.message}`).join(''));
  return i.numErrors === 0 && i.numWarnings === 0;
}

(async () => {
  const files = process.argv.slice(2);
  if (files.length === 0) {
    console.error('usage: tools/validate_gltf.js FILE...');
    process.exit(2);
  }
  let ok = true;
  for (const file of files) {
    try {
      ok = (await validate(file)) && ok;
    } catch (e) {
      console.error(`validate_gltf: ${file}: ${e}`);
      process.exit(2);
    }
  }
  process.exit(ok ? 0 : 1);
})();
