// What a visitor meets: the controls overlay (and walking with physical keys), the toolbar (copy
// link, screenshot), settings kept across reloads, the start-up probe, the device pixel ratio, the
// message where WebGL2 is missing, and the Content-Security-Policy the page runs under.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';
import { useBrowser, openPage, capture, WEB_DIR } from '../lib/harness.mjs';
import { compare, lumaStdDev } from '../lib/pixels.mjs';
import { bound } from '../lib/bounds.mjs';

const env = useBrowser();

// Headless Chromium refuses pointer lock, so this stands in for the browser's side of it, in every
// engine alike: the page's own code (click -> requestPointerLock -> pointerlockchange -> the
// module's handler -> overlay) runs unchanged.
function fakePointerLock() {
  let locked = null;
  Object.defineProperty(Document.prototype, 'pointerLockElement', { get: () => locked, configurable: true });
  HTMLCanvasElement.prototype.requestPointerLock = function () {
    locked = this;
    setTimeout(() => document.dispatchEvent(new Event('pointerlockchange')), 0);
  };
  Document.prototype.exitPointerLock = function () {
    locked = null;
    setTimeout(() => document.dispatchEvent(new Event('pointerlockchange')), 0);
  };
}

const visible = (page, id) => page.evaluate((i) => !document.getElementById(i).hidden, id);

