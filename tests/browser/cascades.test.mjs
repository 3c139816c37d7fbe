// Cascaded sun shadows in the browser (WebGL2's sampler2DArrayShadow): the debug view tints as many
// cascades as are set, and cascades keep the hill's shadow. The sharpness and stability checks
// run natively (tests/native/cascades.test.mjs) on the same shaders.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launchBrowser, startServer, openPage, capture } from '../lib/harness.mjs';
import { meanColor } from '../lib/pixels.mjs';
import { bound } from '../lib/bounds.mjs';
import { GOLDEN, HILL_SHADOW, cameraArg, query } from '../lib/scenes.mjs';

let browser, server, p;
const set = (s) => p.page.evaluate((x) => window.grass.set(x), s);
const camera = (c) => p.page.evaluate((x) => window.grass.camera(x), c);
const shot = () => capture(p.page);

before(async () => {
  browser = await launchBrowser();
  server = await startServer('/');
  const url = `${server.url}?probe=false&${query(GOLDEN.settings)}&camera=${cameraArg(GOLDEN.camera)}&time=${GOLDEN.time}`;
  p = await openPage(browser, url, { width: 320, height: 180 });
});
after(async () => {
  await p?.close();
  await browser?.close();
  await server?.close();
});

// The debug tints (lighting.frag), in order; debug = plain * 0.55 + tint * 0.45.
const TINTS = [[255, 38, 25], [25, 255, 38], [38, 76, 255], [255, 230, 13]];
function tintFractions(debug, plain) {
  const counts = [0, 0, 0, 0];
  const n = debug.width * debug.height;
  for (let i = 0; i < n; ++i) {
    // Untinted pixels (the sky, ground past the shadows' reach) are left out: a deep blue sky is
    // near the third cascade's tint.
    let moved = 0;
    for (let c = 0; c < 3; ++c) moved += Math.abs(debug.data[i * 4 + c] - plain.data[i * 4 + c]);
    if (moved < 12) continue;
    const t = [0, 1, 2].map((c) => (debug.data[i * 4 + c] - 0.55 * plain.data[i * 4 + c]) / 0.45);
    let best = -1, bestD = 60 * 60 * 3;
    TINTS.forEach((k, j) => {
      const d = (t[0] - k[0]) ** 2 + (t[1] - k[1]) ** 2 + (t[2] - k[2]) ** 2;
      if (d < bestD) { bestD = d; best = j; }
    });
    if (best >= 0) counts[best]++;
  }
  return counts.map((c) => c / n);
}

test('shadowDebug tints 1 to 4 cascades in as many colours', async () => {
  for (const n of [1, 3, 4]) {
    await set({ shadowCascades: n, shadowDebug: false });
    const plain = await shot();
    await set({ shadowDebug: true });
    const f = tintFractions(await shot(), plain);
    bound(`${n} cascades: tints covering over 1 % of the frame`, f.filter((x) => x > 0.01).length, '==', n,
      f.map((x) => x.toFixed(3)).join(', '));
  }
  await set({ shadowDebug: false });
  assert.deepEqual(p.messages, []);
});

test('three cascades keep the hill shadow on the slope', async () => {
  await set({ ...HILL_SHADOW.settings, bladeCount: 50000, shadowCascades: 3 });
  await camera(HILL_SHADOW.camera);
  await set({ shadows: false });
  const lit = meanColor(await shot(), HILL_SHADOW.region).luma;
  await set({ shadows: true });
  const shadowed = meanColor(await shot(), HILL_SHADOW.region).luma;
  const detail = `shadowed ${shadowed.toFixed(1)} vs lit ${lit.toFixed(1)}`;
  bound('three cascades, hill shadow luma against lit * 0.92', shadowed, '<', lit * 0.92, detail);
  bound('three cascades, hill shadow luma below lit', lit - shadowed, '>', 4, detail);
});
