// The WebAssembly module (plugin/wasm: the runtime's planner, model and motion, compiled by
// emscripten) behind a small JS face: plan(requestJson) -> planJson, and the pose of a plan on a
// character. Plain ES module without three.js, so node runs it too (tests/wasm/plan_grid.mjs).
// Every call is synchronous once the module is loaded; a refusal throws an Error carrying the
// library's message.

// Copies a JS string into the module's heap as NUL-terminated UTF-8; the caller frees it.
function toHeap(m, text) {
  const size = m.lengthBytesUTF8(text) + 1;
  const ptr = m._malloc(size);
  m.stringToUTF8(text, ptr, size);
  return ptr;
}

function withString(m, text, call) {
  const ptr = toHeap(m, String(text));
  try {
    return call(ptr);
  } finally {
    m._free(ptr);
  }
}

// `url`: holostep_wasm.js (its .wasm beside it is fetched), `options`: emscripten's module
// options, e.g. {wasmBinary} to hand the bytes over instead (node).
export async function loadHoloStep(url, options = {}) {
  const { default: createHoloStep } = await import(url);
  const m = await createHoloStep(options);
  const error = () => m.UTF8ToString(m._holostep_wasm_error());
  let jointCount = 0;
  return {
    // The plan (holostep.plan/1 text, the bytes `holostep plan --request` prints) of a request.
    plan(requestJson) {
      const out = withString(m, requestJson, (p) => m._holostep_wasm_plan(p));
      if (out === 0) throw new Error(error());
      return m.UTF8ToString(out);
    },
    // Another stepping model (holostep.model/1 text) instead of the built-in default.
    setModel(modelJson) {
      if (!withString(m, modelJson, (p) => m._holostep_wasm_set_model(p))) throw new Error(error());
    },
    // The character the poses are for (holostep.skeleton/1 text).
    setCharacter(characterJson) {
      if (!withString(m, characterJson, (p) => m._holostep_wasm_set_character(p))) {
        throw new Error(error());
      }
      jointCount = m._holostep_wasm_joint_count();
      return jointCount;
    },
    get jointCount() { return jointCount; },
    // Starts showing a plan (holostep.plan/1 text) on the character; returns its duration (s).
    startPlan(planJson) {
      if (!withString(m, planJson, (p) => m._holostep_wasm_start_plan(p))) throw new Error(error());
      return m._holostep_wasm_duration();
    },
    // Joint locals at plan time t: 10 floats per joint (translation xyz, rotation xyzw, scale
    // xyz), a view into the module's memory valid until the next call.
    pose(t) {
      const ptr = m._holostep_wasm_pose(t);
      if (ptr === 0) throw new Error(error());
      return new Float32Array(m.HEAPF32.buffer, ptr, jointCount * 10);
    },
    // Model-space transforms of the last pose: 8 floats per joint (rotation xyzw, translation
    // xyz, scale), glTF scene world in metres.
    models() {
      const ptr = m._holostep_wasm_models();
      if (ptr === 0) throw new Error(error());
      return new Float32Array(m.HEAPF32.buffer, ptr, jointCount * 8);
    },
  };
}
