// The obstacles a plan keeps clear of (holostep.obstacles/1, docs/formats.md), read and drawn on
// the ground: each circle or polygon filled, and round it a dashed line at the pelvis's clearance
// (0.10 body heights, docs/planner.md "Obstacles"), the nearest the plan's pelvis path comes.
import * as THREE from 'three';
import { InputError } from './errors.js';
import { groundToWorld } from './ground_frame.js';

export const kObstacleColour = 0xb3261e;  // unlit, so a test finds it on screen
const kFill = kObstacleColour;
const kClearance = 0xe8a39d;
const kFillHeight_m = 0.003;  // between the ground and the footprints (markers.js)
const kClearanceHeight_m = 0.0035;
const kPelvisClearance_bh = 0.10;
const kCircleSegments = 48;

function point(v, where, file) {
  if (!Array.isArray(v) || v.length !== 2 || !v.every(Number.isFinite)) {
    throw new InputError(file, `${where} is not [x_m, y_m]`);
  }
  return { x_m: v[0], y_m: v[1] };
}

// The obstacles of a holostep.obstacles/1 document (the planner has already checked their
// geometry; the page only needs the shapes).
export function readObstacles(json, file) {
  if (!json || typeof json !== 'object' || json.schema !== 'holostep.obstacles/1') {
    throw new InputError(file, 'is not holostep.obstacles/1 (obstacles on the ground)');
  }
  if (!Array.isArray(json.obstacles)) throw new InputError(file, 'has no obstacles list');
  return readObstacleItems(json.obstacles, file);
}

// A list of obstacles as holostep.obstacles/1's `obstacles[]` holds them (a file's, or a test's
// through window.holostep.setObstacles); `file` names the source in errors.
export function readObstacleItems(items, file) {
  if (!Array.isArray(items)) throw new InputError(file, 'is not a list of obstacles');
  return items.map((o, i) => {
    const where = `obstacles[${i}]`;
    if (o?.shape === 'circle') {
      if (!Number.isFinite(o.radius_m) || o.radius_m < 0) {
        throw new InputError(file, `${where}.radius_m is not a radius`);
      }
      return { shape: 'circle', centre: point(o.centre_m, `${where}.centre_m`, file), radius_m: o.radius_m };
    }
    if (o?.shape === 'polygon') {
      if (!Array.isArray(o.vertices_m) || o.vertices_m.length < 3) {
        throw new InputError(file, `${where}.vertices_m has fewer than 3 vertices`);
      }
      return { shape: 'polygon', vertices: o.vertices_m.map((v, k) => point(v, `${where}.vertices_m[${k}]`, file)) };
    }
    throw new InputError(file, `${where}.shape is neither circle nor polygon`);
  });
}

// An obstacle as holostep.obstacles/1 (and a plan request's `obstacles`) writes it.
export function obstacleJson(o) {
  if (o.shape === 'circle') return { shape: 'circle', centre_m: [o.centre.x_m, o.centre.y_m], radius_m: o.radius_m };
  return { shape: 'polygon', vertices_m: o.vertices.map((v) => [v.x_m, v.y_m]) };
}

// The distance (m) from a ground point to an obstacle: 0 inside it.
export function distanceToObstacle(o, p) {
  if (o.shape === 'circle') {
    return Math.max(0, Math.hypot(p.x_m - o.centre.x_m, p.y_m - o.centre.y_m) - o.radius_m);
  }
  let inside = false;
  let nearest = Infinity;
  const n = o.vertices.length;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    const a = o.vertices[j];
    const b = o.vertices[i];
    if ((b.y_m > p.y_m) !== (a.y_m > p.y_m) &&
        p.x_m < ((a.x_m - b.x_m) * (p.y_m - b.y_m)) / (a.y_m - b.y_m) + b.x_m) inside = !inside;
    const dx = b.x_m - a.x_m;
    const dy = b.y_m - a.y_m;
    const t = Math.min(1, Math.max(0, ((p.x_m - a.x_m) * dx + (p.y_m - a.y_m) * dy) / (dx * dx + dy * dy || 1)));
    nearest = Math.min(nearest, Math.hypot(p.x_m - (a.x_m + t * dx), p.y_m - (a.y_m + t * dy)));
  }
  return inside ? 0 : nearest;
}

