// Optimized against reference mode, natively: the same meadow near the camera, no per-blade GPU
// memory in the optimized mode, fewer blades drawn there, and the scale settings.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { runNative } from '../lib/native.mjs';
import { compare, meanColor } from '../lib/pixels.mjs';
import { GOLDEN, cameraArg, setArgs } from '../lib/scenes.mjs';
import { bound } from '../lib/bounds.mjs';

const base = ['--camera', cameraArg(GOLDEN.camera), '--time', String(GOLDEN.time), ...setArgs(GOLDEN.settings)];
const size = { width: GOLDEN.width, height: GOLDEN.height };
const lowerPart = (img, y0) => {
  const row = Math.floor(y0 * img.height);
  return { width: img.width, height: img.height - row, data: img.data.subarray(row * img.width * 4) };
};

test('near the camera the optimized meadow matches the reference meadow', async () => {
  // (The report's renderer has bare soil between its blades: so has the optimized meadow here.)
  const opt = await runNative([...base, '--set', 'groundCover=0'], size);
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
  bound('nearest 30 %, optimized against reference: mean difference', d.meanAbs, '<', 12);
  bound('nearest 30 %, optimized against reference: share of pixels over 40', d.fractionOver, '<', 0.15);
  const la = meanColor(a).luma, lb = meanColor(b).luma;
  bound('nearest 30 %, optimized against reference: relative mean luma difference', Math.abs(la - lb) / lb, '<', 0.06,
    `mean luma ${la.toFixed(1)} vs ${lb.toFixed(1)}`);
});

test('optimized mode keeps no per-blade data and draws fewer blades', async () => {
  const opt = await runNative([...base, '--set', 'bladeCount=1000000'], size);
  const ref = await runNative([...base, '--set', 'bladeCount=1000000', '--set', 'reference=true'], size);
  assert.equal(opt.stats.bytesPerBlade, 0);
  assert.equal(ref.stats.bytesPerBlade, 20);
  bound('1,000,000 blades: blades drawn in reference mode', ref.stats.bladesDrawn, '==', 1000000);
  bound('1,000,000 blades: blades drawn in optimized mode (high)', opt.stats.bladesDrawn, '<', 250000);
  bound('1,000,000 blades: blades drawn in optimized mode (low)', opt.stats.bladesDrawn, '>', 10000);
  // Near and far levels of detail both used.
  bound('1,000,000 blades: instances at the nearest level of detail', opt.stats.lodInstances[0], '>', 0);
  bound('1,000,000 blades: instances at the third level of detail', opt.stats.lodInstances[2], '>', 0);
});

test('16,000,000 blades on a 400 m field render', async () => {
  const r = await runNative([...base, '--set', 'bladeCount=16000000', '--set', 'terrainSize=400'], { ...size, frames: 2 });
  assert.equal(r.code, 0, r.stderr);
  assert.equal(r.stats.bladeCount, 16000000);
  assert.equal(r.stats.terrainSize, 400);
  // The meadow's tiles within reach of the walker, whatever the square the density is counted on.
  bound('16,000,000 blades: tiles in reach (low)', r.stats.tiles, '>', 150);
  bound('16,000,000 blades: tiles in reach (high)', r.stats.tiles, '<', 400);
  bound('16,000,000 blades: blades drawn (low)', r.stats.bladesDrawn, '>', 10000);
  bound('16,000,000 blades: blades drawn (high)', r.stats.bladesDrawn, '<', 1000000);
});
