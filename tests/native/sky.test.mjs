// The sky and the day on the desktop: the same atmosphere as in the browser (a blue zenith at noon,
// a low sun warming the grass, stars and a readable meadow at midnight under the moon), and the day
// passing with daySpeed: the sun moves along its path, the sky-view LUT is redrawn as it does; fog
// and the seasons, and rain, as the browser shows them.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { runNative } from '../lib/native.mjs';
import { meanColor } from '../lib/pixels.mjs';
import { GOLDEN, cameraArg, setArgs } from '../lib/scenes.mjs';
import { bound, steppedSeconds } from '../lib/bounds.mjs';

const size = { width: GOLDEN.width, height: GOLDEN.height, frames: 3 };
const base = (camera, settings) => ['--camera', cameraArg(camera), '--time', String(GOLDEN.time), ...setArgs({ ...GOLDEN.settings, cloudCover: 0, ...settings })];
const luma = (c) => c.luma;

test('natively too: a blue zenith at noon, a warm low sun, a readable night with stars', async () => {
  const up = { ...GOLDEN.camera, pitch: 89 };
  const noonUp = await runNative(base(up, { timeOfDay: 12 }), size);
  assert.equal(noonUp.code, 0, noonUp.stderr);
  const z = meanColor(noonUp.image, { x0: 0.3, y0: 0.3, x1: 0.7, y1: 0.7 });
  // The zenith is blue.
  const zd = `zenith ${z.r.toFixed(0)},${z.g.toFixed(0)},${z.b.toFixed(0)}`;
  bound('noon zenith: blue against green', z.b, '>', z.g, zd);
  bound('noon zenith: green against red', z.g, '>', z.r, zd);
  bound('noon zenith: blue against red', z.b, '>', 1.3 * z.r, zd);

  const near = { y0: 0.6, y1: 1 };
  const noon = meanColor((await runNative(base(GOLDEN.camera, { timeOfDay: 12 }), size)).image, near);
  const low = meanColor((await runNative(base(GOLDEN.camera, { timeOfDay: 12, lightPitch: 3 }), size)).image, near);
  bound('near grass: red over blue with the sun at 3 degrees, against noon', low.r / low.b, '>=', 1.5 * (noon.r / noon.b),
    `red over blue ${(low.r / low.b).toFixed(2)} at 3 degrees, ${(noon.r / noon.b).toFixed(2)} at noon`);

  const night = await runNative(base({ ...GOLDEN.camera, yaw: 200, pitch: 20 }, { timeOfDay: 0 }), size);
  assert.equal(night.stats.sky.moonLights, true);
  const all = meanColor(night.image);
  bound('midnight: mean luma (low)', luma(all), '>', 8);
  bound('midnight: mean luma (high)', luma(all), '<', 120);
  let stars = 0;
  const img = night.image, L = (x, y) => { const i = (y * img.width + x) * 4; return 0.2126 * img.data[i] + 0.7152 * img.data[i + 1] + 0.0722 * img.data[i + 2]; };
  for (let y = 1; y < img.height * 0.4; ++y)
    for (let x = 1; x < img.width - 1; ++x)
      if (L(x, y) > (L(x - 1, y) + L(x + 1, y) + L(x, y - 1) + L(x, y + 1)) / 4 + 25) ++stars;
  bound('midnight: stars', stars, '>=', 20);
});

test('daySpeed lets the day pass: the sun moves and the sky is redrawn', async () => {
  // Six hours a minute for 40 frames of the running clock.
  const run = await runNative(['--set', 'ui=false', '--set', 'daySpeed=6', '--set', 'timeOfDay=17', '--benchmark'], { ...size, frames: 40 });
  assert.equal(run.code, 0, run.stderr);
  const sky = run.stats.sky;
  // A rate over the seconds the frames stepped (each counted at most 0.25 s, as the meadow counts
  // its clock's steps; the first frame steps none), not an hour: the hour grew with the frames'
  // wall time (17.51 to 17.88 over five runs). The day passes by daySpeed (6 hours a minute, 0.1
  // an hour a second) times each step, so the ratio is 1 but for rounding; a day that stands
  // gives 0, one counted in hours a second 60.
  const seconds = steppedSeconds(run.stats.frameTimes);
  const detail = `${(sky.timeOfDay - 17).toFixed(4)} h in ${seconds.toFixed(3)} s over ${run.stats.frameTimes.length} steps`;
  // (Every frame drawn steps: the 40 counted and the start's before them, grass::Stats::startFrames.)
  bound('daySpeed 6: steps timed in 40 frames and the start\'s', run.stats.frameTimes.length, '==', run.stats.frame - 1, detail);
  bound('daySpeed 6: frames drawn, against the 40 counted', run.stats.frame, '>=', 40);
  bound('daySpeed 6: hours passed a second, over 0.1 (low)', (sky.timeOfDay - 17) / seconds / 0.1, '>', 0.9, detail);
  bound('daySpeed 6: hours passed a second, over 0.1 (high)', (sky.timeOfDay - 17) / seconds / 0.1, '<', 1.1, detail);
  bound('daySpeed 6: sky-view redraws in 40 frames', sky.skyLuts, '>=', 20);
  // The air itself did not change.
  bound('daySpeed 6: air LUT draws in 40 frames', sky.airLuts, '==', 1);
  const still = await runNative(['--set', 'ui=false', '--set', 'timeOfDay=17'], { ...size, frames: 40 });
  // A still day draws its sky once.
  bound('still day: sky-view draws in 40 frames', still.stats.sky.skyLuts, '==', 1);
  bound('still day: time of day after 40 frames', still.stats.sky.timeOfDay, '==', 17);
});

