// The ground frame of plans and takes (x right, y forward, heading counter-clockwise from +y
// seen from above, metres) and the glTF / three.js world (+Y up, +Z forward, -X right).
import * as THREE from 'three';

// A ground point (x_m, y_m) is world (-x, 0, y).
export function groundToWorld(x_m, y_m, height_m = 0, out = new THREE.Vector3()) {
  return out.set(-x_m, height_m, y_m);
}

// A ground heading h (degrees, CCW from +y) is a rotation about world +Y by h: a foot along +y
// (world +Z) at h = 0 points along (sin h, 0, cos h), i.e. towards -x (the left) for h > 0.
export function headingToYaw(heading_deg) {
  return THREE.MathUtils.degToRad(heading_deg);
}

// Places `object` (authored pointing along +Z, lying on y = 0) at a ground pose.
export function placeOnGround(object, pose, height_m = 0) {
  groundToWorld(pose.x_m, pose.y_m, height_m, object.position);
  object.rotation.set(0, headingToYaw(pose.heading_deg), 0);
  return object;
}

// `pose` seen from `frame` (both ground poses): what the take calls the target, for a plan.
export function relativePose(frame, pose) {
  const h = THREE.MathUtils.degToRad(frame.heading_deg);
  const dx = pose.x_m - frame.x_m;
  const dy = pose.y_m - frame.y_m;
  // The frame's +y axis is (-sin h, cos h), its +x (right) axis (cos h, sin h).
  const right = dx * Math.cos(h) + dy * Math.sin(h);
  const forward = -dx * Math.sin(h) + dy * Math.cos(h);
  let turn = pose.heading_deg - frame.heading_deg;
  turn = ((((turn + 180) % 360) + 360) % 360) - 180;
  if (turn === -180) turn = 180;
  return { dx_m: right, dy_m: forward, gamma_deg: turn };
}
