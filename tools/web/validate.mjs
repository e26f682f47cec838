// The Khronos glTF Validator (npm gltf-validator) on one file: prints its summary and every
// message that is an error or a warning; exit 1 when there is one, 2 when the file cannot be read.
//   node tools/web/validate.mjs level.glb [--json report.json]
import { readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';

const require = createRequire(import.meta.url);
const validator = require('gltf-validator');

const args = process.argv.slice(2);
const file = args[0];
const jsonOut = args.indexOf('--json') >= 0 ? args[args.indexOf('--json') + 1] : null;
if (!file) {
  console.error('usage: node tools/web/validate.mjs FILE.glb|FILE.gltf [--json report.json]');
  process.exit(2);
}
let bytes;
try {
  bytes = new Uint8Array(readFileSync(file));
} catch (e) {
  console.error(`error: ${file}: ${e.message}`);
  process.exit(2);
}
const dir = path.dirname(file);
const report = await validator.validateBytes(bytes, {
  uri: path.basename(file),
  maxIssues: 0,
  externalResourceFunction: (uri) =>
    new Promise((resolve, reject) => {
      try { resolve(new Uint8Array(readFileSync(path.join(dir, decodeURIComponent(uri))))); } catch (e) { reject(e.message); }
    }),
});
if (jsonOut) writeFileSync(jsonOut, JSON.stringify(report, null, 1));
const i = report.issues;
const counts = {};
for (const m of i.messages) counts[m.code] = (counts[m.code] || 0) + 1;
console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints` +
  ` (validator ${report.validatorVersion}; ${Object.entries(counts).map(([k, v]) => `${k} x${v}`).join(', ') || 'no messages'})`);
for (const m of i.messages.filter((m) => m.severity <= 1).slice(0, 20))
  console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} at ${m.pointer || '-'}: ${m.message}`);
process.exit(i.numErrors + i.numWarnings > 0 ? 1 : 0);
