// The person of the take, replayed beside the character: the feet, the pelvis and the head as
// markers joined by the segments of a stick figure (holostep.take-motion/1), in step with the
// plan's timeline. Plan time t shows take time t + offset_s, where the offset puts the take's
// first foot lift at the plan's first lift, so both start moving together.
import * as THREE from 'three';
import { groundToWorld } from './ground_frame.js';
import { kColours } from './markers.js';

const kMarkerRadius_bh = 0.014;
const kSegmentRadius_bh = 0.005;
const kBodyColour = 0xf1f3f4;
const kSegments = [['left_foot', 'pelvis'], ['right_foot', 'pelvis'], ['pelvis', 'head']];
// Drawn after and over everything: the person walks where the character does, inside its mesh.
const kRenderOrder = 20;
const material = (colour) => new THREE.MeshBasicMaterial({ color: colour, depthTest: false, depthWrite: false });

// The take time of the plan's first lift: the end of the first stance that ends among those the
// take starts with; the plan's: its first footprint's lift_s.
export function takeOffset(take, plan, motion) {
  const first = Math.min(...take.stances.map((s) => s.start_s));
  const initial = take.stances.filter((s) => s.start_s <= first + 1e-6);
  const lifts = plan.footprints.map((f) => f.lift_s);
  if (initial.length === 0 || lifts.length === 0) return motion.startS;
  return Math.min(...initial.map((s) => s.end_s)) - Math.min(...lifts);
}

export function capturedFigure(motion, offset_s, bodyHeight_m) {
  const group = new THREE.Group();
  group.name = 'captured motion';
  const markers = {};
  const colours = { left_foot: kColours.capturedLeft, right_foot: kColours.capturedRight,
    pelvis: kBodyColour, head: kBodyColour };
  for (const [key, track] of Object.entries(motion.tracks)) {
    if (!track) continue;
    const m = new THREE.Mesh(new THREE.SphereGeometry(kMarkerRadius_bh * bodyHeight_m, 16, 12),
      material(colours[key]));
    m.name = `captured ${key}`;
    m.renderOrder = kRenderOrder;
    markers[key] = m;
    group.add(m);
  }
  const segments = kSegments.filter(([a, b]) => markers[a] && markers[b]).map(([a, b]) => {
    const geometry = new THREE.CylinderGeometry(1, 1, 1, 8);
    geometry.translate(0, 0.5, 0);  // from its base: scaled to length along +Y
    const s = new THREE.Mesh(geometry, material(kBodyColour));
    s.name = `captured ${a}-${b}`;
    s.renderOrder = kRenderOrder;
    group.add(s);
    return { a, b, mesh: s };
  });
  const up = new THREE.Vector3(0, 1, 0);
  const at = (track, i) => {
    const p = track[i];
    return p ? groundToWorld(p[0], p[1], p[2]) : null;
  };
  return {
    group,
    offset_s,
    // Poses the figure at plan time t (held at the first or last sample outside the take).
    update(t) {
      const x = THREE.MathUtils.clamp((t + offset_s - motion.startS) * motion.rateHz, 0, motion.samples - 1);
      const i = Math.floor(x);
      const j = Math.min(i + 1, motion.samples - 1);
      const w = x - i;
      for (const [key, m] of Object.entries(markers)) {
        const a = at(motion.tracks[key], i);
        const b = at(motion.tracks[key], j);
        m.visible = Boolean(a && b);
        if (m.visible) m.position.copy(a.lerp(b, w));
      }
      for (const { a, b, mesh } of segments) {
        mesh.visible = markers[a].visible && markers[b].visible;
        if (!mesh.visible) continue;
        const from = markers[a].position;
        const d = markers[b].position.clone().sub(from);
        const r = kSegmentRadius_bh * bodyHeight_m;
        mesh.position.copy(from);
        mesh.scale.set(r, Math.max(d.length(), 1e-6), r);
        mesh.quaternion.setFromUnitVectors(up, d.normalize());
      }
    },
    // The drawn markers' world positions ([x, y, z], metres, glTF frame), null when hidden.
    positions() {
      const out = {};
      for (const [key, m] of Object.entries(markers)) {
        out[key] = m.visible && group.visible ? m.getWorldPosition(new THREE.Vector3()).toArray() : null;
      }
      return out;
    },
  };
}
