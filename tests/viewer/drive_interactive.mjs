// node drive_interactive.mjs URL SPEC.json OUT_DIR
//
// One headless chromium session (Debian's /usr/bin/chromium through playwright-core, the flags
// of drive_preview.mjs) over a preview page with the WebAssembly module, doing what
// SPEC.json asks and printing one JSON object with everything measured; it asserts nothing
// (preview_interactive_test.py compares the numbers with the native library and the take):
//   1. window.holostep.plan() on every request of spec.requests (the plans' texts), then the
//      time per call over spec.timing_rounds rounds of them, measured in the page;
//   2. showPlan(spec.show_plan), its marker count, the feet (three.js and the module's own) at
//      spec.show_times, and in the top view at its end the colour under every footprint;
//   3. a goal picked with the mouse: the panel's choices set, a press at spec.click.goal on the
//      ground, a drag towards spec.click.heading_deg, a release; the page's last_goal, whether it
//      plays, and the feet at the plan's end;
//   4. back to the file's plan: the person's drawn markers at spec.captured_times (plan time),
//      then with the person hidden;
// and every console error, page exception and failed request, with screenshots in OUT_DIR.
import { chromium } from 'playwright-core';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const [url, specPath, outDir] = process.argv.slice(2);
if (!url || !specPath || !outDir) {
  console.error('usage: node drive_interactive.mjs URL SPEC.json OUT_DIR');
  process.exit(2);
}
const spec = JSON.parse(readFileSync(specPath, 'utf8'));
const args = ['--headless', '--no-sandbox', '--disable-gpu', '--use-gl=swiftshader',
  '--enable-unsafe-swiftshader', '--no-first-run', '--disable-background-networking',
  '--disable-component-update', '--disable-sync'];
const profile = mkdtempSync(join(tmpdir(), 'holostep-chromium-'));
const out = { url, ready: false, errors: [], failed_requests: [] };
let phase = 'load';  // named in a failed request, so a failure says when it happened
const colours = { left: [0x2f, 0x7f, 0xe0], right: [0xe0, 0x60, 0x2f] };  // markers.js kColours

