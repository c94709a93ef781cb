// The animated character: a skinned glTF, the clip to play (named "holostep", else the first) and
// its two foot joints, with the pose set directly from a time (no accumulated playback state).
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { InputError } from './errors.js';
import { normaliseJointName } from './inputs.js';

export const kClipName = 'holostep';

// Joints match by their name in the file: GLTFLoader renames a node whose name another node
// already has (a mesh named like a joint gets "Foot.L" and the joint "Foot.L_1"), so the name
// comes from the glTF JSON through the loader's node associations.
function fileName(parser, object) {
  const index = parser.associations.get(object)?.nodes;
  const node = index === undefined ? undefined : parser.json.nodes?.[index];
  return node && typeof node.name === 'string' ? node.name : object.name;
}

function findFeet(parser, bones, candidates) {
  const byName = new Map();
  for (const bone of bones) {
    const key = normaliseJointName(fileName(parser, bone));
    if (!byName.has(key)) byName.set(key, bone);
  }
  for (const [left, right] of candidates) {
    const l = byName.get(normaliseJointName(left));
    const r = byName.get(normaliseJointName(right));
    if (l && r && l !== r) return { left: l, right: r };
  }
  return null;
}

// The glTF default material (and many exporters') is fully metallic: without an environment map
// it renders black. The preview has no environment map, so it shows metals as dielectrics.
function makeVisibleWithoutEnvironment(root) {
  root.traverse((o) => {
    if (!o.isMesh) return;
    for (const m of Array.isArray(o.material) ? o.material : [o.material]) {
      if (m && m.isMeshStandardMaterial && m.metalness > 0.5 && !m.metalnessMap) m.metalness = 0.1;
    }
  });
}

export async function loadCharacter(url, footCandidates) {
  // The bytes by a plain fetch, then the parser: GLTFLoader.loadAsync reads the body through a
  // progress stream, and Chromium then at times reports the finished request as aborted (a
  // failed request in the browser test although the file arrived whole).
  let response;
  try {
    response = await fetch(url);
  } catch (e) {
    throw new InputError(url, `the character could not be fetched (${e.message})`);
  }
  if (!response.ok) throw new InputError(url, `the character is missing (HTTP ${response.status})`);
  const bytes = await response.arrayBuffer();
  let gltf;
  try {
    gltf = await new GLTFLoader().parseAsync(bytes, url.slice(0, url.lastIndexOf('/') + 1));
  } catch (e) {
    throw new InputError(url, `is not a loadable glTF binary (${e.message || e})`);
  }
  const root = gltf.scene;
  const skinned = [];
  root.traverse((o) => { if (o.isSkinnedMesh) skinned.push(o); });
  if (skinned.length === 0) throw new InputError(url, 'has no skinned mesh (no skin): nothing to animate');
  if (gltf.animations.length === 0) throw new InputError(url, 'has no animation');
  const clip = gltf.animations.find((c) => c.name === kClipName) ?? gltf.animations[0];

  const bones = [];
  const seen = new Set();
  for (const mesh of skinned) {
    for (const bone of mesh.skeleton.bones) {
      if (!seen.has(bone)) { seen.add(bone); bones.push(bone); }
    }
  }
  const feet = findFeet(gltf.parser, bones, footCandidates);
  if (!feet) {
    const names = bones.map((b) => fileName(gltf.parser, b)).join(', ');
    throw new InputError(url, `has no left/right foot joints with a known name (its joints: ${names}); ` +
      'name them in the plan\'s "foot_joints" or with holostep preview --left-foot/--right-foot');
  }
  makeVisibleWithoutEnvironment(root);

  // Every glTF node's object (the module names joints by node index), and each one's TRS as the
  // file has it, taken before the clip moves anything: the rest pose to return to.
  const byNode = new Map();
  root.traverse((o) => {
    const index = gltf.parser.associations.get(o)?.nodes;
    if (index !== undefined && !byNode.has(index)) byNode.set(index, o);
  });
  const rest = [...byNode.values()].map((o) => [o, o.position.clone(), o.quaternion.clone(), o.scale.clone()]);

  const mixer = new THREE.AnimationMixer(root);
  let action = mixer.clipAction(clip);
  action.play();
  const character = {
    root, skinned, clip, feet,
    // The object three.js made for glTF node `index`, or undefined.
    nodeObject: (index) => byNode.get(index),
    // Every node back at the file's own transform (before the clip plays again, after the
    // module posed joints the clip does not animate). The mixer writes a track only when its
    // value differs from the one it wrote last, so its bindings are made anew from this pose:
    // otherwise the clip's pose at a time it showed before would not come back.
    restoreRest() {
      for (const [o, p, q, sc] of rest) {
        o.position.copy(p);
        o.quaternion.copy(q);
        o.scale.copy(sc);
      }
      mixer.stopAllAction();
      mixer.uncacheRoot(root);
      action = mixer.clipAction(clip);
      action.play();
    },
    footNames: { left: fileName(gltf.parser, feet.left), right: fileName(gltf.parser, feet.right) },
    clipName: clip.name || '(unnamed)',
    namedClip: clip.name === kClipName,
    // The pose at time t of the clip, held at its last frame past the end.
    setTime(t) {
      action.time = THREE.MathUtils.clamp(t, 0, clip.duration);
      mixer.update(0);  // a zero step evaluates the tracks at action.time exactly
      root.updateMatrixWorld(true);
    },
    footPositions() {
      const l = feet.left.getWorldPosition(new THREE.Vector3());
      const r = feet.right.getWorldPosition(new THREE.Vector3());
      return { left: l.toArray(), right: r.toArray() };
    },
    // The skinned meshes' bounds in the current pose (world).
    worldBounds() {
      const box = new THREE.Box3();
      for (const mesh of skinned) {
        mesh.computeBoundingBox();
        box.union(mesh.boundingBox.clone().applyMatrix4(mesh.matrixWorld));
      }
      return box;
    },
  };
  character.setTime(0);
  return character;
}
