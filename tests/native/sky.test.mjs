// The sky and the day on the desktop: the same atmosphere as in the browser (a blue zenith at noon,
// a low sun warming the grass, stars and a readable meadow at midnight under the moon), and the day
// passing with daySpeed: the sun moves along its path, the sky-view LUT is redrawn as it does.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { runNative } from '../lib/native.mjs';
import { meanColor } from '../lib/pixels.mjs';
import { GOLDEN, cameraArg, setArgs } from '../lib/scenes.mjs';

const size = { width: GOLDEN.width, height: GOLDEN.height, frames: 3 };
const base = (camera, settings) => ['--camera', cameraArg(camera), '--time', String(GOLDEN.time), ...setArgs({ ...GOLDEN.settings, cloudCover: 0, ...settings })];
const luma = (c) => c.luma;

test('natively too: a blue zenith at noon, a warm low sun, a readable night with stars', async () => {
  const up = { ...GOLDEN.camera, pitch: 89 };
  const noonUp = await runNative(base(up, { timeOfDay: 12 }), size);
  assert.equal(noonUp.code, 0, noonUp.stderr);
  const z = meanColor(noonUp.image, { x0: 0.3, y0: 0.3, x1: 0.7, y1: 0.7 });
  assert.ok(z.b > z.g && z.g > z.r && z.b > 1.3 * z.r, `zenith ${z.r.toFixed(0)},${z.g.toFixed(0)},${z.b.toFixed(0)} is not blue`);

  const near = { y0: 0.6, y1: 1 };
  const noon = meanColor((await runNative(base(GOLDEN.camera, { timeOfDay: 12 }), size)).image, near);
  const low = meanColor((await runNative(base(GOLDEN.camera, { timeOfDay: 12, lightPitch: 3 }), size)).image, near);
  assert.ok(low.r / low.b >= 1.5 * (noon.r / noon.b), `red over blue ${(low.r / low.b).toFixed(2)} at 3 degrees, ${(noon.r / noon.b).toFixed(2)} at noon`);

  const night = await runNative(base({ ...GOLDEN.camera, yaw: 200, pitch: 20 }, { timeOfDay: 0 }), size);
  assert.equal(night.stats.sky.moonLights, true);
  const all = meanColor(night.image);
  assert.ok(luma(all) > 8 && luma(all) < 120, `midnight mean luma ${luma(all).toFixed(1)}`);
  let stars = 0;
  const img = night.image, L = (x, y) => { const i = (y * img.width + x) * 4; return 0.2126 * img.data[i] + 0.7152 * img.data[i + 1] + 0.0722 * img.data[i + 2]; };
  for (let y = 1; y < img.height * 0.4; ++y)
    for (let x = 1; x < img.width - 1; ++x)
      if (L(x, y) > (L(x - 1, y) + L(x + 1, y) + L(x, y - 1) + L(x, y + 1)) / 4 + 25) ++stars;
  assert.ok(stars >= 20, `${stars} stars`);
});

test('daySpeed lets the day pass: the sun moves and the sky is redrawn', async () => {
  // Six hours a minute for 40 frames of the running clock (at most 0.25 s a frame: 1 hour).
  const run = await runNative(['--set', 'ui=false', '--set', 'daySpeed=6', '--set', 'timeOfDay=17'], { ...size, frames: 40 });
  assert.equal(run.code, 0, run.stderr);
  const sky = run.stats.sky;
  assert.ok(sky.timeOfDay > 17 && sky.timeOfDay <= 18.01, `the clock stands at ${sky.timeOfDay}`);
  assert.ok(sky.skyLuts >= 20, `${sky.skyLuts} sky-view redraws in 40 frames`);
  assert.equal(sky.airLuts, 1, 'the air itself did not change');
  const still = await runNative(['--set', 'ui=false', '--set', 'timeOfDay=17'], { ...size, frames: 40 });
  assert.equal(still.stats.sky.skyLuts, 1, 'a still day draws its sky once');
  assert.equal(still.stats.sky.timeOfDay, 17);
});