let context;
try {
  context = await chromium.launchPersistentContext(profile, {
    executablePath: '/usr/bin/chromium', headless: true, args, viewport: { width: 1024, height: 640 },
  });
  const page = context.pages()[0] ?? await context.newPage();
  page.on('console', (m) => { if (m.type() === 'error') out.errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => out.errors.push(`page: ${e.message}`));
  page.on('requestfailed', (r) => out.failed_requests.push(`${r.url()}: ${r.failure()?.errorText} (${phase})`));
  page.on('response', (r) => { if (r.status() >= 400) out.failed_requests.push(`${r.url()}: HTTP ${r.status()}`); });
  out.debug = [];
  const t0 = Date.now();
  page.on('request', (r) => out.debug.push(`req ${r.url().split('/').pop()} ${Date.now() - t0} ${r.resourceType()}`));
  page.on('requestfinished', (r) => out.debug.push(`fin ${r.url().split('/').pop()} ${Date.now() - t0}`));

  await page.goto(url, { waitUntil: 'load' });
  await page.waitForFunction(
    () => (window.holostep && window.holostep.ready) || document.title.startsWith('error'),
    null, { timeout: 60000 });
  out.title = await page.title();
  out.ready = await page.evaluate(() => Boolean(window.holostep && window.holostep.ready));
  if (!out.ready) throw new Error(`page not ready: ${out.title}`);
  out.interactive = await page.evaluate(() => window.holostep.interactive);
  out.captured = await page.evaluate(() => window.holostep.captured);

  // Where the shown plan's footprints, start and goal and the character (at start and end) fall
  // on the canvas, and the part of it the panel and the timeline leave free.
  await page.evaluate(() => {
    window.frame = (h, planText) => {
      const plan = JSON.parse(planText);
      const box = (id) => document.getElementById(id).getBoundingClientRect();
      const points = plan.footprints.map((f) => h.groundToScreen(f.x_m, f.y_m))
        .concat([plan.start.pelvis, plan.final.pelvis].map((p) => h.groundToScreen(p.x_m, p.y_m)));
      const t = h.time();
      const rects = [0, h.duration_s].map((at) => { h.setTime(at); return h.characterScreenRect(); });
      h.setTime(t);
      const c = document.querySelector('#view canvas');
      return { points, rects, free: { left: box('panel').right, right: c.clientWidth, top: 0,
        bottom: box('timeline').top } };
    };
  });

  // 1. Plans computed in the page, and their cost per call.
  phase = 'plans';
  Object.assign(out, await page.evaluate(async ({ requests, rounds }) => {
    const h = window.holostep;
    const plans = [];
    for (const r of requests) {
      try {
        plans.push(await h.plan(r));
      } catch (e) {
        plans.push(JSON.stringify({ schema: 'holostep.plan-error/1', error: e.message }));
      }
    }
    // performance.now() is coarse (0.1 ms) outside cross-origin isolation: time whole rounds.
    const perRound = [];
    for (let k = 0; k < rounds; k++) {
      const t0 = performance.now();
      for (const r of requests) {
        try { await h.plan(r); } catch (e) { /* refusals cost a call too */ }
      }
      perRound.push((performance.now() - t0) / requests.length);
    }
    perRound.sort((a, b) => a - b);
    // The least round is the cost when the page runs undisturbed; on a busy machine the others
    // include the time the browser was not scheduled.
    return { plans, ms_per_plan: { rounds: perRound, min: perRound[0],
      median: perRound[Math.floor(perRound.length / 2)] } };
  }, { requests: spec.requests, rounds: spec.timing_rounds }));

  // 2. A plan shown and played by the module.
  phase = 'showPlan';
  out.show = await page.evaluate(async ({ plan, times, colours }) => {
    const h = window.holostep;
    const shown = await h.showPlan(plan);
    const r = { shown, footprints: h.footprints, step_count: h.step_count, duration_s: h.duration_s,
      driver: h.driver, feet: [] };
    for (const t of times) {
      const used = h.setTime(t);
      r.feet.push({ t: used, ...h.footPositions(), module: h.moduleAnklePositions() });
    }
    r.framing = window.frame(h, plan);
    h.setTopView(true);
    h.setTime(h.duration_s);
    const gl = document.querySelector('#view canvas');
    const c = document.createElement('canvas');
    c.width = gl.width;
    c.height = gl.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(gl, 0, 0);
    const scale = gl.width / gl.clientWidth;
    const fp = JSON.parse(plan).footprints;
    r.top_view = { on: h.top_view, under_footprints: fp.map((f) => {
      const [x, y] = h.groundToScreen(f.x_m, f.y_m);
      const px = ctx.getImageData(Math.round(x * scale) - 2, Math.round(y * scale) - 2, 5, 5).data;
      let match = 0;
      const [cr, cg, cb] = colours[f.foot];
      for (let i = 0; i < px.length; i += 4) {
        if (Math.abs(px[i] - cr) <= 12 && Math.abs(px[i + 1] - cg) <= 12 && Math.abs(px[i + 2] - cb) <= 12) match++;
      }
      return { foot: f.foot, at: [x, y], matching_pixels: match };
    }) };
    return r;
  }, { plan: spec.show_plan, times: spec.show_times, colours });
  await page.screenshot({ path: join(outDir, 'interactive_top_view.png') });
  await page.evaluate(() => window.holostep.setTopView(false));

  // 3. A goal picked with the mouse, with the panel's choices.
  phase = 'goal';
  await page.selectOption('#opt-foot', spec.click.foot);
  await page.selectOption('#opt-strategy', spec.click.strategy);
  await page.selectOption('#opt-steps', String(spec.click.steps));
  const before = await page.evaluate(() => window.holostep.last_goal);
  const [gx, gy] = await page.evaluate(([x, y]) => window.holostep.groundToScreen(x, y), spec.click.goal);
  const h = spec.click.heading_deg * Math.PI / 180;
  const aim = spec.click.goal;
  const [ax, ay] = await page.evaluate(([x, y]) => window.holostep.groundToScreen(x, y),
    [aim[0] - 0.3 * Math.sin(h), aim[1] + 0.3 * Math.cos(h)]);
  await page.mouse.move(gx, gy);
  await page.mouse.down();
  await page.mouse.move((gx + ax) / 2, (gy + ay) / 2, { steps: 3 });
  await page.mouse.move(ax, ay, { steps: 3 });
  await page.mouse.up();
  await page.waitForFunction((b) => window.holostep.last_goal && window.holostep.last_goal !== b, before,
    { timeout: 10000 }).catch(() => {});
  out.click = await page.evaluate(() => {
    const h = window.holostep;
    return { last_goal: h.last_goal, driver: h.driver, footprints: h.footprints, time_0: h.time(),
      status: document.getElementById('interactive-status').textContent };
  });
  await page.waitForTimeout(800);
  out.click.time_later = await page.evaluate(() => window.holostep.time());
  out.click.framing = await page.evaluate(() => {
    const g = window.holostep.last_goal;
    return g && g.plan ? window.frame(window.holostep, g.plan) : null;
  });
  await page.screenshot({ path: join(outDir, 'interactive_goal.png') });
  out.click.end = await page.evaluate(() => {
    const h = window.holostep;
    h.setTime(h.duration_s);
    return { t: h.time(), ...h.footPositions() };
  });

  // 4. Back to the file's plan; the person of the take beside the character.
  phase = 'person';
  await page.click('#file-plan');
  out.back = await page.evaluate((times) => {
    const h = window.holostep;
    const r = { driver: h.driver, footprints: h.footprints, duration_s: h.duration_s, person: [] };
    const gl = document.querySelector('#view canvas');
    const c = document.createElement('canvas');
    c.width = gl.width;
    c.height = gl.height;
    const ctx = c.getContext('2d');
    const scale = gl.width / gl.clientWidth;
    for (const t of times) {
      const used = h.setTime(t);
      const p = h.capturedPositions();
      // The head marker's pixel: drawn over the character, so it is seen where they overlap.
      ctx.drawImage(gl, 0, 0);
      const [x, y] = h.worldToScreen(...p.head);
      const px = ctx.getImageData(Math.round(x * scale), Math.round(y * scale), 1, 1).data;
      r.person.push({ t: used, ...p, head_pixel: [px[0], px[1], px[2]], feet: h.footPositions() });
    }
    h.showCaptured(false);
    r.hidden = h.capturedPositions();
    h.showCaptured(true);
    return r;
  }, spec.captured_times);
  await page.screenshot({ path: join(outDir, 'interactive_person.png') });
} catch (e) {
  out.errors.push(`driver: ${e.message}`);
} finally {
  phase = 'close';
  if (context) await context.close();
  rmSync(profile, { recursive: true, force: true });
}
console.log(JSON.stringify(out));
