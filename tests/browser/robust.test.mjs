// What the page survives: hostile URL parameters and stored values, far too many blades, a GPU
// allocation that fails, a lost WebGL context, tiny/huge/odd window sizes, a hidden (frozen) tab,
// and settings changed every frame without the heap growing.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, openPage, capture, caps } from '../lib/harness.mjs';
import { compare, lumaStdDev, greenFraction } from '../lib/pixels.mjs';
import { bound } from '../lib/bounds.mjs';

const env = useBrowser();

const LONG = 'x'.repeat(5000);

// [name, value, expected setting afterwards (undefined: the default), warns]
const BAD_URL = [
  ['bladeCount', 'NaN', undefined, true],
  ['bladeCount', '-7', 0, true],
  ['lightPitch', 'Infinity', undefined, true],
  ['lightYaw', '', undefined, true],
  ['lightIntensity', '-5', 0, true],
  ['lightColor', '#12345', undefined, true],
  ['skyColor', 'red', undefined, true],
  ['shadows', 'maybe', undefined, true],
  ['windSpeed', '1e400', undefined, true],
  ['windDirection', LONG, undefined, true],
  ['seed', '-1', 0, true],
  ['ambientOcclusion', '3.5', 1, true],
  ['shadowMapSize', '0', 256, true],
  ['terrainSize', '1e9', 1000, true],
  ['lightType', 'laser', undefined, true],
  ['pointLightPosition', '1,2', undefined, true],
  ['mouseSensitivity', 'true', undefined, true],
  ['multiDraw', '2', undefined, true],
  ['reference', '[object Object]', undefined, true],
  ['noSuchSetting', '1', undefined, true],
  [LONG, '1', undefined, true],
  ['camera', 'NaN,1,2,3,4', undefined, true],
  ['camera', '1,2,3', undefined, true],
  ['time', 'soon', undefined, true],
];

test('hostile URL parameters are clamped or ignored with at most one warning each, and the page renders', async () => {
  const query = BAD_URL.map(([n, v]) => encodeURIComponent(n) + '=' + encodeURIComponent(v)).join('&') + '&ui=false';
  const p = await openPage(env.browser, `${env.server.url}?${query}`, { width: 320, height: 180 });
  try {
    const { page } = p;
    const s = await page.evaluate(() => window.grass.settings());
    const d = await page.evaluate(() => window.grass.defaults());
    const last = new Map(BAD_URL.map(([name, , expected]) => [name, expected]));  // a repeated name: the last wins
    for (const [name, expected] of last) {
      if (!(name in d)) continue;
      assert.deepEqual(s[name], expected === undefined ? d[name] : expected, `${name} after a bad value`);
    }
    bound('hostile URL: warnings, at most one per bad value', p.messages.length, '<=', BAD_URL.length,
          `${BAD_URL.length} bad values`);
    assert.ok(p.messages.every((m) => m.startsWith('warning:')), p.messages.filter((m) => !m.startsWith('warning:')).join('\n'));
    for (const name of ['bladeCount', 'lightPitch', 'lightColor', 'shadows', 'windSpeed', 'noSuchSetting', 'lightType']) {
      const n = p.messages.filter((m) => m.includes(`'${name}'`)).length;
      // bladeCount appears twice in the list
      bound(`hostile URL: warnings for ${name} (low)`, n, '>=', 1);
      bound(`hostile URL: warnings for ${name} (high)`, n, '<=', 2);
    }
    // Warnings stay short: every one under 400 characters, so the longest is.
    const longest = p.messages.reduce((a, m) => (m.length > a.length ? m : a), '');
    bound('hostile URL: longest warning (chars)', longest.length, '<', 400, longest.slice(0, 120));
    bound('hostile URL: warnings for camera', p.messages.filter((m) => m.includes('camera')).length, '==', 2);
    bound('hostile URL: warnings for time', p.messages.filter((m) => m.includes('time')).length, '==', 1);
    await page.evaluate(() => window.grass.frames(2));
    // lightIntensity -5 was clamped to 0: no sunlight, a dark sky and meadow. With light again the
    // page draws its scene.
    await page.evaluate(async () => { window.grass.set({ lightIntensity: 3.2 }); await window.grass.frames(2); });
    const img = await capture(page);
    bound('hostile URL: luma standard deviation (still renders)', lumaStdDev(img), '>', 10);
    assert.deepEqual(await page.evaluate(() => window.grass.glErrors()), []);
  } finally {
    await p.close();
  }
});

