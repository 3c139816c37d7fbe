// Trampling in the browser: walking through the meadow bends the blades along the path, they spring
// back within a few seconds, and trampling=false bends nothing. Both grass modes.
//
// Nothing here depends on how fast the machine draws: the trail springs back on the animation clock,
// and the test steps that clock by hand (frozen, then moved a fixed step before each frame), so every
// run draws the same frames with the same trail in them. The wind is still and the sky clear, so the
// only thing that moves in the picture is the trail. The sprung-back picture is compared with one of
// the same place after standing there just as long with trampling on (the walker's own feet leave the
// same dent in both).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launchBrowser, startServer, openPage, capture } from '../lib/harness.mjs';
import { compare, greenFraction } from '../lib/pixels.mjs';
import { bound } from '../lib/bounds.mjs';
import { query } from '../lib/scenes.mjs';

let browser, server, p;
let clock = 1;  // the frozen animation clock, seconds
const set = (s) => p.page.evaluate((x) => window.grass.set(x), s);
const camera = (c) => p.page.evaluate((x) => window.grass.camera(x), c);
const shot = () => capture(p.page);
// Draws `n` frames, the clock moved `dt` seconds before each.
async function step(n, dt) {
  clock = await p.page.evaluate(async ({ n, dt, t }) => {
    for (let i = 0; i < n; ++i) {
      t += dt;
      window.grass.freeze(t);
      await window.grass.frames(1);
    }
    return t;
  }, { n, dt, t: clock });
}

before(async () => {
  browser = await launchBrowser();
  server = await startServer('/');
  // The default density (250,000 blades per 100 m square) on a 20 m square: reference mode then
  // draws a 20 m field of 10,000 blades, which is all the path needs, in a fraction of the time.
  const settings = { seed: 1337, ui: false, bladeCount: 10000, terrainSize: 20, windSpeed: 0, gustiness: 0,
                     cloudCover: 0, shadowCascades: 1 };
  p = await openPage(browser, `${server.url}?probe=false&${query(settings)}&time=${clock}`, { width: 320, height: 180 });
});
after(async () => {
  await p?.close();
  await browser?.close();
  await server?.close();
});

// Standing 2.5 m south of the path's end, looking north across it: the path crosses the middle of
// the frame.
const VIEW = { x: 0, z: 2.5, yaw: 0, pitch: -35 };
const band = (img) => {
  const x0 = Math.floor(img.width * 0.2), x1 = Math.floor(img.width * 0.8);
  const y0 = Math.floor(img.height * 0.3), y1 = Math.floor(img.height * 0.7);
  const w = x1 - x0, out = Buffer.alloc(w * (y1 - y0) * 4);
  for (let y = y0; y < y1; ++y) img.data.copy(out, (y - y0) * w * 4, (y * img.width + x0) * 4, (y * img.width + x1) * 4);
  return { width: w, height: y1 - y0, data: out };
};
// A walk from x = -2 to x = 0 along z = 0 at 4 m/s: 0.25 m a frame, 1/16 s of clock each (the
// segments between frames are stamped, so there are no gaps), then a jump back to the view (a jump
// stamps nothing on the way) and one more frame there.
async function walkThePath() {
  for (let x = -2; x <= 0.001; x += 0.25) {
    await camera({ x, z: 0, yaw: 90, pitch: -30 });
    await step(1, 1 / 16);
  }
  await camera(VIEW);
  await step(1, 1 / 16);
}
// Stands 6 s of clock in 60 frames. The picture follows the clock, not the frames (30 frames of
// 0.1 s and 60 of 0.05 s give the same picture); measured against the standing picture in Chromium:
// mean difference 4.3 after 1 s, 1.6 after 2 s, 0.28 after 3 s (0.31 % of pixels), 0.053 after 4 s
// and 0.0003 after 6 s (no pixel over the threshold).
const standStill = () => step(60, 0.1);

for (const reference of [false, true]) {
  const mode = reference ? 'reference' : 'optimized';
  test(`${mode}: the path bends, springs back in a few seconds, and trampling=false bends nothing`, async () => {
    await set({ reference, trampling: false });
    await camera(VIEW);
    await step(2, 0.1);
    const untouched = band(await shot());

    await walkThePath();
    const noTrail = band(await shot());
    // trampling=false: the walk must change nothing at all.
    bound(`${mode}: trampling=false, mean difference after the walk`, compare(untouched, noTrail).meanAbs, '==', 0);

    await set({ trampling: true });
    await camera(VIEW);
    await standStill();
    const standing = band(await shot());
    await walkThePath();
    const trampled = band(await shot());
    const bent = compare(untouched, trampled);
    // Blades 0.3-0.7 m tall, pushed flat within 0.6 m of the path, over the frame's width: a path
    // that does not bend reads 0 here (the walker's feet alone bend little of the band).
    bound(`${mode}: trampled path, mean difference`, bent.meanAbs, '>', 1.5);
    bound(`${mode}: trampled path, share of pixels changed`, bent.fractionOver, '>', 0.02);

    // Stand at the view until the path has sprung back: the same picture as before the walk. A
    // trail that never springs back (or springs back 5x slower) keeps the trampled picture here.
    await standStill();
    const recovered = compare(standing, band(await shot()));
    bound(`${mode}: sprung back, mean difference against standing`, recovered.meanAbs, '<', bent.meanAbs * 0.1);
    bound(`${mode}: sprung back, share of pixels changed against standing`, recovered.fractionOver, '<', 0.003);
    assert.deepEqual(p.messages, []);
  });
}

// With trampling off the trail's texture unit is not the trail's: it must not keep what a pass
// before left there. After TAA that was the G-buffer's depth, which the G-buffer pass draws into:
// WebGL rejects such a feedback loop (INVALID_OPERATION), and the grass was gone in every browser.
test('trampling off after TAA still draws the grass, with no GL error', async () => {
  await set({ reference: false, trampling: true, antiAliasing: 'fxaa' });
  await camera(VIEW);
  await step(2, 0.1);
  await p.page.evaluate(() => window.grass.glErrors());
  const grass = greenFraction(await shot());
  await set({ antiAliasing: 'taa' });
  await step(2, 0.1);
  await set({ trampling: false });
  await step(2, 0.1);
  const after = greenFraction(await shot());
  assert.deepEqual(await p.page.evaluate(() => window.grass.glErrors()), []);
  // The fault: a lost grass pass leaves no grass-green at all. Measured in Chromium under the default
  // sky (10:00), 10 runs: 19.7 % before, 17.3-18.6 % after (TAA's history holds however many frames
  // the page drew between the steps, so the share after varies by 1.3 points).
  bound('grass-green share with trampling and FXAA', grass, '>', 0.12);
  bound('grass-green share after TAA with trampling off, against before', after, '>', grass * 0.5);
  await set({ antiAliasing: 'fxaa' });
  assert.deepEqual(p.messages, []);
});
