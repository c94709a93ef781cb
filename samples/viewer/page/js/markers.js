// What the preview draws on the ground: the planned footprints (filled, numbered in order, one
// colour per foot), the captured stances (dashed outlines), and the start and target poses (feet
// outlines and a pelvis arrow). Every marker is authored pointing along +Z on y = 0 and placed by
// its ground pose (ground_frame.js).
import * as THREE from 'three';
import { placeOnGround } from './ground_frame.js';

export const kColours = {
  left: 0x2f7fe0,
  right: 0xe0602f,
  capturedLeft: 0x7fd4ff,
  capturedRight: 0xffc266,
  start: 0x9aa0a6,
  target: 0x2fbf5f,
  goal: 0xd94fd9,
};

// Heights above the ground, so overlapping layers do not fight for depth.
const kFillHeight_m = 0.002;
const kStartHeight_m = 0.004;
const kCapturedHeight_m = 0.006;
const kTargetHeight_m = 0.008;
const kGoalHeight_m = 0.01;
const kCapturedRenderOrder = 5;  // after the scene, before the person of the take (20)
const kLabelHeight_m = 0.03;
// Foot size relative to body height (anthropometric tables put foot length near 0.152 bh).
const kFootLength_bh = 0.15;
const kFootWidth_per_length = 0.38;
// Opacity of a planned footprint before its foot lands, while the foot swings to it, and after.
const kFutureOpacity = 0.3;
const kSwingOpacity = 0.6;

// A sole outline in the foot's frame (x to the foot's left, z forward), the reference point
// (docs/formats.md: between ankle and ball) at the origin. `medialSign` is -1 for a left foot
// (its big toe is on its right, -x) and +1 for a right foot.
function soleOutline(length_m, medialSign) {
  const width = kFootWidth_per_length * length_m;
  const heelZ = -0.45 * length_m;
  const toeZ = 0.55 * length_m;
  const rHeel = 0.32 * width;
  const rToe = 0.5 * width;
  const toe = new THREE.Vector2(medialSign * 0.08 * width, toeZ - rToe);
  const heel = new THREE.Vector2(0, heelZ + rHeel);
  const points = [];
  const n = 14;
  for (let i = 0; i <= n; i++) {  // toe arc, from the +x side over the front to -x
    const a = (Math.PI * i) / n;
    points.push(new THREE.Vector2(toe.x + rToe * Math.cos(a), toe.y + rToe * Math.sin(a)));
  }
  for (let i = 0; i <= n; i++) {  // heel arc, from -x round the back to +x
    const a = Math.PI + (Math.PI * i) / n;
    points.push(new THREE.Vector2(heel.x + rHeel * Math.cos(a), heel.y + rHeel * Math.sin(a)));
  }
  return points;  // (x, z) pairs
}

function fillGeometry(outline) {
  // THREE.Shape is in (x, y); lay it on the ground with shape y -> world z.
  const shape = new THREE.Shape(outline.map((p) => new THREE.Vector2(p.x, p.y)));
  const g = new THREE.ShapeGeometry(shape);
  g.rotateX(Math.PI / 2);
  return g;
}

// A flat band of `width_m` along a closed outline; dashed when dash_m > 0. (WebGL draws lines one
// pixel wide, too thin to read, hence triangles.)
function ribbonGeometry(outline, width_m, dash_m = 0, gap_m = 0) {
  const positions = [];
  const half = width_m / 2;
  const period = dash_m + gap_m;
  let travelled = 0;
  const quad = (a, b, nx, nz) => {
    const v = [
      [a.x + nx * half, a.y + nz * half], [a.x - nx * half, a.y - nz * half],
      [b.x - nx * half, b.y - nz * half], [b.x + nx * half, b.y + nz * half],
    ];
    for (const i of [0, 1, 2, 0, 2, 3]) positions.push(v[i][0], 0, v[i][1]);
  };
  for (let i = 0; i < outline.length; i++) {
    const p = outline[i];
    const q = outline[(i + 1) % outline.length];
    const len = p.distanceTo(q);
    if (len === 0) continue;
    const nx = -(q.y - p.y) / len;
    const nz = (q.x - p.x) / len;
    if (period === 0) {
      quad(p, q, nx, nz);
    } else {
      let s = 0;
      while (s < len) {  // split the segment at dash boundaries
        const phase = (travelled + s) % period;
        const on = phase < dash_m;
        const step = Math.min(len - s, on ? dash_m - phase : period - phase);
        if (on) quad(p.clone().lerp(q, s / len), p.clone().lerp(q, (s + step) / len), nx, nz);
        s += step;
      }
    }
    travelled += len;
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  return g;
}

function flatMaterial(colour, opacity = 1) {
  return new THREE.MeshBasicMaterial({
    color: colour, side: THREE.DoubleSide, transparent: opacity < 1, opacity, depthWrite: false,
  });
}

// A number on a round badge (planned) or plain outlined text (captured), facing the camera.
function label(text, colour, size_m, badge) {
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = 64;
  const c = canvas.getContext('2d');
  const css = `#${colour.toString(16).padStart(6, '0')}`;
  if (badge) {
    c.fillStyle = css;
    c.beginPath();
    c.arc(32, 32, 30, 0, 2 * Math.PI);
    c.fill();
    c.lineWidth = 3;
    c.strokeStyle = '#ffffff';
    c.stroke();
  }
  c.font = 'bold 36px sans-serif';
  c.textAlign = 'center';
  c.textBaseline = 'middle';
  if (!badge) {
    c.lineWidth = 6;
    c.strokeStyle = '#1d2024';
    c.strokeText(text, 32, 34);
  }
  c.fillStyle = badge ? '#ffffff' : css;
  c.fillText(text, 32, 34);
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: texture, depthWrite: false }));
  sprite.scale.set(size_m, size_m, 1);
  return sprite;
}

