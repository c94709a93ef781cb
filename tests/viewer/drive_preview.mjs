// node drive_preview.mjs URL SHOT.png [T1,T2,...] [SHOT_T]
//
// Opens a HoloStep preview in Debian's /usr/bin/chromium (headless, software WebGL) through
// playwright-core, waits for `window.holostep.ready` or an 'error: ...' title, then measures
// what the page drew and prints one JSON object on stdout: the page's contract values, every
// console error / page exception / failed request, the feet at a few times, pixel counts of each
// overlay colour and of the character, and the screenshot path. It asserts nothing itself: the
// Python test (preview_browser_test.py) compares the numbers with independent references.
// It never downloads a browser (executablePath only).
import { chromium } from 'playwright-core';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const [url, shot, timesArg, shotTimeArg] = process.argv.slice(2);
if (!url || !shot) {
  console.error('usage: node drive_preview.mjs URL SHOT.png [T1,T2,...] [SHOT_T]');
  process.exit(2);
}
const times = (timesArg ?? '0,0.3,0.6,0.9,1.2').split(',').map(Number);

// The flags of docs/viewer.md: WebGL 2 on SwiftShader, nothing fetched from the network.
const args = ['--headless', '--no-sandbox', '--disable-gpu', '--use-gl=swiftshader',
  '--enable-unsafe-swiftshader', '--no-first-run', '--disable-background-networking',
  '--disable-component-update', '--disable-sync'];
const profile = mkdtempSync(join(tmpdir(), 'holostep-chromium-'));
const out = { url, title: null, ready: false, errors: [], failed_requests: [], holostep: null };

// Colours the page draws with (samples/viewer/page/js/markers.js kColours).
const colours = {
  planned_left: [0x2f, 0x7f, 0xe0], planned_right: [0xe0, 0x60, 0x2f],
  captured_left: [0x7f, 0xd4, 0xff], captured_right: [0xff, 0xc2, 0x66],
  start: [0x9a, 0xa0, 0xa6], target: [0x2f, 0xbf, 0x5f],
  obstacle: [0xb3, 0x26, 0x1e],  // obstacles.js kObstacleColour
};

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
  out.error_box = await page.evaluate(() => {
    const box = document.getElementById('error');
    return box && !box.hidden ? box.textContent : null;
  });
  out.ready = await page.evaluate(() => Boolean(window.holostep && window.holostep.ready));
  if (out.ready) {
    out.holostep = await page.evaluate(() => {
      const h = window.holostep;
      const copy = {};
      for (const [k, v] of Object.entries(h)) if (typeof v !== 'function') copy[k] = v;
      return copy;
    });
    out.feet = [];
    for (const t of times) {
      out.feet.push(await page.evaluate((t) => ({ t: window.holostep.setTime(t), ...window.holostep.footPositions() }), t));
    }
    // The end of the plan: every planned foot has landed, so its fill is opaque.
    const end = out.holostep.duration_s;
    out.pixels = await page.evaluate(({ end, colours }) => {
      const h = window.holostep;
      const grab = () => {
        const gl = document.querySelector('#view canvas');
        const c = document.createElement('canvas');
        c.width = gl.width;
        c.height = gl.height;
        const ctx = c.getContext('2d');
        ctx.drawImage(gl, 0, 0);
        return ctx.getImageData(0, 0, c.width, c.height).data;
      };
      h.setTime(end);
      const withCharacter = grab();
      h.showCharacter(false);
      const without = grab();
      h.showCharacter(true);
      const counts = Object.fromEntries(Object.keys(colours).map((k) => [k, 0]));
      let characterPixels = 0;
      let characterLuma = 0;
      for (let i = 0; i < withCharacter.length; i += 4) {
        const [r, g, b] = [withCharacter[i], withCharacter[i + 1], withCharacter[i + 2]];
        for (const [k, [cr, cg, cb]] of Object.entries(colours)) {
          if (Math.abs(r - cr) <= 10 && Math.abs(g - cg) <= 10 && Math.abs(b - cb) <= 10) counts[k]++;
        }
        const d = Math.abs(r - without[i]) + Math.abs(g - without[i + 1]) + Math.abs(b - without[i + 2]);
        if (d > 24) {
          characterPixels++;
          characterLuma += 0.2126 * r + 0.7152 * g + 0.0722 * b;
        }
      }
      return {
        time_s: h.time(), counts, character_pixels: characterPixels,
        character_mean_luma: characterPixels ? characterLuma / characterPixels : 0,
        character_rect: h.characterScreenRect(),
      };
    }, { end, colours });
  }
  // The screenshot at SHOT_T when given, else where the pixel count left it (the end).
  if (out.ready && shotTimeArg !== undefined) await page.evaluate((t) => window.holostep.setTime(t), Number(shotTimeArg));
  await page.screenshot({ path: shot });
  out.screenshot = shot;
} catch (e) {
  out.errors.push(`driver: ${e.message}`);
} finally {
  if (context) await context.close();
  rmSync(profile, { recursive: true, force: true });
}
console.log(JSON.stringify(out));
