// HoloStep preview: loads preview.json's item (an animated glTF, its holostep.plan/1 and
// optionally a holostep.take/1 with the person's motion), draws the plan and the capture on the
// ground, plays the character, and, with the WebAssembly module, plans goals picked on the ground
// in the page, clear of the file's obstacles and those the user places. Exposes `window.holostep` for tests (docs/viewer.md).
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { makeCameraView } from './camera_view.js';
import { capturedFigure, takeOffset } from './captured_motion.js';
import { loadCharacter } from './character.js';
import { makeDrivenCharacter } from './driven_character.js';
import { InputError, installGlobalHandlers, reportError } from './errors.js';
import { makeGoalPicker } from './goal_picker.js';
import { groundToWorld, placeOnGround } from './ground_frame.js';
import {
  fetchJson, fetchText, footJointCandidates, readManifest, readManifestModule, readPlan, readTake,
  readTakeMotion,
} from './inputs.js';
import { makeInteractivePanel } from './interactive_panel.js';
import { capturedStances, goalMarker } from './markers.js';
import { makeObstacleSet } from './obstacle_set.js';
import { addObstacleLegend, readObstacles } from './obstacles.js';
import { fillPanel } from './panel.js';
import { makePlanScene } from './plan_scene.js';
import { planRequest } from './request.js';
import { makeTimeline } from './timeline.js';
import { loadHoloStep } from './wasm_module.js';

const kManifest = 'preview.json';
const kFootJointNames = 'foot_joint_names.json';
// Clip and plan durations further apart than this get a note (one 30 Hz frame).
const kDurationTolerance_s = 1 / 30;
// Planned once while the page loads: the module reads its model on the first plan, which then
// does not weigh on the first goal a user picks.
const kWarmUpRequest = '{"to": [0.0, 0.2, 0]}';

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

// The module and the character it drives, or why the page has no interactive mode. A module
// the manifest names but that does not load is an error of the folder, not a missing feature.
async function loadInteractive(moduleInfo, item, character, characterText) {
  if (!moduleInfo.module) {
    return { reason: moduleInfo.note ?? 'the preview was written without the WebAssembly module' };
  }
  if (!item.skeleton) return { reason: item.skeletonNote ?? 'no skeleton file for this item' };
  let runtime;
  try {
    runtime = await loadHoloStep(new URL(moduleInfo.module, window.location.href).href);
  } catch (e) {
    throw new InputError(moduleInfo.module, `the WebAssembly module does not load (${e.message || e})`);
  }
  const driven = makeDrivenCharacter(character, characterText, item.skeleton, runtime);
  runtime.plan(kWarmUpRequest);
  return { runtime, driven };
}

