// Runs the Khronos glTF validator on each file given; prints every error and warning and exits 1 when
// any file has an error or a warning. Usage: node validate_gltf.mjs VALIDATOR_DIR FILE...
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';

const [validatorDir, ...files] = process.argv.slice(2);
if (!validatorDir || files.length === 0) {
  console.error('usage: node validate_gltf.mjs VALIDATOR_DIR FILE...');
  process.exit(2);
}
const require = createRequire(path.join(validatorDir, 'package.json'));
let validator;
try {
  validator = require(validatorDir);
} catch (e) {
  console.error(`gltf-validator not found in ${validatorDir} (scripts/install-deps --test installs it): ${e.message}`);
  process.exit(2);
}
let failed = false;
for (const file of files) {
  const report = await validator.validateBytes(new Uint8Array(readFileSync(file)), {
    uri: path.basename(file),
    maxIssues: 100,
    externalResourceFunction: () => Promise.reject(new Error('no external resources')),
  });
  const { numErrors, numWarnings, numInfos, messages } = report.issues;
  console.log(`${path.basename(file)}: ${numErrors} errors, ${numWarnings} warnings, ${numInfos} infos`);
  for (const m of messages) if (m.severity <= 1) console.log(`  [${m.severity === 0 ? 'error' : 'warning'}] ${m.code} ${m.pointer ?? ''}: ${m.message}`);
  if (numErrors > 0 || numWarnings > 0) failed = true;
}
process.exit(failed ? 1 : 0);
