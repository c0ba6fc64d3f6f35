#!/usr/bin/env node
// tools/validate-gltf.mjs — run the Khronos glTF Validator on one .glb/.gltf file.
//
//   node tools/validate-gltf.mjs <file.glb|file.gltf>
//
// Prints the report summary (errors, warnings, infos, hints) and the first 20 error and
// warning messages with their JSON pointers. Exit status: 0 when the report has no errors, 1 when it
// has errors, 2 when the file cannot be read or the validator cannot parse it at all.
// External resources are never loaded: sketchlift's outputs embed every buffer.
import { readFileSync } from 'node:fs';
import { basename } from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const validator = require('gltf-validator');

const file = process.argv[2];
if (!file || process.argv.length > 3) {
  console.error('usage: node tools/validate-gltf.mjs <file.glb|file.gltf>');
  process.exit(2);
}

let bytes;
try {
  bytes = new Uint8Array(readFileSync(file));
} catch (err) {
  console.error(`cannot read ${file}: ${err.message}`);
  process.exit(2);
}

let report;
try {
  report = await validator.validateBytes(bytes, {
    uri: basename(file),
    maxIssues: 0,
    writeTimestamp: false,
    externalResourceFunction: (uri) => Promise.reject(`external resource "${uri}" not allowed`),
  });
} catch (err) {
  console.error(`validator could not process ${file}: ${err}`);
  process.exit(2);
}

const issues = report.issues;
console.log(`${file}: errors: ${issues.numErrors}, warnings: ${issues.numWarnings}, ` +
            `infos: ${issues.numInfos}, hints: ${issues.numHints}`);
const severityName = ['error', 'warning', 'info', 'hint'];
const shown = issues.messages.filter((message) => message.severity <= 1);
const maxShown = 20;
for (const message of shown.slice(0, maxShown)) {
  console.log(`  ${severityName[message.severity]} ${message.code} at ${message.pointer ?? '-'}: ` +
              `${message.message}`);
}
if (shown.length > maxShown) console.log(`  ... and ${shown.length - maxShown} more`);
process.exit(issues.numErrors > 0 ? 1 : 0);
