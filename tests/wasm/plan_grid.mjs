// node plan_grid.mjs MODULE_DIR REQUESTS.jsonl OUT.jsonl
//
// Plans every request (one JSON object per line) with the WebAssembly module the web preview
// loads (MODULE_DIR/holostep_wasm.js and .wasm: the same two files, the .wasm bytes handed over
// so nothing is fetched) and writes one line per request: the plan JSON, or
// {"schema": "holostep.plan-error/1", "error": "..."}. The last line of stdout is a JSON summary
// with the time per plan call. module_grid_test.py compares the lines with `holostep plan`.
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';
import { loadHoloStep } from '../../samples/viewer/page/js/wasm_module.js';

const [moduleDir, requestsPath, outPath] = process.argv.slice(2);
if (!moduleDir || !requestsPath || !outPath) {
  console.error('usage: node plan_grid.mjs MODULE_DIR REQUESTS.jsonl OUT.jsonl');
  process.exit(2);
}
const url = pathToFileURL(join(moduleDir, 'holostep_wasm.js')).href;
const wasmBinary = readFileSync(join(moduleDir, 'holostep_wasm.wasm'));
const holostep = await loadHoloStep(url, { wasmBinary });
const requests = readFileSync(requestsPath, 'utf8').split('\n').filter((l) => l.trim() !== '');
const lines = [];
const times = [];
for (const request of requests) {
  const t0 = performance.now();
  try {
    lines.push(holostep.plan(request).trimEnd());
  } catch (e) {
    lines.push(JSON.stringify({ schema: 'holostep.plan-error/1', error: e.message }));
  }
  times.push(performance.now() - t0);
}
writeFileSync(outPath, lines.join('\n') + '\n');
const sorted = [...times].sort((a, b) => a - b);
console.log(JSON.stringify({
  plans: requests.length,
  mean_ms: times.reduce((a, b) => a + b, 0) / times.length,
  median_ms: sorted[Math.floor(sorted.length / 2)],
  max_ms: sorted[sorted.length - 1],
}));
