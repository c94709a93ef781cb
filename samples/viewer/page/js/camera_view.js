// The camera: framing a box (the character where it starts and ends, every footprint, the start
// and the target) from behind the start pose, above and a little to its left, or from straight
// above (the top view: nothing stands between the eye and the footprints).
import * as THREE from 'three';

// The default view's direction from the centre (+Z is the character's forward at the start).
const kPerspectiveDirection = new THREE.Vector3(0.3, 2.5, -1).normalize();
// The top view looks down, tilted this little towards +Z so the orbit controls keep their up
// and the character's forward is up on the screen.
const kTopDirection = new THREE.Vector3(0, 1, -1e-3).normalize();
const kMinRadius_m = 0.6;

// The part of the canvas the panel and the timeline leave free, in normalised device
// coordinates: what the framing fills.
function freeArea(stage) {
  const view = stage.renderer.domElement;
  const w = view.clientWidth || 1;
  const h = view.clientHeight || 1;
  const panel = document.getElementById('panel');
  const timeline = document.getElementById('timeline');
  const panelRight = panel && !panel.hidden ? (panel.offsetLeft + panel.offsetWidth) / w * 2 - 1 : -1;
  const timelineTop = timeline ? 1 - timeline.offsetTop / h * 2 : -1;
  return { left: Math.min(panelRight, 0.2), right: 1, bottom: Math.max(timelineTop, -1), top: 1 };
}

export function makeCameraView(stage) {
  let top = false;
  let box = null;
  const corners = (b) => {
    const out = [];
    for (const x of [b.min.x, b.max.x]) for (const y of [b.min.y, b.max.y]) for (const z of [b.min.z, b.max.z]) {
      out.push(new THREE.Vector3(x, y, z));
    }
    return out;
  };
  const sees = (b, margin = 0.02) => {
    const free = freeArea(stage);
    return corners(b).every((c) => {
      const p = c.clone().project(stage.camera);
      return p.z < 1 && p.x >= free.left + margin && p.x <= free.right - margin &&
        p.y >= free.bottom + margin && p.y <= free.top - margin;
    });
  };
  const place = (centre, direction, distance) => {
    const camera = stage.camera;
    camera.position.copy(centre).addScaledVector(direction, distance);
    stage.controls.target.copy(centre);
    camera.near = distance / 100;
    camera.far = distance * 10;
    camera.updateProjectionMatrix();
    stage.controls.update();
  };
  const frame = () => {
    if (!box) return;
    const centre = box.getCenter(new THREE.Vector3());
    const size = box.getSize(new THREE.Vector3());
    const camera = stage.camera;
    const fov = THREE.MathUtils.degToRad(camera.fov);
    let radius;
    if (top) {  // the ground extent, seen from above
      centre.y = 0;
      radius = Math.max(0.5 * Math.hypot(size.x, size.z), kMinRadius_m);
    } else {
      centre.y = 0.3 * box.max.y;
      radius = Math.max(size.length() / 2, kMinRadius_m);
    }
    // The view is shifted right of the panel, which covers the left of the canvas.
    const view = stage.renderer.domElement;
    const free = freeArea(stage);
    const shift = (free.left + 1) / 4 * view.clientWidth;
    camera.setViewOffset(view.clientWidth, view.clientHeight, -shift, 0, view.clientWidth, view.clientHeight);
    // The nearest distance at which the box's corners fit in the free area (bisection around
    // the distance at which its sphere fits), so the scene is as large as the canvas allows.
    const direction = top ? kTopDirection : kPerspectiveDirection;
    const sphere = radius / Math.sin(fov / 2) / Math.min(1, camera.aspect);
    let near = 0.2 * sphere;
    let far = 2 * sphere;
    place(centre, direction, far);
    for (let i = 0; i < 10 && !sees(box); i++) {
      far *= 2;
      place(centre, direction, far);
    }
    for (let i = 0; i < 24; i++) {
      const mid = 0.5 * (near + far);
      place(centre, direction, mid);
      if (sees(box)) far = mid;
      else near = mid;
    }
    place(centre, direction, far);
  };
  return {
    get top() { return top; },
    // Frames `b` (world box) in the current view.
    frame(b) {
      box = b.clone();
      frame();
    },
    setTop(on) {
      top = Boolean(on);
      frame();
    },
    // True when every corner of `b` projects inside the free part of the canvas.
    sees,
  };
}