test('stored settings: bad values are judged like URL values, a record that does not parse is discarded', async () => {
  const badStored = {
    version: 1,
    settings: {
      lightPitch: 'NaN', bladeCount: { nested: true }, shadows: [1, 2], windSpeed: null, skyColor: 12,
      lightIntensity: 1e308, seed: 'abc', unknownThing: 5, lightColor: '#00ff00',
    },
  };
  let p = await openPage(env.browser, env.server.url + '?ui=false', {
    init: (rec) => localStorage.setItem('grass-renderer.settings', JSON.stringify(rec)), initArg: badStored,
  });
  try {
    const s = await p.page.evaluate(() => window.grass.settings());
    const d = await p.page.evaluate(() => window.grass.defaults());
    for (const k of ['lightPitch', 'bladeCount', 'shadows', 'windSpeed', 'skyColor', 'seed']) assert.deepEqual(s[k], d[k], k);
    assert.equal(s.lightIntensity, 20, 'clamped');
    assert.equal(s.lightColor, '#00ff00', 'the good value is kept');
    bound('bad stored values: warnings (low)', p.messages.length, '>=', 7, p.messages.join('\n'));
    bound('bad stored values: warnings (high)', p.messages.length, '<=', 8, p.messages.join('\n'));
    bound('bad stored values: luma standard deviation (not blank)', lumaStdDev(await capture(p.page)), '>', 10);
  } finally {
    await p.close();
  }
  for (const record of ['{not json', JSON.stringify({ version: 99, settings: { lightPitch: 10 } }), '[1,2,3]', '"text"',
    JSON.stringify({ version: 1, settings: 'lightPitch=10' })]) {
    p = await openPage(env.browser, env.server.url + '?ui=false', {
      init: (rec) => localStorage.setItem('grass-renderer.settings', rec), initArg: record,
    });
    try {
      bound(`stored record ${record}: warnings`, p.messages.length, '==', 1, p.messages.join('\n'));
      assert.match(p.messages[0], /discarded the stored settings/);
      const s = await p.page.evaluate(() => window.grass.settings());
      assert.equal(s.lightPitch, (await p.page.evaluate(() => window.grass.defaults())).lightPitch);
      assert.equal(await p.page.evaluate(() => localStorage.getItem('grass-renderer.settings')), null, 'removed');
      bound(`stored record ${record}: luma standard deviation (not blank)`, lumaStdDev(await capture(p.page)), '>', 10);
    } finally {
      await p.close();
    }
  }
});

test('far too many blades are clamped; reference mode past its memory budget says so and keeps running', async () => {
  const p = await openPage(env.browser, env.server.url + '?time=1', { width: 320, height: 180 });
  try {
    const { page } = p;
    let s = await page.evaluate(() => window.grass.set({ bladeCount: 1e12 }));
    assert.equal(s.bladeCount, 16777216);
    await page.evaluate(() => window.grass.frames(2));
    assert.equal((await page.evaluate(() => window.grass.stats())).bladeCount, 16777216);
    bound('16.7 M blades: green share (drawn)', greenFraction(await capture(page)), '>', 0.2);

    s = await page.evaluate(() => window.grass.set({ reference: true }));
    await page.evaluate(() => window.grass.frames(2));
    const stats = await page.evaluate(() => window.grass.stats());
    assert.match(stats.error, /reference mode holds at most \d+ blades/);
    await page.waitForFunction(() => !document.getElementById('notice').hidden, null, { timeout: 30000 });
    assert.match(await page.textContent('#notice'), /reference mode holds at most/);
    const img = await capture(page);
    bound('reference past its budget: luma standard deviation (terrain and sky still drawn)', lumaStdDev(img), '>', 10);
    // Back within limits: the message goes away, the grass comes back.
    await page.evaluate(() => window.grass.set({ bladeCount: 200000 }));
    await page.evaluate(() => window.grass.frames(2));
    assert.equal((await page.evaluate(() => window.grass.stats())).error, null);
    // Measured 0.085 here with the meadow's look (olive and straw blades are not all
    // green-dominant pixels); bare ground 0.000.
    bound('reference back within its budget: green share', greenFraction(await capture(page)), '>', 0.04);
    assert.ok(p.messages.every((m) => /reference mode holds at most|clamped/.test(m)), p.messages.join('\n'));
  } finally {
    await p.close();
  }
});

