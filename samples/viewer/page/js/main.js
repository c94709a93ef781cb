// HoloStep preview: loads preview.json's item (an animated glTF, its holostep.plan/1 and
// optionally a holostep.take/1), draws the plan and the capture on the ground, plays the
// character, and exposes `window.holostep` for tests (docs/viewer.md).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { loadCharacter } from './character.js';
import { installGlobalHandlers, reportError } from './errors.js';
import { groundToWorld } from './ground_frame.js';
import { fetchJson, footJointCandidates, readManifest, readPlan, readTake } from './inputs.js';
import { capturedStances, plannedFootprints, startPose, targetPose } from './markers.js';
import { addObstacleLegend, obstacleGroup, readObstacles } from './obstacles.js';
import { fillPanel } from './panel.js';
import { makeTimeline } from './timeline.js';

const kManifest = 'preview.json';
const kFootJointNames = 'foot_joint_names.json';
// Clip and plan durations further apart than this get a note (one 30 Hz frame).
const kDurationTolerance_s = 1 / 30;

function makeStage(container) {
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setSize(container.clientWidth, container.clientHeight);
  container.append(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0x2a2e33);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x50555c, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 2.2);
  sun.position.set(2, 5, -3);  // above, behind-left of a character facing +Z
  scene.add(sun);
  const ground = new THREE.Mesh(new THREE.PlaneGeometry(40, 40),
    new THREE.MeshLambertMaterial({ color: 0x8d9196, polygonOffset: true, polygonOffsetFactor: 1,
      polygonOffsetUnits: 1 }));
  ground.rotation.x = -Math.PI / 2;
  ground.position.y = -0.004;  // under the grid and the markers, clear of depth fighting
  ground.name = 'ground';
  scene.add(ground);
  const grid = new THREE.GridHelper(40, 80, 0x5f6368, 0x72767b);  // 0.5 m squares
  grid.position.y = -0.001;
  scene.add(grid);
  const camera = new THREE.PerspectiveCamera(28, container.clientWidth / container.clientHeight, 0.01, 200);
  const controls = new OrbitControls(camera, renderer.domElement);
  window.addEventListener('resize', () => {
    camera.aspect = container.clientWidth / container.clientHeight;
    if (camera.view) camera.view.fullWidth = camera.view.width = container.clientWidth;
    if (camera.view) camera.view.fullHeight = camera.view.height = container.clientHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(container.clientWidth, container.clientHeight);
  });
  return { renderer, scene, camera, controls };
}

// Looks down at the scene (`box`: the markers and the character) from behind the start pose, a
// little to its left, so the character's left foot is on the screen's left; a narrow field of
// view keeps the character's head from looming. The view is shifted right of the panel.
function frame(stage, box) {
  const centre = box.getCenter(new THREE.Vector3());
  centre.y = 0.3 * box.max.y;
  const radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 0.6);
  const camera = stage.camera;
  const fov = THREE.MathUtils.degToRad(camera.fov);
  const distance = radius / Math.sin(fov / 2) / Math.min(1, camera.aspect);
  const direction = new THREE.Vector3(0.3, 2.2, -1).normalize();
  camera.position.copy(centre).addScaledVector(direction, distance);
  stage.controls.target.copy(centre);
  camera.near = distance / 100;
  camera.far = distance * 10;
  const panel = document.getElementById('panel');
  const view = stage.renderer.domElement;
  const shift = Math.min(panel.offsetWidth / 2, view.clientWidth / 4);
  camera.setViewOffset(view.clientWidth, view.clientHeight, -shift, 0, view.clientWidth, view.clientHeight);
  camera.updateProjectionMatrix();
  stage.controls.update();
}

function chooseItem(items) {
  const params = new URLSearchParams(window.location.search);
  const index = Math.min(Math.max(Number(params.get('item') ?? 0) || 0, 0), items.length - 1);
  if (items.length > 1) {
    const select = document.getElementById('item');
    select.replaceChildren(...items.map((item, i) => new Option(item.name, String(i), false, i === index)));
    select.hidden = false;
    select.addEventListener('change', () => {
      params.set('item', select.value);
      window.location.search = params.toString();
    });
  }
  return items[index];
}