test('natively too: fog fades the far hills into the sky, and autumn turns the meadow gold', async () => {
  // The browser's checks (tests/browser/sky.test.mjs) on the desktop build: the far hills against
  // the sky just above them with fog 0.7 and without (measured 0.62 in Chromium; no fog 1), the near
  // meadow's red over green on day 290 against day 80 under the same sun (1.26 in Chromium).
  const still = { gustiness: 0, windSpeed: 0 };
  const shot = async (settings) => {
    const r = await runNative(base(GOLDEN.camera, { ...still, ...settings }), size);
    assert.equal(r.code, 0, r.stderr);
    return r.image;
  };
  const against = (img) => Math.abs(meanColor(img, { y0: 0.4, y1: 0.467 }).luma - meanColor(img, { y0: 0.3, y1: 0.37 }).luma);
  const clear = await shot({ fog: 0 }), foggy = await shot({ fog: 0.7 });
  bound('native fog 0.7: far hills\' contrast with the sky, against none', against(foggy) / against(clear), '<', 0.8,
    `${against(clear).toFixed(1)} clear, ${against(foggy).toFixed(1)} in fog`);
  const sun = { timeOfDay: 11, lightPitch: 35, lightYaw: -20 };
  const spring = meanColor(await shot({ ...sun, dayOfYear: 80 }), { y0: 0.6, y1: 1 });
  const autumn = meanColor(await shot({ ...sun, dayOfYear: 290 }), { y0: 0.6, y1: 1 });
  bound('native autumn: near meadow red over green, against spring', (autumn.r / autumn.g) / (spring.r / spring.g), '>', 1.15);
});

test('natively too: rain greys the sky, falls, and darkens the wet meadow', async () => {
  // No wind (the same blades): a downpour against a dry day. Natively the first frame starts the
  // meadow as wet as the rain it opens with.
  const still = { gustiness: 0, windSpeed: 0 };
  const dry = await runNative(base(GOLDEN.camera, still), size);
  const wet = await runNative(base(GOLDEN.camera, { ...still, rain: 1 }), size);
  assert.equal(wet.code, 0, wet.stderr);
  bound('natively, rain 1: drops drawn', wet.stats.sky.rainDrops, '>', 1000);
  bound('natively, rain 1: the meadow\'s wetness', wet.stats.sky.wetness, '==', 1);
  bound('natively, no rain: the meadow\'s wetness', dry.stats.sky.wetness, '==', 0);
  const sky = { y0: 0, y1: 0.3 }, near = { y0: 0.6, y1: 1 };
  const saturation = (c) => (Math.max(c.r, c.g, c.b) - Math.min(c.r, c.g, c.b)) / Math.max(c.r, c.g, c.b);
  const drySky = meanColor(dry.image, sky), wetSky = meanColor(wet.image, sky);
  const detail = `sky rgb ${[drySky.r, drySky.g, drySky.b].map((v) => v.toFixed(0))} dry, ${[wetSky.r, wetSky.g, wetSky.b].map((v) => v.toFixed(0))} in rain`;
  bound('natively, dry: the sky\'s saturation (blue)', saturation(drySky), '>', 0.25, detail);
  bound('natively, rain 1: the sky\'s saturation (grey)', saturation(wetSky), '<', 0.1, detail);
  // Measured: 0.55 (as in the browsers).
  const ratio = luma(meanColor(wet.image, near)) / luma(meanColor(dry.image, near));
  bound('natively, rain 1: the near meadow\'s luma, against dry', ratio, '<', 0.85);
  bound('natively, rain 1: the near meadow\'s luma, against dry (readable)', ratio, '>', 0.3);
});