// Stands in for a GPU that runs out of memory: large buffer uploads fail with OUT_OF_MEMORY, as
// WebGL reports it, so the page's handling of a failed allocation runs for real.
function failLargeUploads() {
  const proto = WebGL2RenderingContext.prototype;
  const bufferData = proto.bufferData;
  const getError = proto.getError;
  let pending = 0;
  proto.bufferData = function (target, sizeOrData, ...rest) {
    // bufferData(target, size, usage) or (target, data, usage[, srcOffset[, length]]): Emscripten
    // passes its whole heap with an offset and a length.
    const bytes = typeof sizeOrData === 'number' ? sizeOrData
      : rest.length >= 3 && rest[2] ? rest[2] : (sizeOrData && sizeOrData.byteLength) || 0;
    if (bytes > 32 * 1024 * 1024) { pending = 0x0505; return; }
    return bufferData.call(this, target, sizeOrData, ...rest);
  };
  proto.getError = function () {
    if (pending) { const e = pending; pending = 0; return e; }
    return getError.call(this);
  };
}

test('a GPU allocation that fails leaves the page running with a message', async () => {
  const p = await openPage(env.browser, env.server.url + '?time=1&reference=true&bladeCount=3000000', {
    width: 320, height: 180, init: failLargeUploads,
  });
  try {
    const { page } = p;
    await page.evaluate(() => window.grass.frames(2));
    const stats = await page.evaluate(() => window.grass.stats());
    assert.match(stats.error, /the GPU could not allocate 57 MiB for 3000000 reference grass blades/);
    await page.waitForFunction(() => !document.getElementById('notice').hidden, null, { timeout: 30000 });
    bound('failed GPU allocation: luma standard deviation (not blank)', lumaStdDev(await capture(page)), '>', 10);
    await page.evaluate(() => window.grass.set({ bladeCount: 100000 }));
    await page.evaluate(() => window.grass.frames(2));
    assert.equal((await page.evaluate(() => window.grass.stats())).error, null, 'recovers with a count that fits');
    // Measured 0.050 with the meadow's look; bare ground 0.000.
    bound('failed GPU allocation, recovered: green share', greenFraction(await capture(page)), '>', 0.025);
  } finally {
    await p.close();
  }
});