async function boot() {
  installGlobalHandlers();
  const params = new URLSearchParams(window.location.search);
  const manifest = readManifest(await fetchJson(kManifest, 'the preview manifest'), kManifest);
  const item = chooseItem(manifest);
  const [planJson, takeJson, namesJson, obstaclesJson] = await Promise.all([
    fetchJson(item.plan, 'the plan'),
    item.take ? fetchJson(item.take, 'the take') : Promise.resolve(null),
    fetchJson(kFootJointNames, 'the foot joint names'),
    item.obstacles ? fetchJson(item.obstacles, 'the obstacles') : Promise.resolve(null),
  ]);
  const plan = readPlan(planJson, item.plan);
  const take = takeJson ? readTake(takeJson, item.take) : null;
  const obstacles = obstaclesJson ? readObstacles(obstaclesJson, item.obstacles) : [];
  const character = await loadCharacter(item.glb,
    footJointCandidates(namesJson, kFootJointNames, item.footJoints, plan.footJoints));

  const stage = makeStage(document.getElementById('view'));
  const planned = plannedFootprints(plan);
  const captured = take ? capturedStances(take, plan.bodyHeightM) : null;
  stage.scene.add(startPose(plan), targetPose(plan), planned, character.root);
  if (captured) stage.scene.add(captured);
  const drawnObstacles = obstacleGroup(obstacles, plan.bodyHeightM);
  stage.scene.add(drawnObstacles);
  if (obstacles.length > 0) addObstacleLegend();

  const notes = [];
  if (!character.namedClip) notes.push(`no animation named "holostep": playing "${character.clipName}"`);
  if (Math.abs(character.clip.duration - plan.durationS) > kDurationTolerance_s) {
    notes.push(`the animation lasts ${character.clip.duration.toFixed(2)} s, the plan ` +
      `${plan.durationS.toFixed(2)} s: the pose holds its last frame past the animation's end`);
  }
  fillPanel(plan, take, notes);
  document.title = `HoloStep preview: ${item.name}`;

  const box = new THREE.Box3().setFromObject(planned);
  for (const p of [plan.start.pelvis, plan.final.pelvis]) box.expandByPoint(groundToWorld(p.x_m, p.y_m));
  if (captured) box.union(new THREE.Box3().setFromObject(captured));
  if (obstacles.length > 0) box.union(new THREE.Box3().setFromObject(drawnObstacles));
  // The character where it starts and where it ends.
  box.union(character.worldBounds());
  character.setTime(plan.durationS);
  box.union(character.worldBounds());
  frame(stage, box);

  const render = () => stage.renderer.render(stage.scene, stage.camera);
  const showTime = (t) => {
    character.setTime(t);
    planned.userData.update(t);
  };
  const timeline = makeTimeline(plan.durationS, showTime);
  timeline.show(0);
  if (params.get('autoplay') === '0') timeline.setPlaying(false);
  stage.renderer.setAnimationLoop((now) => {
    timeline.tick(now);
    render();
  });
  render();

  const gl = stage.renderer.getContext();
  const debugInfo = gl.getExtension('WEBGL_debug_renderer_info');
  window.holostep = {
    ready: true,
    item: item.name,
    footprints: planned.children.length,
    stances: captured ? captured.children.length : 0,
    obstacles: drawnObstacles.children.length,
    step_count: plan.stepCount,
    starting_foot: plan.startingFoot,
    strategy: plan.strategy,
    duration_s: plan.durationS,
    clip: { name: character.clipName, duration_s: character.clip.duration },
    foot_joints: character.footNames,
    renderer: debugInfo ? gl.getParameter(debugInfo.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER),
    // Pauses playback, poses the character at plan time t (clamped to [0, duration_s]) and
    // renders that frame; returns the time used.
    setTime(t) {
      timeline.setPlaying(false);
      timeline.show(THREE.MathUtils.clamp(Number(t), 0, plan.durationS));
      render();
      return timeline.time;
    },
    time: () => timeline.time,
    play: () => timeline.setPlaying(true),
    // World positions ([x, y, z], metres, glTF frame) of both foot joints at the current time.
    footPositions: () => character.footPositions(),
    // Where a ground point (plan frame) and the character's bounds fall on the canvas, in CSS
    // pixels from its top-left: lets a test read the right pixels of a screenshot.
    groundToScreen(x_m, y_m) {
      const p = groundToWorld(x_m, y_m).project(stage.camera);
      const c = stage.renderer.domElement;
      return [(p.x + 1) / 2 * c.clientWidth, (1 - p.y) / 2 * c.clientHeight];
    },
    // Shows or hides the character (then renders): a test compares the two frames to find the
    // character's pixels and check that it is lit.
    showCharacter(visible) {
      character.root.visible = Boolean(visible);
      render();
    },
    characterScreenRect() {
      const b = character.worldBounds();
      const c = stage.renderer.domElement;
      const xs = [], ys = [];
      for (const x of [b.min.x, b.max.x]) for (const y of [b.min.y, b.max.y]) for (const z of [b.min.z, b.max.z]) {
        const p = new THREE.Vector3(x, y, z).project(stage.camera);
        xs.push((p.x + 1) / 2 * c.clientWidth);
        ys.push((1 - p.y) / 2 * c.clientHeight);
      }
      return { left: Math.min(...xs), top: Math.min(...ys), right: Math.max(...xs), bottom: Math.max(...ys) };
    },
  };
}

boot().catch(reportError);
