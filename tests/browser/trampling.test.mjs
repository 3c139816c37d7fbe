// Trampling in the browser: walking through the meadow bends the blades along the path, they spring
// back within a few seconds of wall time (the trail runs on the wall clock, so a frozen wind clock
// does not stop it), and trampling=false bends nothing. Both grass modes.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launchBrowser, startServer, openPage, capture } from '../lib/harness.mjs';
import { compare, greenFraction } from '../lib/pixels.mjs';
import { query } from '../lib/scenes.mjs';

let browser, server, p;
const set = (s) => p.page.evaluate((x) => window.grass.set(x), s);
const camera = (c) => p.page.evaluate((x) => window.grass.camera(x), c);
const frames = (n) => p.page.evaluate((k) => window.grass.frames(k), n);
const shot = () => capture(p.page);

before(async () => {
  browser = await launchBrowser();
  server = await startServer('/');
  // The default density (250,000 blades per 100 m square) on a 20 m square: reference mode then
  // draws a 20 m field of 10,000 blades, which is all the path needs, in a fraction of the time.
  const settings = { seed: 1337, ui: false, bladeCount: 10000, terrainSize: 20, windSpeed: 0, shadowCascades: 1 };
  p = await openPage(browser, `${server.url}?probe=false&${query(settings)}&time=1`, { width: 320, height: 180 });
});
after(async () => {
  await p?.close();
  await browser?.close();
  await server?.close();
});

// Standing 2.5 m south of the path's end, looking north across it: the last metres of the path cross
// the middle of the frame (the first ones may have sprung back already when frames are slow).
const VIEW = { x: 0, z: 2.5, yaw: 0, pitch: -35 };
const band = (img) => {
  const x0 = Math.floor(img.width * 0.2), x1 = Math.floor(img.width * 0.8);
  const y0 = Math.floor(img.height * 0.3), y1 = Math.floor(img.height * 0.7);
  const w = x1 - x0, out = Buffer.alloc(w * (y1 - y0) * 4);
  for (let y = y0; y < y1; ++y) img.data.copy(out, (y - y0) * w * 4, (y * img.width + x0) * 4, (y * img.width + x1) * 4);
  return { width: w, height: y1 - y0, data: out };
};
// A brisk walk from x = -2 to x = 0 along z = 0: 0.25 m a frame (the segments between frames are
// stamped, so there are no gaps), then a jump back to the view (a jump stamps nothing on the way).
async function walkThePath() {
  for (let x = -2; x <= 0.001; x += 0.25) {
    await camera({ x, z: 0, yaw: 90, pitch: -30 });
    await frames(1);
  }
  await camera(VIEW);
}

// Stands for 3 s of wall time and at least 20 frames (a frame counts for at most 0.25 s: on a slow
// machine the trail springs back per frame); the wind clock stays frozen.
async function standStill() {
  const t0 = Date.now();
  let n = 0;
  while (Date.now() - t0 < 3000 || n < 20) { await frames(5); n += 5; }
}

for (const reference of [false, true]) {
  const mode = reference ? 'reference' : 'optimized';
  test(`${mode}: the path bends, springs back in a few seconds, and trampling=false bends nothing`, async () => {
    await set({ reference, trampling: false });
    await camera(VIEW);
    await frames(2);
    const untouched = band(await shot());

    await walkThePath();
    const noTrail = band(await shot());
    assert.equal(compare(untouched, noTrail).meanAbs, 0, 'trampling=false: the walk changed nothing');

    await set({ trampling: true });
    await camera(VIEW);
    // Standing at the view with trampling on: the blades at the walker's feet bend there too. The
    // picture is taken once they have settled (as long as the spring back below), so that both
    // sides of that comparison stand the same time; after 2 frames the feet's own trail was still
    // moving and the comparison sat at its threshold (0.32 % of pixels against 0.3 % in one run).
    await standStill();
    const standing = band(await shot());
    await walkThePath();
    const trampled = band(await shot());
    const bent = compare(untouched, trampled);
    // Blades 0.3-0.7 m tall, pushed flat within 0.6 m of the path, over the frame's width.
    console.log(`${mode}: trampled path ${bent.meanAbs.toFixed(2)} mean, ${(bent.fractionOver * 100).toFixed(1)} %`);
    assert.ok(bent.meanAbs > 1.5 && bent.fractionOver > 0.02,
      `the path shows: mean difference ${bent.meanAbs.toFixed(2)}, ${(bent.fractionOver * 100).toFixed(1)} % of pixels`);

    // Stand at the view until the path has sprung back.
    await standStill();
    const recovered = compare(standing, band(await shot()));
    console.log(`${mode}: recovered ${recovered.meanAbs.toFixed(3)} mean, ${(recovered.fractionOver * 100).toFixed(3)} %`);
    assert.ok(recovered.meanAbs < bent.meanAbs * 0.1 && recovered.fractionOver < 0.003,
      `sprung back: mean difference ${recovered.meanAbs.toFixed(3)}, ${(recovered.fractionOver * 100).toFixed(2)} % of pixels`);
    assert.deepEqual(p.messages, []);
  });
}

// With trampling off the trail's texture unit is not the trail's: it must not keep what a pass
// before left there. After TAA that was the G-buffer's depth, which the G-buffer pass draws into:
// WebGL rejects such a feedback loop (INVALID_OPERATION), and the grass was gone in every browser.
test('trampling off after TAA still draws the grass, with no GL error', async () => {
  await set({ reference: false, trampling: true, antiAliasing: 'fxaa' });
  await camera(VIEW);
  await frames(2);
  await p.page.evaluate(() => window.grass.glErrors());
  const grass = greenFraction(await shot());
  await set({ antiAliasing: 'taa' });
  await frames(2);
  await set({ trampling: false });
  await frames(2);
  const after = greenFraction(await shot());
  assert.deepEqual(await p.page.evaluate(() => window.grass.glErrors()), []);
  // Measured in Chromium under the default sky (10:00): 19.7 % -> 17.4-18.4 %; a lost grass pass
  // leaves none.
  assert.ok(grass > 0.12 && after > grass * 0.8, `grass-green pixels ${(grass * 100).toFixed(1)} % -> ${(after * 100).toFixed(1)} %`);
  await set({ antiAliasing: 'fxaa' });
  assert.deepEqual(p.messages, []);
});
