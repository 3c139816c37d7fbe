// The fixed full-screen passes on the desktop: the new path (lighting only on geometry and the sky
// apart, FXAA straight into the window, the panel from its cache, the terrain's shadow map kept
// across frames) draws the picture of the old one (--set legacyPasses=true), the folded panel is
// drawn once, then only composited, and the kept terrain map is drawn again only when it must be.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { runNative } from '../lib/native.mjs';
import { compare, lumaStdDev } from '../lib/pixels.mjs';
import { GOLDEN, cameraArg, setArgs } from '../lib/scenes.mjs';
import { bound } from '../lib/bounds.mjs';

const base = ['--camera', cameraArg(GOLDEN.camera), '--time', String(GOLDEN.time), ...setArgs(GOLDEN.settings)];
const size = { width: GOLDEN.width, height: GOLDEN.height };

async function pair(settings, opts = size) {
  const [legacy, now] = await Promise.all([true, false].map((legacyPasses) =>
    runNative([...base, ...setArgs({ ...settings, legacyPasses })], opts)));
  for (const r of [legacy, now]) assert.equal(r.code, 0, r.stderr);
  return { legacy, now };
}

test('the new passes draw the picture of the legacy passes', async (t) => {
  // With no blades the sun's map is the kept terrain map itself (contact shadows off: legacyPasses
  // marches them even then, see below), and the ground is drawn without the meadow's terms
  // (terrain.frag's TERRAIN_BARE); at 1,000,000 blades on 100 m (a full meadow tint) the ground past
  // the blades is drawn with only them (TERRAIN_MEADOW). legacyPasses draws all of the ground with
  // the one full program.
  for (const c of [{ antiAliasing: 'fxaa' }, { antiAliasing: 'fxaa', renderScale: 0.5 }, { antiAliasing: 'off', lightType: 'point' },
    { antiAliasing: 'fxaa', bladeCount: 0, contactShadows: false, lightPitch: 7, lightYaw: 150 },
    { antiAliasing: 'fxaa', bladeCount: 1000000 }]) {
    const { legacy, now } = await pair(c);
    const d = compare(legacy.image, now.image, 8);
    t.diagnostic(`${JSON.stringify(c)}: mean |diff| ${d.meanAbs.toFixed(3)}, over 8: ${(d.fractionOver * 100).toFixed(2)} %`);
    const k = JSON.stringify(c);
    bound(`${k}: luma standard deviation (not blank)`, lumaStdDev(now.image), '>', 10);
    // The same G-buffer, shaded with 4 shadow taps instead of 9 and searched by FXAA over 6 rounds
    // instead of 10: soft shadow edges and a few long edges move by a level or two. Measured with
    // FXAA at scale 1: 0.52 mean and 1.34 % of the pixels over 8, and 0.64 and 2.13 % at 1,000,000
    // blades, since the lighting reads the depth at full precision (every sampler highp; before,
    // when the shadows and the haze past about 100 m were looked up at the wrong place alike in
    // both, 0.21 and 0.63 %). A pass left out or drawn wrong changes whole regions (tens of levels).
    bound(`${k}: new against legacy passes, mean difference`, d.meanAbs, '<', 1.0);
    bound(`${k}: new against legacy passes, share of pixels over 8`, d.fractionOver, '<', 0.04);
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
  bound('open panel, cached against drawn every frame: mean difference', d.meanAbs, '<', 2.5);  // measured 0.36 to 1.2: the readout
  bound('open panel, cached against drawn every frame: share of pixels over 24', d.fractionOver, '<', 0.02);
  bound('open panel: panel redraws into its cache', now.stats.uiRedraws, '>=', 1);
  // legacyPasses draws the panel straight into the window.
  bound('open panel: panel redraws into its cache with legacyPasses', legacy.stats.uiRedraws, '==', 0);
});

test('a folded panel is drawn once, then only composited', async () => {
  // 320x180 folds the panel to its title bar: nothing in it changes from frame to frame.
  const r = await runNative([...base, ...setArgs({ ui: true })], { ...size, frames: 8 });
  assert.equal(r.code, 0, r.stderr);
  bound('folded panel: panel redraws over 8 frames (low)', r.stats.uiRedraws, '>=', 1);
  bound('folded panel: panel redraws over 8 frames (high)', r.stats.uiRedraws, '<=', 2);
});

test('the terrain shadow map is kept while the walker and the sun stay, and drawn again when the sun moves', async () => {
  const still = await runNative([...base, ...setArgs({ shadows: true })], { ...size, frames: 8 });
  assert.equal(still.code, 0, still.stderr);
  // Drawn once for 8 frames at one place.
  bound('standing: terrain shadow renders over 8 frames', still.stats.shadowTerrainRenders, '==', 1);
  // The sun moving changes the light's matrix: the kept map is stale.
  const sun = await runNative([...base, ...setArgs({ shadows: true }), '--change-at', '5', 'lightPitch=20'], { ...size, frames: 8 });
  assert.equal(sun.code, 0, sun.stderr);
  // Drawn again after the sun moved.
  bound('sun moved: terrain shadow renders over 8 frames', sun.stats.shadowTerrainRenders, '==', 2);
  // Walking the benchmark's circle for 40 frames (1 m): at most a step or two of the 9 m grid.
  const walk = await runNative([...base, ...setArgs({ shadows: true }), '--camera-path'], { ...size, frames: 40 });
  assert.equal(walk.code, 0, walk.stderr);
  bound('walking: terrain shadow renders over 40 frames (low)', walk.stats.shadowTerrainRenders, '>=', 1);
  bound('walking: terrain shadow renders over 40 frames (high)', walk.stats.shadowTerrainRenders, '<=', 3);
  const legacy = await runNative([...base, ...setArgs({ shadows: true, legacyPasses: true })], { ...size, frames: 8 });
  assert.equal(legacy.code, 0, legacy.stderr);
  // legacyPasses draws the terrain into the sun map every frame.
  bound('legacyPasses: terrain shadow renders into a kept map', legacy.stats.shadowTerrainRenders, '==', 0);
});
