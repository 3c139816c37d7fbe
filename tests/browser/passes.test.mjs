// The fixed full-screen passes (render/Renderer.h): lighting only where there is geometry with the
// sky drawn apart, FXAA straight into the window at render scale 1, the settings panel from its
// cache and the terrain's shadow map kept across frames draw the same picture as the old passes
// (legacyPasses=true), and the cache really skips the panel's redraw while the panel stays the same.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, openPage, capture } from '../lib/harness.mjs';
import { compare, lumaStdDev } from '../lib/pixels.mjs';
import { bound } from '../lib/bounds.mjs';
import { GOLDEN, query } from '../lib/scenes.mjs';

const env = useBrowser();

const open = (settings, size = GOLDEN) =>
  openPage(env.browser, `${env.server.url}?time=${GOLDEN.time}&${query({ ...GOLDEN.settings, ...settings })}`,
    { width: size.width, height: size.height });

// `phase`: start on a frame whose index is a multiple of it (TAA's jitter follows the frame index and
// cycles every 8 frames; a changed setting restarts its history, so two runs from the same phase
// see the same sub-pixel offsets).
async function shot(p, settings, { frames = 3, ui = false, phase = 1 } = {}) {
  await p.page.evaluate(async ({ settings, camera, frames, phase }) => {
    while (window.grass.stats().frame % phase !== 0) await window.grass.frames(1);
    window.grass.set(settings);
    window.grass.camera(camera);
    await window.grass.frames(frames);
  }, { settings, camera: GOLDEN.camera, frames, phase });
  return capture(p.page, { ui });
}

