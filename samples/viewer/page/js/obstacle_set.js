// The obstacles the page shows and plans among: the file's (`--obstacles`, fixed) and those the
// user places in the interactive mode (circles, removable). Drawn as one group by obstacles.js,
// redrawn whenever the placed ones change; every plan request of the page carries them all.
import { InputError } from './errors.js';
import { distanceToObstacle, obstacleGroup, obstacleJson, readObstacleItems } from './obstacles.js';

// A plan request takes at most this many (kMaxObstacles, docs/formats.md "holostep.obstacles/1").
export const kMaxObstacles = 16;
// A placed centre is rounded to this many decimals (0.01 mm): the request shows short numbers,
// and the obstacle kept is exactly the one planned among.
const kCentreDigits = 5;
// A removing click takes the placed obstacle it is on, or the nearest within this distance.
const kRemoveReach_m = 0.05;

function dispose(group) {
  group.traverse((o) => {
    o.geometry?.dispose();
    o.material?.dispose();
  });
}

// `scene`: where the group goes; `fileObstacles`: readObstacles()'s list; `bodyHeightM`: the
// clearance drawn round each is the pelvis's, 0.10 body heights.
export function makeObstacleSet(scene, fileObstacles, bodyHeightM) {
  let placed = [];
  let group = null;
  const redraw = () => {
    if (group) {
      scene.remove(group);
      dispose(group);
    }
    group = obstacleGroup([...fileObstacles, ...placed], bodyHeightM);
    scene.add(group);
  };
  const refuseBeyondMax = (count, source) => {
    if (fileObstacles.length + count > kMaxObstacles) {
      throw new InputError(source, `${fileObstacles.length} obstacles of the file and ${count} placed: ` +
        `a plan request takes at most ${kMaxObstacles}`);
    }
  };
  redraw();
  return {
    get group() { return group; },
    get count() { return fileObstacles.length + placed.length; },
    get placedCount() { return placed.length; },
    // holostep.obstacles/1 items: the placed ones, and all (the file's first: a plan's
    // `obstacles[i]` in a message counts in this order).
    placedJson: () => placed.map(obstacleJson),
    json: () => [...fileObstacles, ...placed].map(obstacleJson),
    // Places a circle at a ground point; throws (naming the limit) past kMaxObstacles.
    placeCircle(at, radius_m) {
      refuseBeyondMax(placed.length + 1, 'placing an obstacle');
      const r = (v) => Number(v.toFixed(kCentreDigits));
      placed = [...placed, { shape: 'circle', centre: { x_m: r(at.x_m), y_m: r(at.y_m) }, radius_m }];
      redraw();
    },
    // Removes the placed obstacle under a ground point (or the nearest within reach); true if one was.
    removeAt(at) {
      let best = -1;
      let bestDistance = kRemoveReach_m;
      placed.forEach((o, i) => {
        const d = distanceToObstacle(o, at);
        if (d <= bestDistance) {
          best = i;
          bestDistance = d;
        }
      });
      if (best < 0) return false;
      placed = placed.filter((_, i) => i !== best);
      redraw();
      return true;
    },
    clearPlaced() {
      placed = [];
      redraw();
    },
    // Replaces the placed obstacles by holostep.obstacles/1 items (checked as a file's are).
    setPlaced(items, source) {
      const read = readObstacleItems(items, source);
      refuseBeyondMax(read.length, source);
      placed = read;
      redraw();
    },
  };
}
