// Picking a goal on the ground (interactive mode): press the left button where the pelvis should
// go and, to set its heading, drag towards where it should face; release to plan. A click without
// a drag keeps the current heading. The camera then orbits with the right button. While the
// panel places obstacles, a press places one (or with shift or alt removes one) instead.
import * as THREE from 'three';
import { placeOnGround } from './ground_frame.js';

// A drag shorter than this (CSS pixels) is a click: the heading stays.
const kDragThreshold_px = 8;

// `stage`: main.js's (camera, renderer, controls); `marker`: markers.js goalMarker();
// `currentHeading()`: the heading a click keeps (degrees); `onGoal({x_m, y_m, heading_deg})`;
// `placing()`: whether a press places obstacles; `onPlace({x_m, y_m}, remove)`.
export function makeGoalPicker(stage, marker, currentHeading, onGoal, placing = () => false, onPlace = () => {}) {
  const canvas = stage.renderer.domElement;
  stage.controls.mouseButtons = { LEFT: null, MIDDLE: THREE.MOUSE.DOLLY, RIGHT: THREE.MOUSE.ROTATE };
  const ray = new THREE.Raycaster();
  const ground = new THREE.Plane(new THREE.Vector3(0, 1, 0), 0);
  let press = null;  // {x_m, y_m, px, py} while the button is down

  // The ground point (plan frame) under a pointer event, or null above the horizon.
  const groundAt = (event) => {
    const r = canvas.getBoundingClientRect();
    const ndc = new THREE.Vector2(((event.clientX - r.left) / r.width) * 2 - 1,
      -((event.clientY - r.top) / r.height) * 2 + 1);
    ray.setFromCamera(ndc, stage.camera);
    const hit = ray.ray.intersectPlane(ground, new THREE.Vector3());
    return hit ? { x_m: -hit.x, y_m: hit.z } : null;
  };
  const headingTowards = (from, to) =>
    THREE.MathUtils.radToDeg(Math.atan2(-(to.x_m - from.x_m), to.y_m - from.y_m));
  const goalOf = (event) => {
    const at = groundAt(event);
    const dragged = at && Math.hypot(event.clientX - press.px, event.clientY - press.py) >= kDragThreshold_px;
    return { x_m: press.x_m, y_m: press.y_m, heading_deg: dragged ? headingTowards(press, at) : currentHeading() };
  };

  canvas.addEventListener('pointerdown', (event) => {
    if (event.button !== 0) return;
    const at = groundAt(event);
    if (!at) return;
    if (placing()) {
      onPlace(at, event.shiftKey || event.altKey);
      return;
    }
    press = { ...at, px: event.clientX, py: event.clientY };
    placeOnGround(marker, { ...at, heading_deg: currentHeading() });
    marker.visible = true;
  });
  canvas.addEventListener('pointermove', (event) => {
    if (!press) return;
    placeOnGround(marker, goalOf(event));
  });
  const release = (event) => {
    if (!press) return;
    const goal = goalOf(event);
    press = null;
    placeOnGround(marker, goal);
    onGoal(goal);
  };
  canvas.addEventListener('pointerup', release);
  canvas.addEventListener('pointercancel', () => { press = null; marker.visible = false; });
  return { hide() { marker.visible = false; } };
}
