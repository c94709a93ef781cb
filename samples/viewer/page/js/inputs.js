// Reads the preview's inputs (the manifest, holostep.plan/1, holostep.take/1) and checks each
// field the page draws, so a wrong or mismatched file fails with its name and the reason instead
// of drawing nothing. `holostep preview` makes the same checks before it writes a folder
// (samples/cli/preview_inputs.cpp); these catch a folder edited or assembled by hand.
import { InputError } from './errors.js';

export async function fetchText(url, what) {
  let response;
  try {
    response = await fetch(url);
  } catch (e) {
    throw new InputError(url, `${what} could not be fetched (${e.message})`);
  }
  if (!response.ok) throw new InputError(url, `${what} is missing (HTTP ${response.status})`);
  return response.text();
}

export async function fetchJson(url, what) {
  const text = await fetchText(url, what);
  try {
    return JSON.parse(text);
  } catch (e) {
    throw new InputError(url, `${what} is not JSON (${e.message})`);
  }
}

// "holostep.plan/1" (or "holostep.plan/1.2"): a reader refuses another major version.
function checkSchema(json, file, family, what) {
  const schema = json && typeof json === 'object' ? json.schema : undefined;
  if (typeof schema !== 'string') {
    throw new InputError(file, `is not ${what}: no "schema" string (expected "${family}/1")`);
  }
  const match = /^(holostep\.[a-z-]+)\/(\d+)(\.\d+)?$/.exec(schema);
  if (!match || match[1] !== family) {
    throw new InputError(file, `is "${schema}", not ${what} ("${family}/1")`);
  }
  if (match[2] !== '1') {
    throw new InputError(file, `is ${schema}: this preview reads major version 1 only`);
  }
}

function field(obj, key, where, file) {
  if (obj === null || typeof obj !== 'object' || !(key in obj)) {
    throw new InputError(file, `${where}${key} is missing`);
  }
  return obj[key];
}

function finite(obj, key, where, file) {
  const v = field(obj, key, where, file);
  if (typeof v !== 'number' || !Number.isFinite(v)) {
    throw new InputError(file, `${where}${key} is not a finite number (${JSON.stringify(v)})`);
  }
  return v;
}

function footName(obj, key, where, file, allowNull = false) {
  const v = field(obj, key, where, file);
  if (allowNull && v === null) return null;
  if (v !== 'left' && v !== 'right') {
    throw new InputError(file, `${where}${key} is ${JSON.stringify(v)}, not "left" or "right"`);
  }
  return v;
}

function count(obj, key, where, file) {
  const v = finite(obj, key, where, file);
  if (!Number.isInteger(v) || v < 0) {
    throw new InputError(file, `${where}${key} is not a count (${v})`);
  }
  return v;
}

function groundPose(obj, where, file) {
  return {
    x_m: finite(obj, 'x_m', where, file),
    y_m: finite(obj, 'y_m', where, file),
    heading_deg: finite(obj, 'heading_deg', where, file),
  };
}

function restPose(obj, where, file) {
  return {
    pelvis: groundPose(field(obj, 'pelvis', where, file), `${where}pelvis.`, file),
    left: groundPose(field(obj, 'left', where, file), `${where}left.`, file),
    right: groundPose(field(obj, 'right', where, file), `${where}right.`, file),
  };
}

function list(obj, key, file) {
  const v = field(obj, key, '', file);
  if (!Array.isArray(v)) throw new InputError(file, `${key} is not a list`);
  return v;
}

export function readPlan(json, file) {
  checkSchema(json, file, 'holostep.plan', 'a stepping plan');
  const footprints = list(json, 'footprints', file).map((fp, i) => {
    const where = `footprints[${i}].`;
    const pose = groundPose(fp, where, file);
    const lift = finite(fp, 'lift_s', where, file);
    const land = finite(fp, 'land_s', where, file);
    if (land < lift) throw new InputError(file, `${where}land_s ${land} is before lift_s ${lift}`);
    return { index: i + 1, foot: footName(fp, 'foot', where, file), ...pose, lift_s: lift, land_s: land };
  });
  const stepCount = count(json, 'step_count', '', file);
  if (stepCount !== footprints.length) {
    throw new InputError(file, `step_count is ${stepCount} but there are ${footprints.length} footprints`);
  }
  const strategy = field(json, 'strategy', '', file);
  if (typeof strategy !== 'string') throw new InputError(file, 'strategy is not a string');
  const duration = finite(json, 'duration_s', '', file);
  if (duration <= 0) throw new InputError(file, `duration_s is ${duration}, not positive`);
  const bodyHeight = 'body_height_m' in json ? finite(json, 'body_height_m', '', file) : 1.75;
  return {
    file,
    startingFoot: footName(json, 'starting_foot', '', file),
    stepCount,
    strategy,
    probabilities: json.probabilities ?? null,
    start: restPose(field(json, 'start', '', file), 'start.', file),
    final: restPose(field(json, 'final', '', file), 'final.', file),
    footprints,
    durationS: duration,
    bodyHeightM: bodyHeight > 0 ? bodyHeight : 1.75,
    overrides: Array.isArray(json.overrides) ? json.overrides : [],
    extrapolated: json.extrapolated === true,
    footJoints: json.foot_joints ?? null,
  };
}