function arrow(length_m, colour) {
  const w = 0.22 * length_m;
  const shape = new THREE.Shape([
    new THREE.Vector2(-w * 0.35, -0.5 * length_m), new THREE.Vector2(w * 0.35, -0.5 * length_m),
    new THREE.Vector2(w * 0.35, 0.1 * length_m), new THREE.Vector2(w, 0.1 * length_m),
    new THREE.Vector2(0, 0.5 * length_m), new THREE.Vector2(-w, 0.1 * length_m),
    new THREE.Vector2(-w * 0.35, 0.1 * length_m),
  ]);
  const g = new THREE.ShapeGeometry(shape);
  g.rotateX(Math.PI / 2);
  return new THREE.Mesh(g, flatMaterial(colour));
}

export function footLength(bodyHeight_m) {
  return kFootLength_bh * bodyHeight_m;
}

// The planned footprints: one group per footprint, `userData` keeping its timing.
export function plannedFootprints(plan) {
  const length = footLength(plan.bodyHeightM);
  const group = new THREE.Group();
  group.name = 'planned footprints';
  for (const fp of plan.footprints) {
    const left = fp.foot === 'left';
    const colour = left ? kColours.left : kColours.right;
    const outline = soleOutline(length, left ? -1 : 1);
    const marker = new THREE.Group();
    marker.name = `footprint ${fp.index} (${fp.foot})`;
    const fill = new THREE.Mesh(fillGeometry(outline), flatMaterial(colour, kFutureOpacity));
    fill.position.y = kFillHeight_m;
    const edge = new THREE.Mesh(ribbonGeometry(outline, 0.008), flatMaterial(colour));
    edge.position.y = kFillHeight_m;
    // The badge sits over the heel, leaving the front of the sole its plain colour.
    const number = label(String(fp.index), colour, 0.4 * length, true);
    number.position.set(0, kLabelHeight_m, -0.28 * length);
    marker.add(fill, edge, number);
    marker.userData = { footprint: fp, fill };
    placeOnGround(marker, fp);
    group.add(marker);
  }
  group.userData.update = (t) => {
    for (const marker of group.children) {
      const { footprint, fill } = marker.userData;
      const opacity = t >= footprint.land_s ? 1 : t >= footprint.lift_s ? kSwingOpacity : kFutureOpacity;
      fill.material.opacity = opacity;
      fill.material.transparent = opacity < 1;
    }
  };
  return group;
}

// The captured stances: each foot's first stance is where it starts (labelled 0), the later ones
// are its moves, numbered in order of their start as the take counts steps.
export function capturedStances(take, bodyHeight_m) {
  const length = footLength(bodyHeight_m);
  const group = new THREE.Group();
  group.name = 'captured stances';
  const firstSeen = new Set();
  const ordered = take.stances.map((s, i) => ({ ...s, i })).sort((a, b) => a.start_s - b.start_s || a.i - b.i);
  let step = 0;
  for (const s of ordered) {
    const left = s.foot === 'left';
    const colour = left ? kColours.capturedLeft : kColours.capturedRight;
    const outline = soleOutline(length, left ? -1 : 1);
    const number = firstSeen.has(s.foot) ? ++step : 0;
    firstSeen.add(s.foot);
    const marker = new THREE.Group();
    marker.name = `stance ${number} (${s.foot})`;
    const dashes = new THREE.Mesh(ribbonGeometry(outline, 0.012, 0.025, 0.018), flatMaterial(colour));
    dashes.position.y = kCapturedHeight_m;
    const text = label(String(number), colour, 0.42 * length, false);
    text.position.set(0, kLabelHeight_m, 0.3 * length);
    // Drawn over the character: it stands on the person's stances at the start and the end.
    for (const o of [dashes, text]) {
      o.material.depthTest = false;
      o.renderOrder = kCapturedRenderOrder;
    }
    marker.add(dashes, text);
    marker.userData = { stance: s, number };
    placeOnGround(marker, s);
    group.add(marker);
  }
  return group;
}

// A rest pose (start or target): both feet outlined, the pelvis as an arrow along its heading.
export function restPoseMarker(rest, bodyHeight_m, colour, name, height_m) {
  const length = footLength(bodyHeight_m);
  const group = new THREE.Group();
  group.name = name;
  for (const foot of ['left', 'right']) {
    const outline = soleOutline(length * 1.12, foot === 'left' ? -1 : 1);
    const edge = new THREE.Mesh(ribbonGeometry(outline, 0.01), flatMaterial(colour));
    group.add(placeOnGround(new THREE.Group().add(edge), rest[foot], height_m));
  }
  const pelvis = arrow(0.9 * length, colour);
  group.add(placeOnGround(new THREE.Group().add(pelvis), rest.pelvis, height_m));
  return group;
}

export function startPose(plan) {
  return restPoseMarker(plan.start, plan.bodyHeightM, kColours.start, 'start pose', kStartHeight_m);
}

export function targetPose(plan) {
  return restPoseMarker(plan.final, plan.bodyHeightM, kColours.target, 'target pose', kTargetHeight_m);
}

// The goal being picked on the ground (interactive mode): a pelvis arrow along the heading, drawn
// over the other markers until the plan for it replaces the target pose.
export function goalMarker(bodyHeight_m) {
  const group = new THREE.Group();
  group.name = 'picked goal';
  const a = arrow(1.2 * footLength(bodyHeight_m), kColours.goal);
  a.position.y = kGoalHeight_m;
  group.add(a);
  group.visible = false;
  return group;
}
