// Anti-aliasing and the render scale on the desktop: the image settings through --set, their
// clamping and warnings, and the drop in high-frequency energy among far blades.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { runNative } from '../lib/native.mjs';
import { laplacianEnergy, lumaStdDev } from '../lib/pixels.mjs';
import { FAR_BLADES, GOLDEN, cameraArg, setArgs } from '../lib/scenes.mjs';
import { bound } from '../lib/bounds.mjs';

const base = ['--camera', cameraArg(GOLDEN.camera), '--time', String(GOLDEN.time), ...setArgs(GOLDEN.settings)];
const size = { width: GOLDEN.width, height: GOLDEN.height };
const warnings = (stderr) => stderr.split('\n').filter((l) => l.startsWith('[settings]'));

test('--set takes the image settings; renderScale changes the scene size, not the picture size', async () => {
  const r = await runNative([...base, ...setArgs({ antiAliasing: 'taa', bladeTransparency: false, renderScale: 0.5 })], size);
  assert.equal(r.code, 0, r.stderr);
  assert.deepEqual(warnings(r.stderr), []);
  assert.deepEqual([r.image.width, r.image.height], [320, 180]);
  assert.deepEqual([r.stats.width, r.stats.height, r.stats.sceneWidth, r.stats.sceneHeight], [320, 180, 160, 90]);
  bound('TAA at render scale 0.5, luma standard deviation (not blank)', lumaStdDev(r.image), '>', 10);
  if (r.stats.gpuMs) assert.ok('post' in r.stats.gpuMs, 'the post pass has a GPU timer');
});

test('bad image settings warn once each and are clamped or ignored', async () => {
  const r = await runNative([...base, ...setArgs({ renderScale: 7, antiAliasing: 'msaa', bladeTransparency: 'half' })], { ...size, frames: 1 });
  assert.equal(r.code, 0, r.stderr);
  const w = warnings(r.stderr);
  assert.equal(w.length, 3, w.join('\n'));
  assert.match(w.join('\n'), /renderScale.*clamped to 2/);
  assert.match(w.join('\n'), /antiAliasing.*ignored 'msaa'/);
  assert.match(w.join('\n'), /bladeTransparency.*ignored 'half'/);
  assert.deepEqual([r.stats.sceneWidth, r.stats.sceneHeight, r.image.width], [640, 360, 320]);
});

test('FXAA and TAA lower the high-frequency energy among far blades', async (t) => {
  const e = {};
  for (const aa of ['off', 'fxaa', 'taa']) {
    // TAA accumulates: 24 frames weigh the first at 0.9^24 = 8 %.
    const r = await runNative([...base, '--set', `antiAliasing=${aa}`], { ...size, frames: aa === 'taa' ? 24 : 2 });
    assert.equal(r.code, 0, r.stderr);
    e[aa] = laplacianEnergy(r.image, FAR_BLADES);
  }
  const msg = `|Laplacian| off ${e.off.toFixed(1)}, fxaa ${e.fxaa.toFixed(1)}, taa ${e.taa.toFixed(1)}`;
  t.diagnostic(msg);
  // Measured (llvmpipe, 320x180): off 58.9, fxaa 25.7 (0.44x), taa 14.6 (0.25x); thresholds 0.7x and 0.55x.
  bound('far blades, |Laplacian| with FXAA against off', e.fxaa, '<', e.off * 0.7, msg);
  bound('far blades, |Laplacian| with TAA against off', e.taa, '<', e.off * 0.55, msg);
});