test('the controls overlay lists the controls, starts walking on click and comes back when the lock is released', async () => {
  const p = await openPage(env.browser, env.server.url + '?time=1', { width: 640, height: 400, init: fakePointerLock });
  try {
    const { page } = p;
    assert.ok(await visible(page, 'controls'), 'overlay shown before walking');
    const text = await page.textContent('#controls');
    for (const word of ['Click to walk', 'W', 'A', 'S', 'D', 'arrows', 'mouse', 'Shift', 'Esc'])
      assert.ok(text.includes(word), `overlay mentions ${word}: ${text}`);
    await page.click('#controls');
    await page.waitForFunction(() => document.getElementById('controls').hidden, null, { timeout: 10000 });
    // ...and stays locked over the next frames (nothing in the page releases it).
    await page.evaluate(() => window.grass.frames(3));
    assert.ok(await page.evaluate(() => !!document.pointerLockElement && document.getElementById('controls').hidden),
      'the lock holds while walking');
    // Under the lock the mouse looks around.
    const yaw0 = (await page.evaluate(() => window.grass.camera())).yaw;
    await page.evaluate(() => document.getElementById('canvas').dispatchEvent(
      new MouseEvent('mousemove', { movementX: 100, movementY: 0, bubbles: true })));
    await page.evaluate(() => window.grass.frames(2));
    const yaw1 = (await page.evaluate(() => window.grass.camera())).yaw;
    bound('mouse look: camera turn (degrees)', Math.abs(yaw1 - yaw0), '>', 5, `yaw ${yaw0} -> ${yaw1}`);
    // Esc (the browser) or F releases the lock: the overlay is back.
    await page.evaluate(() => document.exitPointerLock());
    await page.waitForFunction(() => !document.getElementById('controls').hidden, null, { timeout: 10000 });
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});

async function walk(page, init) {
  const before = await page.evaluate(() => window.grass.camera());
  await page.evaluate(init);
  await page.evaluate(() => window.grass.frames(4));
  await page.evaluate(() => {
    for (const code of ['KeyW', 'ArrowUp']) window.dispatchEvent(new KeyboardEvent('keyup', { code, key: '' }));
  });
  const after = await page.evaluate(() => window.grass.camera());
  return Math.hypot(after.x - before.x, after.z - before.z);
}

test('arrow keys walk, and movement follows physical keys (AZERTY Z is KeyW)', async () => {
  const p = await openPage(env.browser, env.server.url + '?time=1&ui=false', { width: 320, height: 180 });
  try {
    const { page } = p;
    const arrows = await walk(page, () => window.dispatchEvent(new KeyboardEvent('keydown', { code: 'ArrowUp', key: 'ArrowUp' })));
    bound('ArrowUp: walked (m)', arrows, '>', 0.05);
    // On an AZERTY keyboard the key at W's place types 'z' but reports code KeyW.
    const azerty = await walk(page, () => window.dispatchEvent(new KeyboardEvent('keydown', { code: 'KeyW', key: 'z' })));
    bound('AZERTY Z (code KeyW): walked (m)', azerty, '>', 0.05);
    // A key that only types 'w' somewhere else (code KeyZ) does not walk.
    const other = await walk(page, () => window.dispatchEvent(new KeyboardEvent('keydown', { code: 'KeyZ', key: 'w' })));
    bound('code KeyZ: walked (m), none', other, '<', 1e-3);
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});

test('settings are kept in localStorage, restored on reload, and the URL wins over them', async () => {
  const p = await openPage(env.browser, env.server.url + '?time=1', { width: 320, height: 180 });
  try {
    const { page } = p;
    await page.evaluate(() => window.grass.set({ lightPitch: 50, skyColor: '#336699', shadows: false }));
    // Stored in the frame the change was drawn, not on a timer or at page hide.
    await page.evaluate(() => window.grass.frames(1));
    const atOnce = JSON.parse(await page.evaluate(() => localStorage.getItem('grass-renderer.settings')));
    assert.equal(atOnce?.settings?.lightPitch, '50', 'stored at once: ' + JSON.stringify(atOnce));
    await page.reload();
    await page.waitForFunction(() => window.grass && window.grass.ready);
    await page.evaluate(() => window.grass.ready);
    let s = await page.evaluate(() => window.grass.settings());
    assert.equal(s.lightPitch, 50);
    assert.equal(s.skyColor, '#336699');
    assert.equal(s.shadows, false);
    const record = JSON.parse(await page.evaluate(() => localStorage.getItem('grass-renderer.settings')));
    assert.equal(record.version, 1);
    assert.equal(record.settings.lightPitch, '50');
    assert.ok(!('bladeCount' in record.settings), 'unchanged settings are not stored');

    await page.goto(env.server.url + '?probe=false&time=1&lightPitch=20');
    await page.waitForFunction(() => window.grass && window.grass.ready);
    await page.evaluate(() => window.grass.ready);
    s = await page.evaluate(() => window.grass.settings());
    assert.equal(s.lightPitch, 20, 'URL parameter wins');
    assert.equal(s.skyColor, '#336699', 'stored setting still applies');
    // Reset forgets them: the next visit starts from the defaults.
    await page.evaluate(() => window.grass.reset());
    await page.reload();
    await page.waitForFunction(() => window.grass && window.grass.ready);
    await page.evaluate(() => window.grass.ready);
    s = await page.evaluate(() => window.grass.settings());
    assert.equal(s.skyColor, (await page.evaluate(() => window.grass.defaults())).skyColor);
    assert.equal(s.lightPitch, 20, 'the URL still says 20');
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});

test('Copy link puts the changed settings and the camera in a URL that opens the same view', async () => {
  // Every engine's driver lets the page use the clipboard (tests/lib/drivers/).
  const p = await openPage(env.browser, env.server.url + '?probe=false&time=2', { width: 320, height: 180 });
  let p2 = null;
  try {
    const { page } = p;
    await page.evaluate(() => {
      window.grass.set({ windSpeed: 0, lightYaw: 70, lightColor: '#ffd0a0', bladeCount: 120000, ui: false });
      window.grass.camera({ x: 12.5, z: -7.25, yaw: 135, pitch: -12 });
    });
    await page.click('#copy-link');
    await page.waitForFunction(() => !document.getElementById('notice').hidden, null, { timeout: 10000 });
    assert.match(await page.textContent('#notice'), /Link copied/);
    const link = await page.evaluate(() => navigator.clipboard.readText());
    const url = new URL(link);
    assert.equal(url.searchParams.get('windSpeed'), '0');
    assert.equal(url.searchParams.get('lightColor'), '#ffd0a0');
    assert.equal(url.searchParams.get('bladeCount'), '120000');
    assert.ok(!url.searchParams.has('seed'), 'unchanged settings stay out of the link');
    assert.match(url.searchParams.get('camera'), /^12\.5,[-\d.]+,-7\.25,135,-12$/);
    const original = await capture(page);
    const cameraA = await page.evaluate(() => window.grass.camera());

    // Opened by another visitor (a page with its own storage).
    p2 = await openPage(env.browser, link + '&probe=false&time=2', { width: 320, height: 180 });  // time: the same instant of the (still) clock
    const cameraB = await p2.page.evaluate(() => window.grass.camera());
    for (const k of ['x', 'y', 'z', 'yaw', 'pitch'])
      bound(`copied link: camera ${k} difference`, Math.abs(cameraA[k] - cameraB[k]), '<', 0.01, `${cameraA[k]} vs ${cameraB[k]}`);
    const s = await p2.page.evaluate(() => window.grass.settings());
    assert.equal(s.lightYaw, 70);
    const reopened = await capture(p2.page);
    const d = compare(original, reopened);
    bound('copied link: mean difference from the original view', d.meanAbs, '<', 1.5, JSON.stringify(d));
    assert.deepEqual(p.messages, []);
    assert.deepEqual(p2.messages, []);
  } finally {
    await p2?.close();
    await p.close();
  }
});

test('the screenshot button downloads a PNG of the scene without the panel', async () => {
  // 640x400: the panel starts open (smaller windows fold it to a small button).
  const p = await openPage(env.browser, env.server.url + '?time=1', { width: 640, height: 400 });
  try {
    const { page } = p;
    const download = await p.download(() => page.click('#screenshot'));
    assert.match(download.name, /^meadow-[\d-]+\.png$/);
    const png = PNG.sync.read(download.data);
    assert.equal(png.width, 640);
    assert.equal(png.height, 400);
    const shot = { width: png.width, height: png.height, data: png.data };
    bound('screenshot: luma standard deviation (not blank)', lumaStdDev(shot), '>', 10);
    const scene = await capture(page, { ui: false });
    const withUi = await capture(page, { ui: true });
    const toScene = compare(shot, scene);
    const toUi = compare(shot, withUi);
    bound('screenshot: mean difference from the scene', toScene.meanAbs, '<', 2);
    bound('screenshot: mean difference from the picture with the panel', toUi.meanAbs, '>', toScene.meanAbs + 2,
          `from the scene ${toScene.meanAbs.toFixed(2)}`);
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});

// The probe used to scale only the blade count (12 ms of a frame; on this machine it settled near
// 31,000 blades and left the near ground bare). It now picks a quality level, trading resolution and
// shadow detail before density, and turns renderScale=auto on; tests/browser/quality.test.mjs checks
// the levels it picks on slow and fast machines and the density of its choice.
test('the start-up probe picks a quality level, unless the URL or stored settings set it', async () => {
  let p = await openPage(env.browser, env.server.url, { width: 320, height: 180, probe: true });
  try {
    const r = await p.page.evaluate(() => window.grass.probed);
    assert.equal(r.ran, true, JSON.stringify(r));
    // At least one frame: on a slow (or busy) machine a level's frames may take seconds each.
    bound('probe: frames measured', r.frames, '>=', 1, JSON.stringify(r));
    bound('probe: median frame time (ms)', r.medianMs, '>', 0, JSON.stringify(r));
    const s = await p.page.evaluate(() => window.grass.settings());
    const d = await p.page.evaluate(() => window.grass.defaults());
    const names = (await p.page.evaluate(() => window.grass.qualityLevels())).map((l) => l.name);
    assert.equal(s.quality, r.quality, 'the probe set the level it reports');
    assert.equal(s.bladeCount, r.bladeCount);
    assert.equal(s.renderScale, 'auto');
    // The rule: high first; down a level while frames take more than 12 ms, or up to
    // ultra when they take less than 6 ms and ultra fits 12 ms.
    assert.equal(r.tried[0].quality, 'high', JSON.stringify(r.tried));
    const chosen = names.indexOf(r.quality);
    if (r.tried[0].medianMs > 12) {
      bound('probe, slow frames: chosen level below high (index)', chosen, '<', names.indexOf('high'),
            `slow frames (${r.tried[0].medianMs} ms) lower the level`);
      const last = r.tried[r.tried.length - 1];
      assert.equal(last.quality, r.quality);
      // Unless the lowest level was reached, the level chosen fits 12 ms.
      if (chosen !== 0) bound('probe, slow frames: last level tried, median frame time (ms)', last.medianMs, '<=', 12, JSON.stringify(r.tried));
    } else if (r.tried[0].medianMs >= 6) {
      assert.equal(r.quality, 'high');
    }
    assert.equal(d.bladeCount, 250000, 'defaults() stays fixed');
    assert.equal(d.quality, 'custom', 'the defaults are high with fewer blades: no level');
    assert.equal(d.renderScale, 1);
    // The probe's choice is not stored as if the visitor had made it.
    await p.page.evaluate(() => window.grass.set({ lightPitch: 40 }));
    await p.page.reload();
    await p.page.waitForFunction(() => window.grass && window.grass.ready);
    let stored = JSON.parse(await p.page.evaluate(() => localStorage.getItem('grass-renderer.settings')));
    for (const name of ['bladeCount', 'quality', 'renderScale'])
      assert.ok(!(name in stored.settings), JSON.stringify(stored));
    assert.equal(stored.settings.lightPitch, '40');
    // A level the visitor picks is stored like any setting, and then the probe leaves it alone.
    const own = r.quality === 'medium' ? 'low' : 'medium';
    await p.page.evaluate(() => window.grass.probed);
    await p.page.evaluate((q) => window.grass.set({ quality: q }), own);
    await p.page.reload();
    await p.page.waitForFunction(() => window.grass && window.grass.ready);
    stored = JSON.parse(await p.page.evaluate(() => localStorage.getItem('grass-renderer.settings')));
    assert.equal(stored.settings.quality, own, JSON.stringify(stored));
    assert.deepEqual(await p.page.evaluate(() => window.grass.probed), { ran: false, reason: 'stored' });
    assert.equal((await p.page.evaluate(() => window.grass.settings())).quality, own);
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
  for (const query of ['?bladeCount=90000', '?quality=low']) {
    p = await openPage(env.browser, env.server.url + query, { width: 320, height: 180, probe: true });
    try {
      const r = await p.page.evaluate(() => window.grass.probed);
      assert.deepEqual(r, { ran: false, reason: 'url' });
      const s = await p.page.evaluate(() => window.grass.settings());
      if (query.includes('bladeCount')) assert.equal(s.bladeCount, 90000);
      else assert.deepEqual([s.quality, s.renderScale], ['low', 0.5]);
    } finally {
      await p.close();
    }
  }
  p = await openPage(env.browser, env.server.url, {
    width: 320, height: 180, probe: true,
    init: () => localStorage.setItem('grass-renderer.settings', JSON.stringify({ version: 1, settings: { bladeCount: 70000 } })),
  });
  try {
    const r = await p.page.evaluate(() => window.grass.probed);
    assert.deepEqual(r, { ran: false, reason: 'stored' });
    assert.equal((await p.page.evaluate(() => window.grass.settings())).bladeCount, 70000);
  } finally {
    await p.close();
  }
});

// The width of the panel in a capture: columns of the top rows that change when the panel is drawn.
function panelWidth(scene, withUi) {
  let right = 0;
  for (let y = 2; y < Math.min(40, scene.height); ++y)
    for (let x = 0; x < scene.width; ++x) {
      const i = (y * scene.width + x) * 4;
      if (Math.abs(scene.data[i] - withUi.data[i]) + Math.abs(scene.data[i + 1] - withUi.data[i + 1]) > 30) right = Math.max(right, x);
    }
  return right;
}

test('the canvas follows the device pixel ratio, and the panel scales with it', async () => {
  const widths = {};
  for (const dpr of [1, 2]) {
    const p = await openPage(env.browser, env.server.url + '?time=1', { width: 800, height: 450, deviceScaleFactor: dpr });
    try {
      await p.page.evaluate(() => window.grass.frames(2));
      const size = await p.page.evaluate(() => [document.getElementById('canvas').width, document.getElementById('canvas').height]);
      assert.deepEqual(size, [800 * dpr, 450 * dpr]);
      const scene = await capture(p.page, { ui: false });
      const withUi = await capture(p.page, { ui: true });
      assert.equal(scene.width, 800 * dpr);
      widths[dpr] = panelWidth(scene, withUi);
      assert.deepEqual(p.messages, []);
    } finally {
      await p.close();
    }
  }
  const ratio = widths[2] / widths[1];
  const detail = `panel ${widths[1]} px at DPR 1, ${widths[2]} px at DPR 2`;
  bound('panel width, DPR 2 over DPR 1 (low)', ratio, '>', 1.8, detail);
  bound('panel width, DPR 2 over DPR 1 (high)', ratio, '<', 2.2, detail);
});

test('without WebGL2 the page says so instead of showing a blank canvas', async () => {
  const p = await openPage(env.browser, env.server.url, {
    wait: false,
    init: () => {
      const get = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
        return type === 'webgl2' ? null : get.call(this, type, ...rest);
      };
    },
  });
  try {
    await p.page.waitForFunction(() => !document.getElementById('status').hidden &&
      document.getElementById('status').classList.contains('error'));
    const text = await p.page.textContent('#status-text');
    assert.match(text, /WebGL2/);
    assert.match(text, /Firefox|Chrome/);
    const rejected = await p.page.evaluate(() => window.grass.ready.then(() => 'resolved', (e) => e.message));
    assert.match(rejected, /WebGL2/);
  } finally {
    await p.close();
  }
});

test('the page runs under its Content-Security-Policy, with no inline script and nothing from another origin', async () => {
  const html = fs.readFileSync(path.join(WEB_DIR, 'index.html'), 'utf8');
  const csp = html.match(/http-equiv="Content-Security-Policy"\s+content="([^"]+)"/);
  assert.ok(csp, 'CSP meta tag');
  assert.match(csp[1], /script-src 'self' 'wasm-unsafe-eval'(;|$)/);
  assert.doesNotMatch(csp[1], /'unsafe-inline'|'unsafe-eval'|\*/);
  for (const tag of html.match(/<script\b[^>]*>/g)) assert.match(tag, /\bsrc="[^"/:]+"/, `external, relative script: ${tag}`);
  assert.doesNotMatch(html, /<script\b[^>]*>\s*[^<\s]/, 'no inline script body');
  assert.doesNotMatch(html, /\son[a-z]+="/i, 'no inline event handlers');
  assert.doesNotMatch(html, /style="/, 'no inline styles');

  const p = await openPage(env.browser, env.server.url + '?time=1', {
    init: () => {
      window.__violations = [];
      document.addEventListener('securitypolicyviolation', (e) => window.__violations.push(e.violatedDirective + ' ' + e.blockedURI));
    },
  });
  try {
    await p.page.click('#screenshot');  // exercises blob: and the 2D canvas under the policy
    await p.page.evaluate(() => window.grass.frames(2));
    assert.deepEqual(await p.page.evaluate(() => window.__violations), []);
    const stats = await p.page.evaluate(() => window.grass.stats());
    assert.ok(stats.instancesDrawn > 0, 'renders under the policy');
    const origins = new Set(await p.page.evaluate(() =>
      [location.href, ...performance.getEntriesByType('resource').map((e) => e.name)].map((u) => new URL(u).origin)));
    assert.ok(origins.size >= 1);
    for (const o of origins) assert.ok(o === new URL(env.server.url).origin || o === 'null', `request to ${o}`);
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});
