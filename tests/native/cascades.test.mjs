// Cascaded sun shadows, natively: near shadows are sharper than one map of about the same texel
// count, a slow walk does not make shadows swim more than the single stabilised map, and the debug
// view tints as many cascades as are set.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { runNative } from '../lib/native.mjs';
import { GOLDEN, CRISP_SHADOW, cameraArg, setArgs } from '../lib/scenes.mjs';
import { bound } from '../lib/bounds.mjs';

const luma = (img, i) => 0.2126 * img.data[i * 4] + 0.7152 * img.data[i * 4 + 1] + 0.0722 * img.data[i * 4 + 2];

// The shadow factor seen at each pixel, as the shaded over the unshaded picture (the ground's own
// texture cancels out); returned per pixel of the lower `y0..1` part of the frame.
function shadowFactor(on, off, y0) {
  const w = on.width, h = on.height, out = [];
  for (let y = Math.floor(h * y0); y < h; ++y)
    for (let x = 0; x < w; ++x) out.push(luma(on, y * w + x) / Math.max(luma(off, y * w + x), 1));
  return { w, rows: h - Math.floor(h * y0), v: out };
}
// Mean absolute gradient of the shadow factor: sharp shadow edges have steep gradients.
function meanGradient(f) {
  let s = 0, n = 0;
  for (let y = 0; y < f.rows - 1; ++y)
    for (let x = 0; x < f.w - 1; ++x) {
      const i = y * f.w + x;
      s += Math.abs(f.v[i + 1] - f.v[i]) + Math.abs(f.v[i + f.w] - f.v[i]);
      ++n;
    }
  return s / n;
}
const meanAbsDiff = (a, b) => a.v.reduce((s, v, i) => s + Math.abs(v - b.v[i]), 0) / a.v.length;

const size = { width: 480, height: 270, frames: 2 };
const base = (cam) => ['--camera', cameraArg(cam), '--time', '1', ...setArgs(CRISP_SHADOW.settings)];

test('near grass shadows are sharper with 4 cascades of 1024 than with one 2048 map', async () => {
  const args = base(CRISP_SHADOW.camera);
  const one = await runNative([...args, '--set', 'shadowCascades=1', '--set', 'shadowMapSize=2048'], size);
  const four = await runNative([...args, '--set', 'shadowCascades=4', '--set', 'shadowMapSize=1024'], size);
  const off = await runNative([...args, '--set', 'shadows=false'], size);
  assert.equal(one.code, 0, one.stderr);
  assert.equal(four.code, 0, four.stderr);
  const g1 = meanGradient(shadowFactor(one.image, off.image, 0.5));
  const g4 = meanGradient(shadowFactor(four.image, off.image, 0.5));
  // Blade shadows on the ground 2-4 m from the camera: the single map's 8 cm texels blur them
  // almost away, the first cascade's 2.5 cm texels keep them (measured: about 3x the gradient).
  bound('near shadow-factor gradient, 4 cascades against one map', g4, '>', g1 * 2,
    `${g4.toFixed(4)} with cascades vs ${g1.toFixed(4)} with one map`);
  // Cascaded blade shadows visible.
  bound('near shadow-factor gradient with 4 cascades', g4, '>', 0.01);
});

test('a slow walk does not make cascaded shadows swim', async () => {
  // Two poses 2 cm apart. Where shadows stay put on the ground, the shadow factor changes between
  // them only because the picture moves with the camera: about (its gradient) x (the pixels moved),
  // so the change over the gradient is the same for any sharpness. Swimming edges add to it. The
  // single map is stabilised; three finer cascades must not swim more than it does.
  const a = CRISP_SHADOW.camera, b = { ...a, x: a.x + 0.02 };
  const step = async (cascades, size2) => {
    const set = ['--set', `shadowCascades=${cascades}`, '--set', `shadowMapSize=${size2}`];
    const [onA, offA, onB, offB] = await Promise.all([
      runNative([...base(a), ...set], size), runNative([...base(a), ...set, '--set', 'shadows=false'], size),
      runNative([...base(b), ...set], size), runNative([...base(b), ...set, '--set', 'shadows=false'], size)]);
    const fa = shadowFactor(onA.image, offA.image, 0.5), fb = shadowFactor(onB.image, offB.image, 0.5);
    return meanAbsDiff(fa, fb) / meanGradient(fa);
  };
  const single = await step(1, 2048);
  const cascaded = await step(3, 2048);
  console.log(`shadow-factor change per unit gradient over a 2 cm step: single ${single.toFixed(3)}, cascaded ${cascaded.toFixed(3)}`);
  bound('shadow swim over a 2 cm step, 3 cascades against one map', cascaded, '<', single * 1.3,
    `cascaded ${cascaded.toFixed(3)} vs single ${single.toFixed(3)}`);
});

// The debug tints (lighting.frag), in order.
const TINTS = [[255, 38, 25], [25, 255, 38], [38, 76, 255], [255, 230, 13]];
function tintCounts(debug, plain) {
  const counts = [0, 0, 0, 0];
  const n = debug.width * debug.height;
  for (let i = 0; i < n; ++i) {
    // Untinted pixels (the sky, ground past the shadows' reach) are left out: a deep blue sky is
    // near the third cascade's tint.
    let moved = 0;
    for (let c = 0; c < 3; ++c) moved += Math.abs(debug.data[i * 4 + c] - plain.data[i * 4 + c]);
    if (moved < 12) continue;
    // debug = plain * 0.55 + tint * 0.45: recover the tint and find the nearest.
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

test('shadowDebug tints each cascade in its own colour', async () => {
  const args = ['--camera', cameraArg(GOLDEN.camera), '--time', String(GOLDEN.time), ...setArgs(GOLDEN.settings)];
  const small = { width: 320, height: 180, frames: 2 };
  for (const n of [1, 2, 3, 4]) {
    const plain = await runNative([...args, '--set', `shadowCascades=${n}`], small);
    const debug = await runNative([...args, '--set', `shadowCascades=${n}`, '--set', 'shadowDebug=true'], small);
    assert.equal(debug.code, 0, debug.stderr);
    const f = tintCounts(debug.image, plain.image);
    const shown = f.filter((x) => x > 0.01).length;
    bound(`${n} cascades: tints shown over 1 % of the frame`, shown, '==', n,
      `tint fractions ${f.map((x) => x.toFixed(3)).join(', ')}`);
    // The first cascade tints the nearest part of the frame (its bottom rows).
    bound(`${n} cascades: share of the frame tinted by the first cascade`, f[0], '>', 0.05);
  }
});