test('the new passes draw the picture of the legacy passes (no panel)', async (t) => {
  const p = await open({});
  try {
    // fxaa at scale 1 (FXAA into the window), off, fxaa at 0.5 (FXAA, then the present), the point
    // light (its own sky variant); taa accumulates over its jitter cycle.
    const cases = [{ antiAliasing: 'fxaa' }, { antiAliasing: 'fxaa', renderScale: 0.5 },
      { antiAliasing: 'off', lightType: 'point' }, { antiAliasing: 'taa' },
      // Last (settings carry over): no blades under a low sun, where the lighting samples the kept
      // terrain shadow map itself and the hills' shadows come from it.
      { antiAliasing: 'fxaa', bladeCount: 0, contactShadows: false, lightPitch: 7, lightYaw: 150 }];
    for (const c of cases) {
      // The case's settings, for the bounds' labels: `antiAliasing=fxaa renderScale=0.5`.
      const name = Object.entries(c).map(([k, v]) => `${k}=${v}`).join(' ');
      const taa = c.antiAliasing === 'taa';
      const o = taa ? { frames: 12, phase: 8 } : { frames: 2 };
      const settings = { renderScale: 1, lightType: 'sun', ...c };
      const legacy = await shot(p, { ...settings, legacyPasses: true }, o);
      const now = await shot(p, { ...settings, legacyPasses: false }, o);
      const d = compare(legacy, now, 8);
      t.diagnostic(`${JSON.stringify(c)}: mean |diff| ${d.meanAbs.toFixed(3)}, over 8: ${(d.fractionOver * 100).toFixed(2)} %`);
      bound(`${name}: luma standard deviation (not blank)`, lumaStdDev(now), '>', 10);
      if (taa) {
        // TAA's accumulation is not bit-for-bit repeatable here between two runs of the same path
        // (measured: about 2 mean |diff|), so the legacy picture must be as close as a second run.
        const again = compare(now, await shot(p, { ...settings, legacyPasses: false }, o), 8);
        t.diagnostic(`taa, the new path twice: mean |diff| ${again.meanAbs.toFixed(3)}`);
        bound(`${name}: mean difference from legacy, against two runs of the new path`, d.meanAbs, '<', again.meanAbs * 1.5 + 0.2,
          `${again.meanAbs} between two runs`);
        continue;
      }
      // The same G-buffer, shaded with 4 shadow taps instead of 9 and searched by FXAA over 6 rounds
      // instead of 10: soft shadow edges and a few long edges move by a level or two (measured with
      // FXAA at scale 1: 0.21 mean, 0.63 % of the pixels over 8). A pass left out or drawn wrong
      // changes whole regions.
      bound(`${name}: mean difference from legacy`, d.meanAbs, '<', 0.6);
      bound(`${name}: share of pixels over 8 from legacy`, d.fractionOver, '<', 0.02);
    }
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});

test('the cached panel looks like the panel drawn every frame, and is redrawn only when it changes', async (t) => {
  // 640x400: the panel starts open (smaller windows fold it). No blades: quick frames.
  const size = { width: 640, height: 400 };
  // Contact shadows off: legacyPasses marches them even with no blades drawn, the new path does not,
  // and the ground's picture would differ where the panel does not.
  const p = await open({ ui: true, bladeCount: 0, contactShadows: false }, size);
  try {
    const scene = await shot(p, { legacyPasses: false });
    const legacy = await shot(p, { legacyPasses: true }, { ui: true });
    const now = await shot(p, { legacyPasses: false }, { ui: true });
    const panel = compare(scene, now, 24);
    const d = compare(legacy, now, 24);
    t.diagnostic(`panel against the scene: ${(panel.fractionOver * 100).toFixed(1)} % of the pixels; ` +
      `cached against legacy: mean |diff| ${d.meanAbs.toFixed(3)}, ${(d.fractionOver * 100).toFixed(2)} % over 24`);
    bound('panel: share of pixels over 24 from the scene alone', panel.fractionOver, '>', 0.15);
    // The readout's figures (frame time, its graph, GPU times) differ between any two frames; the
    // rest of the panel must match to the 8-bit rounding of compositing a premultiplied texture.
    bound('cached panel: mean difference from legacy', d.meanAbs, '<', 2.5);  // measured 0.36 to 1.2: the readout
    bound('cached panel: share of pixels over 24 from legacy', d.fractionOver, '<', 0.02);

    // Redraws: the readout refreshes twice a second but at most every 8th frame, so over 8 frames
    // the panel is redrawn at most once per half second elapsed (plus one), and at most twice.
    const r = await p.page.evaluate(async () => {
      const g = window.grass;
      await g.frames(2);
      const r0 = g.stats().uiRedraws, t0 = performance.now();
      await g.frames(8);
      const r1 = g.stats().uiRedraws, t1 = performance.now();
      // A setting whose slider is in view at the top of the open panel (one scrolled out of view,
      // as the sun's pitch now is at this size, draws nothing new).
      g.set({ timeOfDay: 12 });
      await g.frames(1);
      return { during: r1 - r0, ms: t1 - t0, afterChange: g.stats().uiRedraws - r1 };
    });
    t.diagnostic(`${r.during} redraws over 8 frames in ${r.ms.toFixed(0)} ms; ${r.afterChange} after a setting changed`);
    bound('open panel: redraws over 8 frames', r.during, '<=', Math.min(Math.ceil(r.ms / 500) + 1, 2), JSON.stringify(r));
    bound('open panel: redraws after a setting changed', r.afterChange, '>=', 1);
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});

test('a folded panel is drawn once and then only composited', async () => {
  // 320x180 folds the panel to its title bar: no readout, nothing changes from frame to frame.
  const p = await open({ ui: true });
  try {
    const r = await p.page.evaluate(async () => {
      const g = window.grass;
      await g.frames(3);
      const r0 = g.stats().uiRedraws;
      await g.frames(8);
      const r1 = g.stats().uiRedraws;
      g.set({ legacyPasses: true });
      await g.frames(2);
      return { first: r0, during: r1 - r0, legacy: g.stats().uiRedraws - r1 };
    });
    bound('folded panel: redraws before the 8 frames', r.first, '>=', 1, JSON.stringify(r));
    bound('folded panel: redraws over 8 frames', r.during, '==', 0, JSON.stringify(r));
    bound('folded panel: redraws in 2 frames of legacyPasses', r.legacy, '==', 0, 'legacyPasses draws the panel straight into the window');
    const img = await capture(p.page, { ui: true });
    bound('folded panel: luma standard deviation (not blank)', lumaStdDev(img), '>', 10);
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});
