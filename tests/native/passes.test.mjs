// The fixed full-screen passes on the desktop: the new path (lighting only on geometry and the sky
// apart, FXAA straight into the window, the panel from its cache) draws the picture of the old one
// (--set legacyPasses=true), and the folded panel is drawn once, then only composited.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { runNative } from '../lib/native.mjs';
import { compare, lumaStdDev } from '../lib/pixels.mjs';
import { GOLDEN, cameraArg, setArgs } from '../lib/scenes.mjs';

const base = ['--camera', cameraArg(GOLDEN.camera), '--time', String(GOLDEN.time), ...setArgs(GOLDEN.settings)];
const size = { width: GOLDEN.width, height: GOLDEN.height };

async function pair(settings, opts = size) {
  const [legacy, now] = await Promise.all([true, false].map((legacyPasses) =>
    runNative([...base, ...setArgs({ ...settings, legacyPasses })], opts)));
  for (const r of [legacy, now]) assert.equal(r.code, 0, r.stderr);
  return { legacy, now };
}

test('the new passes draw the picture of the legacy passes', async (t) => {
  for (const c of [{ antiAliasing: 'fxaa' }, { antiAliasing: 'fxaa', renderScale: 0.5 }, { antiAliasing: 'off', lightType: 'point' }]) {
    const { legacy, now } = await pair(c);
    const d = compare(legacy.image, now.image, 8);
    t.diagnostic(`${JSON.stringify(c)}: mean |diff| ${d.meanAbs.toFixed(3)}, over 8: ${(d.fractionOver * 100).toFixed(2)} %`);
    assert.ok(lumaStdDev(now.image) > 10, 'not blank');
    // The same G-buffer, shaded with 4 shadow taps instead of 9 and searched by FXAA over 6 rounds
    // instead of 10: soft shadow edges and a few long edges move by a level or two (measured with
    // FXAA at scale 1: 0.21 mean, 0.63 % of the pixels over 8). A pass left out or drawn wrong
    // changes whole regions.
    assert.ok(d.meanAbs < 0.6, `${JSON.stringify(c)}: mean |diff| ${d.meanAbs}`);
    assert.ok(d.fractionOver < 0.02, `${JSON.stringify(c)}: ${d.fractionOver}`);
  }
});

test('the cached panel looks like the panel drawn every frame', async (t) => {
  // 640x400: the panel is open. Its readout's figures differ between any two runs; the rest must
  // match to the rounding of compositing a premultiplied texture.
  // Contact shadows off: legacyPasses marches them even with no blades drawn, the new path does not,
  // and the ground's picture would differ where the panel does not.
  const { legacy, now } = await pair({ ui: true, bladeCount: 0, contactShadows: false }, { width: 640, height: 400, frames: 3 });
  const d = compare(legacy.image, now.image, 24);
  t.diagnostic(`mean |diff| ${d.meanAbs.toFixed(3)}, over 24: ${(d.fractionOver * 100).toFixed(2)} %`);
  assert.ok(d.meanAbs < 2.5, `mean |diff| ${d.meanAbs}`);  // measured 0.36 to 1.2: the readout
  assert.ok(d.fractionOver < 0.02, `${d.fractionOver}`);
  assert.ok(now.stats.uiRedraws >= 1);
  assert.equal(legacy.stats.uiRedraws, 0, 'legacyPasses draws the panel straight into the window');
});

test('a folded panel is drawn once, then only composited', async () => {
  // 320x180 folds the panel to its title bar: nothing in it changes from frame to frame.
  const r = await runNative([...base, ...setArgs({ ui: true })], { ...size, frames: 8 });
  assert.equal(r.code, 0, r.stderr);
  assert.ok(r.stats.uiRedraws >= 1 && r.stats.uiRedraws <= 2, `uiRedraws ${r.stats.uiRedraws} over 8 frames`);
});
