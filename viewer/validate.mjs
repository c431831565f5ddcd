// The Khronos glTF validator (npm gltf-validator) over .glb/.gltf files: one line per file
// with its counts of errors, warnings, infos and hints, each message after it; the exit
// code is 1 when any file has an error (or cannot be read), else 0.
//
//   node viewer/validate.mjs FILE...        (run where node_modules holds gltf-validator)

import { readFile } from 'node:fs/promises';
import path from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(path.join(process.cwd(), 'package.json'));
const validator = require('gltf-validator');

let failed = false;
for (const file of process.argv.slice(2)) {
  let report;
  try {
    const bytes = new Uint8Array(await readFile(file));
    report = await validator.validateBytes(bytes, {
      uri: path.basename(file),
      maxIssues: 100,
      // External resources are read beside the file.
      externalResourceFunction: (uri) => readFile(path.join(path.dirname(file), decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
    });
  } catch (e) {
    console.log(`${file}: cannot be validated: ${e}`);
    failed = true;
    continue;
  }
  const i = report.issues;
  console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints`);
  for (const m of i.messages) console.log(`  ${['error', 'warning', 'info', 'hint'][m.severity]} ${m.code} ${m.pointer ?? ''}: ${m.message}`);
  if (i.numErrors > 0) failed = true;
}
process.exit(failed ? 1 : 0);
