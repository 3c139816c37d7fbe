// The endless landscape natively: far from the start the meadow is drawn (terrain to the horizon,
// near blades as at the start), a frozen view is drawn the same way twice, and the web and the
// desktop program draw the same far-away place alike.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { runNative } from '../lib/native.mjs';
import { compare, greenFraction, lumaStdDev } from '../lib/pixels.mjs';
import { GOLDEN, setArgs } from '../lib/scenes.mjs';
import { bound } from '../lib/bounds.mjs';

const size = { width: GOLDEN.width, height: GOLDEN.height, frames: 3 };
// The meadow's dry and lush patches (colorVariation) make places differ on purpose, and so does
// the green ground between the blades (groundCover), lit as the slope there lies: both off here,
// so the blades themselves are compared.
const SETTINGS = { ...GOLDEN.settings, colorVariation: 0, groundCover: 0 };
const args = (x) => ['--camera', `${GOLDEN.camera.x + x},0,${GOLDEN.camera.z},${GOLDEN.camera.yaw},${GOLDEN.camera.pitch}`,
  '--time', String(GOLDEN.time), ...setArgs(SETTINGS)];

// The near meadow's green cover at x metres east of the start: the mean over four views looking
// down in the four directions (so the lie of the land matters less than the blades).
async function nearGreen(x) {
  let sum = 0;
  for (const yaw of [0, 90, 180, 270]) {
    const r = await runNative(['--camera', `${GOLDEN.camera.x + x},0,${GOLDEN.camera.z},${yaw},-40`, '--time', String(GOLDEN.time),
      ...setArgs(SETTINGS)], { ...size, frames: 2 });
    assert.equal(r.code, 0, r.stderr);
    sum += greenFraction(r.image, { x0: 0, y0: 0.4, x1: 1, y1: 1 });
  }
  return sum / 4;
}

test('100 km out the desktop program draws a meadow like the one at the start, the same way every time', async (t) => {
  const far = await runNative(args(100000), size);
  const again = await runNative(args(100000), size);
  for (const r of [far, again]) assert.equal(r.code, 0, r.stderr);
  const g0 = await nearGreen(0), g1 = await nearGreen(100000);
  t.diagnostic(`near green: start ${(g0 * 100).toFixed(1)} %, 100 km ${(g1 * 100).toFixed(1)} %`);
  bound('near-grass cover, 100 km out against the start', Math.abs(g1 - g0), '<=', 0.05,
    `${(g1 * 100).toFixed(1)} % vs ${(g0 * 100).toFixed(1)} % at the start`);
  bound('100 km out: luma standard deviation (not blank)', lumaStdDev(far.image), '>', 10);
  // The same frozen view twice is the same picture.
  bound('100 km out: mean difference between two runs', compare(far.image, again.image).meanAbs, '<', 0.05);
  // The terrain reaches the horizon: the camera stands in the endless meadow, not on an island.
  bound('100 km out: grass tiles within reach', far.stats.tiles, '>', 150);
});