export function readTake(json, file) {
  checkSchema(json, file, 'holostep.take', 'an analysed take');
  const stances = list(json, 'stances', file).map((s, i) => {
    const where = `stances[${i}].`;
    return {
      foot: footName(s, 'foot', where, file),
      ...groundPose(s, where, file),
      start_s: finite(s, 'start_s', where, file),
      end_s: finite(s, 'end_s', where, file),
    };
  });
  const target = json.target && typeof json.target === 'object' ? json.target : null;
  return {
    file,
    take: typeof json.take === 'string' ? json.take : file,
    startingFoot: footName(json, 'starting_foot', '', file, true),
    stepCount: count(json, 'step_count', '', file),
    strategy: typeof json.strategy === 'string' ? json.strategy : null,
    stances,
    initialPelvis: json.initial_pelvis ? groundPose(json.initial_pelvis, 'initial_pelvis.', file) : null,
    finalPelvis: json.final_pelvis ? groundPose(json.final_pelvis, 'final_pelvis.', file) : null,
    target: target && Number.isFinite(target.dx_m) && Number.isFinite(target.dy_m)
      ? { dx_m: target.dx_m, dy_m: target.dy_m, gamma_deg: Number(json.gamma_deg) }
      : null,
  };
}

// preview.json (holostep.preview/1): which files to show. docs/viewer.md.
export function readManifest(json, file) {
  checkSchema(json, file, 'holostep.preview', 'a preview manifest');
  const items = list(json, 'items', file);
  if (items.length === 0) throw new InputError(file, 'items is empty');
  return items.map((item, i) => {
    const where = `items[${i}].`;
    const str = (key, optional) => {
      const v = item?.[key];
      if (optional && (v === undefined || v === null)) return null;
      if (typeof v !== 'string' || v === '') throw new InputError(file, `${where}${key} is not a file name`);
      return v;
    };
    return {
      name: str('name', true) ?? `item ${i + 1}`,
      glb: str('glb'),
      plan: str('plan'),
      take: str('take', true),
      takeMotion: str('take_motion', true),
      skeleton: str('skeleton', true),
      skeletonNote: typeof item.skeleton_note === 'string' ? item.skeleton_note : null,
      obstacles: str('obstacles', true),
      footJoints: item.foot_joints ?? null,
    };
  });
}

// The manifest's WebAssembly module (null when the preview was written without it) and why not.
export function readManifestModule(json, file) {
  const module = json.module ?? null;
  if (module !== null && (typeof module !== 'string' || module === '')) {
    throw new InputError(file, 'module is not a file name');
  }
  return { module, note: typeof json.module_note === 'string' ? json.module_note : null };
}

// Foot joint names compare as three.js binds them (PropertyBinding.sanitizeNodeName), in lower
// case: "mixamorig:LeftFoot" and "mixamorigLeftFoot" are the same joint.
export function normaliseJointName(name) {
  return String(name).replace(/\s/g, '_').replace(/[[\]./:]/g, '').toLowerCase();
}

// The candidate (left, right) pairs: the file's own names first, then the common ones.
export function footJointCandidates(namesJson, file, ...preferred) {
  if (!namesJson || !Array.isArray(namesJson.pairs)) {
    throw new InputError(file, 'has no "pairs" list of foot joint names');
  }
  const pairs = [];
  for (const p of preferred) {
    if (p && typeof p.left === 'string' && typeof p.right === 'string') pairs.push([p.left, p.right]);
  }
  return pairs.concat(namesJson.pairs);
}

// holostep.take-motion/1 (`holostep analyze --motion`): the person's feet, pelvis and head at
// rate_hz in the take frame; a sample is [x, y, z] or null (not seen).
export function readTakeMotion(json, file) {
  checkSchema(json, file, 'holostep.take-motion', "a take's motion");
  const rate = finite(json, 'rate_hz', '', file);
  if (rate <= 0) throw new InputError(file, `rate_hz is ${rate}, not positive`);
  const samples = count(json, 'samples', '', file);
  const points = field(json, 'points', '', file);
  const track = (key, optional) => {
    const v = field(points, key, 'points.', file);
    if (optional && v === null) return null;
    if (!Array.isArray(v) || v.length !== samples) {
      throw new InputError(file, `points.${key} is not a list of ${samples} samples`);
    }
    v.forEach((p, i) => {
      if (p !== null && !(Array.isArray(p) && p.length === 3 && p.every(Number.isFinite))) {
        throw new InputError(file, `points.${key}[${i}] is not [x, y, z] or null`);
      }
    });
    return v;
  };
  return {
    file,
    rateHz: rate,
    startS: finite(json, 'start_s', '', file),
    samples,
    tracks: {
      left_foot: track('left_foot'), right_foot: track('right_foot'),
      pelvis: track('pelvis'), head: track('head', true),
    },
  };
}