test('a lost WebGL context is restored and draws the same scene again', async () => {
  const p = await openPage(env.browser, env.server.url + '?time=1', { width: 320, height: 180 });
  try {
    const { page } = p;
    await page.evaluate(() => window.grass.frames(2));
    const before = await capture(page, { ui: true });
    await page.evaluate(() => {
      window.__lose = document.getElementById('canvas').getContext('webgl2').getExtension('WEBGL_lose_context');
      window.__lose.loseContext();
    });
    await page.waitForFunction(() => !document.getElementById('status').hidden);
    assert.match(await page.textContent('#status-text'), /lost.*Restoring/s);
    await page.evaluate(() => window.__lose.restoreContext());
    await page.waitForFunction(() => document.getElementById('status').hidden, null, { timeout: 30000 });
    await page.evaluate(() => window.grass.frames(3));
    const after = await capture(page, { ui: true });
    const d = compare(before, after);
    bound('lost context restored: mean difference from before', d.meanAbs, '<', 1, JSON.stringify(d));
    bound('lost context restored: share of pixels that differ', d.fractionOver, '<', 0.01, JSON.stringify(d));
    bound('lost context restored: green share (grass is back)', greenFraction(after), '>', 0.1);
    assert.deepEqual(await page.evaluate(() => window.grass.glErrors()), []);
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});

test('tiny, huge and odd window sizes: no GL error, no console error', async () => {
  const p = await openPage(env.browser, env.server.url + '?time=1', { width: 320, height: 180 });
  try {
    const { page } = p;
    for (const [w, h] of [[1, 1], [2200, 1300], [333, 77], [77, 333], [1, 600], [320, 180]]) {
      await page.setViewportSize({ width: w, height: h });
      await page.evaluate(() => window.grass.frames(1));
      const size = await page.evaluate(() => [document.getElementById('canvas').width, document.getElementById('canvas').height]);
      assert.deepEqual(size, [w, h], `canvas follows ${w}x${h}`);
      assert.deepEqual(await page.evaluate(() => window.grass.glErrors()), [], `GL errors at ${w}x${h}`);
    }
    bound('odd window sizes: luma standard deviation (not blank)', lumaStdDev(await capture(page)), '>', 10);
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});

test('a hidden or frozen tab: coming back does not jump or break anything', {
  skip: !caps.background && 'this engine\'s driver cannot hide or freeze a page (classic WebDriver has no such command, and minimising a window needs a window manager)',
}, async () => {
  const p = await openPage(env.browser, env.server.url + '?time=1', { width: 320, height: 180 });
  try {
    const { page } = p;
    await page.evaluate(() => window.grass.frames(2));
    const cam0 = await page.evaluate(() => window.grass.camera());
    await p.background(1500);
    await page.evaluate(() => window.grass.frames(3));
    const cam1 = await page.evaluate(() => window.grass.camera());
    bound('hidden tab: camera moved (m)', Math.hypot(cam1.x - cam0.x, cam1.z - cam0.z), '<', 1e-3);
    assert.deepEqual(await page.evaluate(() => window.grass.glErrors()), []);
    bound('hidden tab: luma standard deviation (not blank)', lumaStdDev(await capture(page)), '>', 10);
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});

test('settings changed every frame for 300 frames: no GL error, and the heap does not keep growing', async () => {
  const p = await openPage(env.browser, env.server.url + '?time=1&bladeCount=5000&shadowMapSize=256&ui=false', { width: 96, height: 54 });
  try {
    const { page } = p;
    const result = await page.evaluate(async () => {
      const g = window.grass;
      const samples = [];
      for (let i = 0; i < 300; ++i) {
        g.set({
          lightPitch: 10 + (i % 70), lightColor: i % 2 ? '#ffeedd' : '#ddeeff', shadows: i % 5 !== 0,
          bladeCount: 5000 + (i % 7) * 1000, windSpeed: i % 10, reference: i % 50 < 5, lightType: i % 40 < 3 ? 'point' : 'sun',
          // The passes that came later, in orders no single test takes: each must bind what it reads.
          antiAliasing: ['off', 'fxaa', 'taa'][i % 3], trampling: i % 4 !== 0, bladeTransparency: i % 6 < 3,
          shadowCascades: 1 + (i % 4), renderScale: i % 8 === 0 ? 0.5 : 1,
        });
        g.camera({ yaw: i * 3 });
        await g.frames(1);
        if (i === 100 || i === 299) samples.push(Object.assign(g.memory(), { ms: performance.now() }));
      }
      return { samples, errors: g.glErrors(), frame: g.stats().frame };
    });
    assert.deepEqual(result.errors, []);
    const [a, b] = result.samples;
    const growth = b.usedBytes - a.usedBytes;
    bound('settings every frame: malloc\'d bytes grown, frame 100 to 300', growth, '<', 256 * 1024,
          `${a.usedBytes} -> ${b.usedBytes}`);
    bound('settings every frame: wasm heap bytes at frame 300 (did not grow)', b.heapBytes, '==', a.heapBytes);
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});
