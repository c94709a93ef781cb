// Runs the Khronos glTF validator on each file given (or on every .glb/.gltf of a folder) and
// fails on any error. Usage: node validate.js FILE_OR_DIR... ; exit 0 all valid, 1 an error,
// 2 the validator itself failed or no file was found.
'use strict';
const fs = require('fs');
const path = require('path');
let validator;
try {
  validator = require('gltf-validator');
} catch (e) {
  // Not installed: skip (77) with the fix, or fail when the run requires everything.
  const required = process.env.HOLOSTEP_REQUIRE_SHARED_DATA === '1';
  console.error('validate.js: npm gltf-validator is not installed in tests/gltf/node; run ' +
                'bash scripts/install-node-deps.sh' + (required ? '' : ' (skipped)'));
  process.exit(required ? 1 : 77);
}

function filesOf(args) {
  const out = [];
  for (const a of args) {
    if (fs.statSync(a).isDirectory()) {
      for (const f of fs.readdirSync(a).sort()) {
        if (/\.(glb|gltf)$/i.test(f)) out.push(path.join(a, f));
      }
    } else {
      out.push(a);
    }
  }
  return out;
}

async function validate(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const dir = path.dirname(file);
  const report = await validator.validateBytes(bytes, {
    uri: path.basename(file),
    maxIssues: 0,  // no limit: a truncated report would hide errors and its summary
    externalResourceFunction: (uri) =>
      new Promise((resolve, reject) => {
        fs.readFile(path.join(dir, decodeURIComponent(uri)), (err, data) =>
          err ? reject(err.toString()) : resolve(new Uint8Array(data)));
      }),
  });
  const i = report.issues;
  console.log(`${file}: validator ${report.validatorVersion}: ${i.numErrors} errors, ` +
              `${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints; ` +
              (report.info ? `${report.info.animationCount} animations, skins ${report.info.hasSkins}`
                           : 'no info'));
  const names = ['error', 'warning', 'info', 'hint'];
  for (const m of i.messages) {
    if (m.severity <= 1) console.log(`  ${names[m.severity]} ${m.code} ${m.pointer || ''}: ${m.message}`);
  }
  return i.numErrors;
}

(async () => {
  const files = filesOf(process.argv.slice(2));
  if (files.length === 0) {
    console.error('validate.js: no .glb or .gltf file given');
    process.exit(2);
  }
  let errors = 0;
  for (const f of files) errors += await validate(f);
  console.log(`${files.length} files, ${errors} errors`);
  process.exit(errors > 0 ? 1 : 0);
})().catch((e) => {
  console.error(`validate.js: ${e}`);
  process.exit(2);
});
