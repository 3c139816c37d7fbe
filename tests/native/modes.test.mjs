// Optimized against reference mode, natively: the same meadow near the camera, no per-blade GPU
// memory in the optimized mode, fewer blades drawn there, and the scale settings.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { runNative } from '../lib/native.mjs';
import { compare, meanColor } from '../lib/pixels.mjs';
import { GOLDEN, cameraArg, setArgs } from '../lib/scenes.mjs';

const base = ['--camera', cameraArg(GOLDEN.camera), '--time', String(GOLDEN.time), ...setArgs(GOLDEN.settings)];
const size = { width: GOLDEN.width, height: GOLDEN.height };
const lowerPart = (img, y0) => {
  const row = Math.floor(y0 * img.height);
  return { width: img.width, height: img.height - row, data: img.data.subarray(row * img.width * 4) };
};

test('near the camera the optimized meadow matches the reference meadow', async () => {
  const opt = await runNative(base, size);
  const ref = await runNative([...base, '--set', 'reference=true'], size);
  assert.equal(opt.code, 0, opt.stderr);
  assert.equal(ref.code, 0, ref.stderr);
  assert.equal(opt.stats.mode, 'optimized');
  assert.equal(ref.stats.mode, 'reference');
  // The nearest 30 % of the frame: the same blades at the same places (placement is bit-identical),
  // drawn with a 15-vertex curved blade instead of the report's 5 vertices, so edges move by a
  // pixel: a small mean difference, a minority of clearly different pixels, the same mean colour.
  const a = lowerPart(opt.image, 0.7), b = lowerPart(ref.image, 0.7);
  const d = compare(a, b, 40);
  assert.ok(d.meanAbs < 12, `mean difference ${d.meanAbs.toFixed(2)}`);
  assert.ok(d.fractionOver < 0.15, `${(d.fractionOver * 100).toFixed(1)} % of pixels differ clearly`);
  const la = meanColor(a).luma, lb = meanColor(b).luma;
  assert.ok(Math.abs(la - lb) / lb < 0.06, `mean luma ${la.toFixed(1)} vs ${lb.toFixed(1)}`);
});

test('optimized mode keeps no per-blade data and draws fewer blades', async () => {
  const opt = await runNative([...base, '--set', 'bladeCount=1000000'], size);
  const ref = await runNative([...base, '--set', 'bladeCount=1000000', '--set', 'reference=true'], size);
  assert.equal(opt.stats.bytesPerBlade, 0);
  assert.equal(ref.stats.bytesPerBlade, 20);
  assert.equal(ref.stats.bladesDrawn, 1000000);
  assert.ok(opt.stats.bladesDrawn < 250000, `optimized drew ${opt.stats.bladesDrawn} of 1,000,000 blades`);
  assert.ok(opt.stats.bladesDrawn > 10000);
  assert.ok(opt.stats.lodInstances[0] > 0 && opt.stats.lodInstances[2] > 0, 'near and far levels of detail both used');
});

test('16,000,000 blades on a 400 m field render', async () => {
  const r = await runNative([...base, '--set', 'bladeCount=16000000', '--set', 'terrainSize=400'], { ...size, frames: 2 });
  assert.equal(r.code, 0, r.stderr);
  assert.equal(r.stats.bladeCount, 16000000);
  assert.equal(r.stats.terrainSize, 400);
  // The meadow's tiles within reach of the walker, whatever the square the density is counted on.
  assert.ok(r.stats.tiles > 150 && r.stats.tiles < 400, `tiles in reach: ${r.stats.tiles}`);
  assert.ok(r.stats.bladesDrawn > 10000 && r.stats.bladesDrawn < 1000000, `drew ${r.stats.bladesDrawn}`);
});