async function boot() {
  installGlobalHandlers();
  const params = new URLSearchParams(window.location.search);
  const manifestJson = await fetchJson(kManifest, 'the preview manifest');
  const manifest = readManifest(manifestJson, kManifest);
  const moduleInfo = readManifestModule(manifestJson, kManifest);
  const item = chooseItem(manifest);
  const [planJson, takeJson, namesJson, motionJson, characterText, obstaclesJson] = await Promise.all([
    fetchJson(item.plan, 'the plan'),
    item.take ? fetchJson(item.take, 'the take') : Promise.resolve(null),
    fetchJson(kFootJointNames, 'the foot joint names'),
    item.take && item.takeMotion ? fetchJson(item.takeMotion, "the take's motion") : Promise.resolve(null),
    item.skeleton ? fetchText(item.skeleton, 'the skeleton') : Promise.resolve(null),
    item.obstacles ? fetchJson(item.obstacles, 'the obstacles') : Promise.resolve(null),
  ]);
  const filePlan = readPlan(planJson, item.plan);
  const take = takeJson ? readTake(takeJson, item.take) : null;
  const motion = motionJson ? readTakeMotion(motionJson, item.takeMotion) : null;
  const obstacles = obstaclesJson ? readObstacles(obstaclesJson, item.obstacles) : [];
  const character = await loadCharacter(item.glb,
    footJointCandidates(namesJson, kFootJointNames, item.footJoints, filePlan.footJoints));
  const { runtime, driven, reason: offReason } =
    await loadInteractive(moduleInfo, item, character, characterText);
  if (driven && driven.sceneScale !== 1) {  // the loader read the file's units (e.g. centimetres)
    character.root.scale.setScalar(driven.sceneScale);
    character.root.updateMatrixWorld(true);
  }

  const stage = makeStage(document.getElementById('view'));
  const cameraView = makeCameraView(stage);
  const planScene = makePlanScene(stage.scene);
  const captured = take ? capturedStances(take, filePlan.bodyHeightM) : null;
  stage.scene.add(character.root);
  if (captured) stage.scene.add(captured);
  const person = take && motion
    ? capturedFigure(motion, takeOffset(take, filePlan, motion), filePlan.bodyHeightM) : null;
  if (person) {
    stage.scene.add(person.group);
    document.getElementById('person-toggle').hidden = false;
    document.getElementById('legend-person').hidden = false;
    document.getElementById('show-person').addEventListener('change', (e) => {
      person.group.visible = e.target.checked;
    });
  }
  const obstacleSet = makeObstacleSet(stage.scene, obstacles, filePlan.bodyHeightM);
  if (obstacles.length > 0 || driven) addObstacleLegend();

  const clipNotes = [];
  if (!character.namedClip) clipNotes.push(`no animation named "holostep": playing "${character.clipName}"`);
  if (Math.abs(character.clip.duration - filePlan.durationS) > kDurationTolerance_s) {
    clipNotes.push(`the animation lasts ${character.clip.duration.toFixed(2)} s, the plan ` +
      `${filePlan.durationS.toFixed(2)} s: the pose holds its last frame past the animation's end`);
  }

  // What is shown: a plan and who moves the character for it, the file's clip or the module.
  const state = { plan: filePlan, driver: 'clip', note: null };
  const poseAt = (t) => {
    if (state.driver === 'clip') character.setTime(t);
    else driven.setTime(t);
  };
  const showTime = (t) => {
    poseAt(t);
    planScene.update(t);
    person?.update(t);
  };
  const timeline = makeTimeline(filePlan.durationS, showTime);
  const render = () => stage.renderer.render(stage.scene, stage.camera);

  // The markers, the character where it starts and where it ends, the captured stances.
  const sceneBounds = () => {
    const box = planScene.bounds();
    for (const p of [state.plan.start.pelvis, state.plan.final.pelvis]) {
      box.expandByPoint(groundToWorld(p.x_m, p.y_m));
    }
    if (captured) box.union(new THREE.Box3().setFromObject(captured));
    if (obstacleSet.count > 0) box.union(new THREE.Box3().setFromObject(obstacleSet.group));
    const t = timeline.time;
    for (const at of [0, state.plan.durationS]) {
      poseAt(at);
      box.union(character.worldBounds());
    }
    poseAt(t);
    return box;
  };
  const show = (plan, driver, note) => {
    state.plan = plan;
    state.driver = driver;
    state.note = note;
    if (driver === 'clip') character.restoreRest();
    planScene.show(plan);
    timeline.setDuration(plan.durationS);
    const notes = driver === 'clip' ? [...clipNotes] : [note ?? 'planned and moved in the page by the module'];
    fillPanel(plan, take, notes);
    timeline.show(0);
  };
  // A new plan stays in view: the camera moves only when part of it would be off screen.
  const keepInView = () => {
    const box = sceneBounds();
    if (!cameraView.sees(box)) cameraView.frame(box);
  };

  show(filePlan, 'clip');
  document.title = `HoloStep preview: ${item.name}`;
  cameraView.frame(sceneBounds());
  timeline.show(0);
  if (params.get('autoplay') === '0') timeline.setPlaying(false);
  stage.renderer.setAnimationLoop((now) => {
    timeline.tick(now);
    render();
  });
  const topButton = document.getElementById('top-view');
  const setTop = (on) => {
    cameraView.setTop(on);
    planScene.setOnTop(on);
    topButton.setAttribute('aria-pressed', String(cameraView.top));
    cameraView.frame(sceneBounds());
    render();
  };
  topButton.addEventListener('click', () => setTop(!cameraView.top));

  // Interactive mode: a goal picked on the ground is planned from where the shown plan ends.
  const panel = makeInteractivePanel();
  let lastGoal = null;
  let pickGoal = null;
  const placedNote = () => `${obstacleSet.placedCount} obstacle${obstacleSet.placedCount === 1 ? '' : 's'} ` +
    'placed: the next goal is planned clear of them.';
  // `source` names the plan in errors; `note` goes to the panel.
  // The panel's words for a plan the planner refused: no way clear of the obstacles, or its message.
  const refusal = (message) => (message.startsWith('no_clear_plan')
    ? `No way clear of the obstacles to this goal: ${message}` : `Not planned: ${message}`);
  const showModulePlan = (text, source, note) => {
    let json;
    try {
      json = JSON.parse(text);
    } catch (e) {
      throw new InputError(source, `is not JSON (${e.message})`);
    }
    const plan = readPlan(json, source);
    driven.start(text);
    show(plan, 'module', note);
    keepInView();
    timeline.setPlaying(true);
    panel.showBack(true);
    return plan;
  };
  if (driven) {
    panel.show();
    const marker = goalMarker(filePlan.bodyHeightM);
    stage.scene.add(marker);
    // A goal (picked on the ground, or pickGoal()) planned from where the shown plan ends, among
    // every obstacle shown. A refusal (no way clear of them, say) is the panel's message.
    pickGoal = (goal) => {
      placeOnGround(marker, goal);
      const request = planRequest(state.plan.final, goal, panel.options(), state.plan.bodyHeightM,
        obstacleSet.json());
      const t0 = performance.now();
      let text;
      try {
        text = runtime.plan(request);
      } catch (e) {
        lastGoal = { goal, request, error: e.message };
        panel.status(refusal(e.message), true);
        return lastGoal;
      }
      const ms = performance.now() - t0;
      marker.visible = false;
      const plan = showModulePlan(text, 'the picked goal\'s plan', `planned in the page in ${ms.toFixed(2)} ms`);
      lastGoal = { goal, request, plan: text, plan_ms: ms };
      const n = obstacleSet.count;
      const among = n > 0 ? `, clear of ${n} obstacle${n > 1 ? 's' : ''}` : '';
      panel.status(`Planned in ${ms.toFixed(2)} ms: ${plan.stepCount} steps, ${plan.startingFoot} ` +
        `foot first, ${plan.strategy.replace(/_/g, ' ')}${among}.`);
      return lastGoal;
    };
    // A press while placing: a circle of the panel's radius there, or (remove) the placed one there.
    const placeOrRemove = (at, remove) => {
      if (remove) {
        panel.status(obstacleSet.removeAt(at) ? placedNote() : 'No placed obstacle there.');
        render();
        return;
      }
      const radius_m = panel.radius_m();
      if (!Number.isFinite(radius_m) || radius_m < 0) {
        panel.status('Not placed: the radius is not a number of metres ≥ 0.', true);
        return;
      }
      try {
        obstacleSet.placeCircle(at, radius_m);
      } catch (e) {
        panel.status(`Not placed: ${e.message}`, true);
        return;
      }
      panel.status(placedNote());
      render();
    };
    makeGoalPicker(stage, marker, () => state.plan.final.pelvis.heading_deg, pickGoal, panel.placing,
      placeOrRemove);
    panel.onClearObstacles(() => {
      obstacleSet.clearPlaced();
      panel.status(placedNote());
      render();
    });
    panel.onBack(() => {
      show(filePlan, 'clip');
      panel.showBack(false);
      panel.status('');
      timeline.setPlaying(true);
    });
  } else {
    panel.unavailable(offReason);
  }

  const gl = stage.renderer.getContext();
  const debugInfo = gl.getExtension('WEBGL_debug_renderer_info');
  window.holostep = {
    ready: true,
    item: item.name,
    get footprints() { return planScene.footprintCount; },
    stances: captured ? captured.children.length : 0,
    get step_count() { return state.plan.stepCount; },
    get starting_foot() { return state.plan.startingFoot; },
    get strategy() { return state.plan.strategy; },
    get duration_s() { return state.plan.durationS; },
    // Obstacles drawn (the file's and the placed ones); the shown ones as holostep.obstacles/1
    // items (what every plan request of the page carries, the file's first); the placed ones.
    get obstacles() { return obstacleSet.count; },
    get shown_obstacles() { return obstacleSet.json(); },
    get placed_obstacles() { return obstacleSet.placedJson(); },
    // Replaces the placed obstacles by holostep.obstacles/1 items (checked; at most 16 with the
    // file's), renders, returns the number drawn; throws naming a bad field.
    setObstacles(list) {
      obstacleSet.setPlaced(list, 'setObstacles()');
      render();
      return obstacleSet.count;
    },
    // Plans a goal ({x_m, y_m, heading_deg}, world ground frame) as a press and release on the
    // ground there would; returns last_goal.
    pickGoal(goal) {
      if (!pickGoal) throw new Error(`no interactive mode: ${offReason}`);
      const picked = pickGoal({ x_m: Number(goal.x_m), y_m: Number(goal.y_m), heading_deg: Number(goal.heading_deg) });
      render();
      return picked;
    },
    clip: { name: character.clipName, duration_s: character.clip.duration },
    foot_joints: character.footNames,
    renderer: debugInfo ? gl.getParameter(debugInfo.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER),
    // Interactive mode: whether the module drives the character here, and why not.
    interactive: { available: Boolean(driven), reason: offReason ?? null },
    get driver() { return state.driver; },
    // The last goal picked on the ground: {goal, request, plan, plan_ms} or {goal, request, error}.
    get last_goal() { return lastGoal; },
    get top_view() { return cameraView.top; },
    // The person of the take: the plan-to-take time offset and the samples, or null.
    captured: person ? { offset_s: person.offset_s, samples: motion.samples } : null,
    // The plan (holostep.plan/1 text) of a plan request, computed in the page by the module.
    async plan(requestJson) {
      if (!runtime) throw new Error(`no interactive mode: ${offReason}`);
      return runtime.plan(typeof requestJson === 'string' ? requestJson : JSON.stringify(requestJson));
    },
    // Shows and plays a plan (holostep.plan/1 text or object) on the character, moved by the
    // module; footprints, setTime, footPositions and duration_s then refer to it.
    async showPlan(planJson) {
      if (!driven) throw new Error(`no interactive mode: ${offReason}`);
      const plan = showModulePlan(typeof planJson === 'string' ? planJson : JSON.stringify(planJson),
        'showPlan()', 'shown by showPlan()');
      render();
      return { step_count: plan.stepCount, duration_s: plan.durationS };
    },
    // Pauses playback, poses the character at plan time t (clamped to [0, duration_s]) and
    // renders that frame; returns the time used.
    setTime(t) {
      timeline.setPlaying(false);
      timeline.show(THREE.MathUtils.clamp(Number(t), 0, state.plan.durationS));
      render();
      return timeline.time;
    },
    time: () => timeline.time,
    play: () => timeline.setPlaying(true),
    // World positions ([x, y, z], metres, glTF frame) of both foot joints at the current time.
    footPositions: () => character.footPositions(),
    // The module's own model-space positions of the loader's ankle joints in the last pose (to
    // compare with footPositions: three.js's world matrices of the same joints), or null.
    moduleAnklePositions() {
      if (state.driver !== 'module') return null;
      const legs = JSON.parse(characterText).legs;
      return { left: driven.modelPosition(legs.left.ankle), right: driven.modelPosition(legs.right.ankle) };
    },
    // Where a ground point (plan frame) and the character's bounds fall on the canvas, in CSS
    // pixels from its top-left: lets a test read the right pixels of a screenshot.
    groundToScreen(x_m, y_m) {
      const p = groundToWorld(x_m, y_m).project(stage.camera);
      const c = stage.renderer.domElement;
      return [(p.x + 1) / 2 * c.clientWidth, (1 - p.y) / 2 * c.clientHeight];
    },
    // Where a world point (glTF frame, metres) falls on the canvas, in CSS pixels.
    worldToScreen(x, y, z) {
      const p = new THREE.Vector3(x, y, z).project(stage.camera);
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
    // The top view (footprints drawn over the character) on or off; renders.
    setTopView(on) { setTop(on); },
    // Shows or hides the person of the take; renders.
    showCaptured(visible) {
      if (!person) return;
      person.group.visible = Boolean(visible);
      document.getElementById('show-person').checked = person.group.visible;
      render();
    },
    // The person's drawn markers now: {left_foot, right_foot, pelvis, head} world positions or
    // null (hidden, not seen, or no take motion).
    capturedPositions: () => (person ? person.positions() : null),
  };
}

boot().catch(reportError);
