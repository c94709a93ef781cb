// The character driven by the WebAssembly module: the same motion as `holostep animate`
// (runtime/motion, the loader's Character from holostep.skeleton/1), evaluated at the exact
// plan time of each frame and written into the glTF's joints as three.js made them. Joints are
// found by glTF node index, so names (renamed by three.js when two nodes share one) never matter.
import { InputError } from './errors.js';

const kLocalFloats = 10;  // translation xyz, rotation xyzw, scale xyz (wasm_module.js pose())

// `character`: character.js's; `characterText`/`characterFile`: the holostep.skeleton/1 text and
// its file name; `runtime`: wasm_module.js's. Throws an InputError naming the file when the
// character does not fit the glTF or the module refuses it.
export function makeDrivenCharacter(character, characterText, characterFile, runtime) {
  let description;
  try {
    description = JSON.parse(characterText);
  } catch (e) {
    throw new InputError(characterFile, `is not JSON (${e.message})`);
  }
  try {
    runtime.setCharacter(characterText);
  } catch (e) {
    throw new InputError(characterFile, e.message);
  }
  const bones = description.joints.map((joint, i) => {
    const o = character.nodeObject(joint.node);
    if (!o) {
      throw new InputError(characterFile, `joints[${i}] (${joint.name}) names glTF node ${joint.node}, ` +
        'which the character file does not have: was it written for another .glb?');
    }
    return o;
  });
  let duration = 0;
  return {
    sceneScale: description.scene_scale,
    jointCount: bones.length,
    get duration_s() { return duration; },
    // Starts a plan (holostep.plan/1 text); the module checks it against the character.
    start(planText) {
      duration = runtime.startPlan(planText);
      return duration;
    },
    // The module's pose at plan time t into the joints, then the world matrices.
    setTime(t) {
      const p = runtime.pose(t);
      for (let j = 0; j < bones.length; j++) {
        const o = bones[j];
        const k = j * kLocalFloats;
        o.position.set(p[k], p[k + 1], p[k + 2]);
        o.quaternion.set(p[k + 3], p[k + 4], p[k + 5], p[k + 6]);
        o.scale.set(p[k + 7], p[k + 8], p[k + 9]);
      }
      character.root.updateMatrixWorld(true);
    },
    // The module's own model-space position of joint j in the last pose (metres, glTF world):
    // what three.js must agree with once the scene scale is applied.
    modelPosition(j) {
      const m = runtime.models();
      return [m[j * 8 + 4], m[j * 8 + 5], m[j * 8 + 6]];
    },
  };
}
