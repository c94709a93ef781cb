// The shown plan's markers in the scene (planned footprints, start and target poses), replaced
// whenever another plan is shown. In the top view the footprints draw over everything, so the
// character never hides where its feet go.
import * as THREE from 'three';
import { plannedFootprints, startPose, targetPose } from './markers.js';

const kOnTopRenderOrder = 10;

export function makePlanScene(scene) {
  let groups = null;
  let onTop = false;
  const applyOnTop = () => {
    if (!groups) return;
    groups.planned.traverse((o) => {
      if (!o.material) return;
      o.material.depthTest = !onTop;
      o.renderOrder = onTop ? kOnTopRenderOrder : 0;
    });
  };
  return {
    show(plan) {
      if (groups) scene.remove(groups.planned, groups.start, groups.target);
      groups = { planned: plannedFootprints(plan), start: startPose(plan), target: targetPose(plan) };
      scene.add(groups.start, groups.target, groups.planned);
      applyOnTop();
    },
    update(t) { groups?.planned.userData.update(t); },
    get footprintCount() { return groups ? groups.planned.children.length : 0; },
    // The markers' world bounds (footprints, start and target poses).
    bounds() {
      const box = new THREE.Box3();
      if (groups) for (const g of Object.values(groups)) box.union(new THREE.Box3().setFromObject(g));
      return box;
    },
    setOnTop(on) {
      onTop = Boolean(on);
      applyOnTop();
    },
  };
}
