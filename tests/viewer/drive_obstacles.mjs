// node drive_obstacles.mjs URL SPEC.json OUT_DIR
//
// One headless chromium session (Debian's /usr/bin/chromium through playwright-core, the flags
// of drive_preview.mjs) over a preview page with the WebAssembly module and a file of obstacles,
// doing what SPEC.json asks and printing one JSON object with everything measured; it asserts
// nothing (preview_obstacles_test.py checks the numbers against `holostep plan --request`):
//   1. the panel's "place obstacles" on, its radius set to spec.radius_m, a click on the ground
//      at spec.place (the obstacle placed), a shift-click there (removed), a click again;
//   2. pickGoal(spec.goal): the page's request and plan (last_goal) among the file's and the
//      placed obstacles, and the panel's status;
//   3. back to the file's plan, setObstacles(spec.blocking), pickGoal(spec.goal): the refusal in last_goal and
//      the panel, and setObstacles of a bad list (the error it throws);
// and every console error, page exception and failed request, with a screenshot in OUT_DIR.
import { chromium } from 'playwright-core';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const [url, specPath, outDir] = process.argv.slice(2);
if (!url || !specPath || !outDir) {
  console.error('usage: node drive_obstacles.mjs URL SPEC.json OUT_DIR');
  process.exit(2);
}
const spec = JSON.parse(readFileSync(specPath, 'utf8'));
const args = ['--headless', '--no-sandbox', '--disable-gpu', '--use-gl=swiftshader',
  '--enable-unsafe-swiftshader', '--no-first-run', '--disable-background-networking',
  '--disable-component-update', '--disable-sync'];
const profile = mkdtempSync(join(tmpdir(), 'holostep-chromium-'));
const out = { url, ready: false, errors: [], failed_requests: [] };
const panelState = () => ({
  placed: window.holostep.placed_obstacles,
  shown: window.holostep.shown_obstacles,
  drawn: window.holostep.obstacles,
  status: document.getElementById('interactive-status').textContent,
  status_is_error: document.getElementById('interactive-status').classList.contains('error'),
  // The page itself never scrolls (the panel does): the canvas stays where the clicks aim.
  page_scroll: [document.scrollingElement.scrollLeft, document.scrollingElement.scrollTop],
});

let context;
try {
  context = await chromium.launchPersistentContext(profile, {
    executablePath: '/usr/bin/chromium', headless: true, args, viewport: { width: 1024, height: 640 },
  });
  const page = context.pages()[0] ?? await context.newPage();
  page.on('console', (m) => { if (m.type() === 'error') out.errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => out.errors.push(`page: ${e.message}`));
  page.on('requestfailed', (r) => out.failed_requests.push(`${r.url()}: ${r.failure()?.errorText}`));
  page.on('response', (r) => { if (r.status() >= 400) out.failed_requests.push(`${r.url()}: HTTP ${r.status()}`); });

  await page.goto(url, { waitUntil: 'load' });
  await page.waitForFunction(
    () => (window.holostep && window.holostep.ready) || document.title.startsWith('error'),
    null, { timeout: 60000 });
  out.title = await page.title();
  out.ready = await page.evaluate(() => Boolean(window.holostep && window.holostep.ready));
  if (!out.ready) throw new Error(`page not ready: ${out.title}`);
  out.interactive = await page.evaluate(() => window.holostep.interactive);
  out.loaded = await page.evaluate(panelState);

  // 1. Placing with the mouse: place, shift-click removes, place again.
  await page.evaluate(() => window.holostep.setTopView(true));
  await page.check('#opt-place');
  await page.fill('#opt-radius', String(spec.radius_m));
  const [px, py] = await page.evaluate(([x, y]) => window.holostep.groundToScreen(x, y), spec.place);
  await page.mouse.click(px, py);
  out.placed = await page.evaluate(panelState);
  out.placed.aimed_px = [px, py];
  out.placed.at_px = await page.evaluate(() => {
    const [x, y] = window.holostep.placed_obstacles[0]?.centre_m ?? [0, 0];
    return window.holostep.groundToScreen(x, y);
  });
  await page.keyboard.down('Shift');
  await page.mouse.click(px, py);
  await page.keyboard.up('Shift');
  out.removed = await page.evaluate(panelState);
  await page.mouse.click(px, py);
  out.placed_again = await page.evaluate(panelState);
  await page.uncheck('#opt-place');

  // 2. A goal straight ahead, planned among the file's obstacle and the placed one.
  out.goal = await page.evaluate((goal) => {
    const h = window.holostep;
    const last = h.pickGoal(goal);
    return { last_goal: last, driver: h.driver, footprints: h.footprints };
  }, spec.goal);
  out.goal.panel = await page.evaluate(panelState);
  await page.evaluate(() => window.holostep.setTime(window.holostep.duration_s));
  await page.screenshot({ path: join(outDir, 'obstacles_placed.png') });

  // 3. Back on the file's plan, an obstacle on the goal: no clear plan, a message in the panel;
  // a bad list refused.
  await page.click('#file-plan');
  out.blocked = await page.evaluate(({ blocking, goal }) => {
    const h = window.holostep;
    const drawn = h.setObstacles(blocking);
    const last = h.pickGoal(goal);
    return { drawn, last_goal: last, driver: h.driver };
  }, spec);
  out.blocked.panel = await page.evaluate(panelState);
  out.bad_list = await page.evaluate((bad) => {
    try {
      window.holostep.setObstacles(bad);
      return { thrown: null };
    } catch (e) {
      return { thrown: e.message, placed: window.holostep.placed_obstacles };
    }
  }, spec.bad_list);
} catch (e) {
  out.errors.push(`driver: ${e.message}`);
} finally {
  if (context) await context.close();
  rmSync(profile, { recursive: true, force: true });
}
console.log(JSON.stringify(out));