// The outline of an obstacle grown by `grow_m` (0: the obstacle itself), as ground points: a
// circle's points round it; a polygon's vertices, and when grown, rounded corners (the set of
// points within grow_m of it, for either winding).
function outline(o, grow_m) {
  if (o.shape === 'circle') {
    const r = o.radius_m + grow_m;
    return Array.from({ length: kCircleSegments }, (_, k) => {
      const a = (2 * Math.PI * k) / kCircleSegments;
      return { x_m: o.centre.x_m + r * Math.cos(a), y_m: o.centre.y_m + r * Math.sin(a) };
    });
  }
  if (grow_m <= 0) return o.vertices;
  const n = o.vertices.length;
  let area2 = 0;
  for (let i = 0; i < n; i++) {
    const a = o.vertices[i];
    const b = o.vertices[(i + 1) % n];
    area2 += a.x_m * b.y_m - b.x_m * a.y_m;
  }
  const outward = area2 > 0 ? 1 : -1;  // counter-clockwise: the outside is on each edge's right
  const points = [];
  for (let i = 0; i < n; i++) {
    const prev = o.vertices[(i + n - 1) % n];
    const v = o.vertices[i];
    const next = o.vertices[(i + 1) % n];
    const normal = (a, b) => {
      const dx = b.x_m - a.x_m;
      const dy = b.y_m - a.y_m;
      const len = Math.hypot(dx, dy) || 1;
      return Math.atan2(-outward * dx / len, outward * dy / len);
    };
    // An arc about the vertex from the incoming edge's normal to the outgoing edge's.
    const a0 = normal(prev, v);
    let a1 = normal(v, next);
    while (a1 - a0 > Math.PI) a1 -= 2 * Math.PI;
    while (a0 - a1 > Math.PI) a1 += 2 * Math.PI;
    const steps = Math.max(1, Math.ceil(Math.abs(a1 - a0) / (Math.PI / 12)));
    for (let k = 0; k <= steps; k++) {
      const a = a0 + ((a1 - a0) * k) / steps;
      points.push({ x_m: v.x_m + grow_m * Math.cos(a), y_m: v.y_m + grow_m * Math.sin(a) });
    }
  }
  return points;
}

function filled(points) {
  // THREE.Shape is in (x, y): shape x = world x (-ground x), shape y = -world z (-ground y), so
  // rotating it -90 degrees about x lays it on the ground facing up.
  const shape = new THREE.Shape(points.map((p) => new THREE.Vector2(-p.x_m, -p.y_m)));
  const g = new THREE.ShapeGeometry(shape);
  g.rotateX(-Math.PI / 2);
  g.translate(0, kFillHeight_m, 0);
  return new THREE.Mesh(g, new THREE.MeshBasicMaterial({ color: kFill, side: THREE.DoubleSide }));
}

function dashed(points) {
  const g = new THREE.BufferGeometry().setFromPoints(
    points.concat([points[0]]).map((p) => groundToWorld(p.x_m, p.y_m, kClearanceHeight_m)));
  const line = new THREE.Line(g, new THREE.LineDashedMaterial({ color: kClearance, dashSize: 0.03, gapSize: 0.02 }));
  line.computeLineDistances();
  return line;
}

// A group of the obstacles (each a filled shape and its pelvis clearance, dashed) for a plan of
// body height `bodyHeightM`.
export function obstacleGroup(obstacles, bodyHeightM) {
  const group = new THREE.Group();
  group.name = 'obstacles';
  for (const o of obstacles) {
    const item = new THREE.Group();
    item.add(filled(outline(o, 0)), dashed(outline(o, kPelvisClearance_bh * bodyHeightM)));
    group.add(item);
  }
  return group;
}

// A line for the obstacles in the page's legend (#legend), when it has one.
export function addObstacleLegend() {
  const legend = document.getElementById('legend');
  if (!legend) return;
  const item = document.createElement('li');
  const swatch = document.createElement('span');
  swatch.className = 'swatch';
  swatch.style.background = `#${kObstacleColour.toString(16).padStart(6, '0')}`;
  item.append(swatch, 'obstacle (dashed: the nearest the pelvis may come, 0.10 bh)');
  legend.append(item);
}
