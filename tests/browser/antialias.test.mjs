// Anti-aliasing, soft blade edges and the render scale, in the browser: on fixed frames (fixed
// camera, frozen clock) FXAA and TAA lower the high-frequency energy among far blades, TAA keeps
// sub-pixel camera moves from flickering and rejects stale history when blades move or the view
// jumps, dithered blade transparency gives partly covered tips, and renderScale changes the scene
// resolution but not the output size.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launchBrowser, startServer, openPage, capture } from '../lib/harness.mjs';
import { blendFraction, blockAverage, compare, laplacianEnergy, lumaStdDev, meanColor } from '../lib/pixels.mjs';
import { bound } from '../lib/bounds.mjs';
import { FAR_BLADES, GOLDEN, HILL_SHADOW, SKYLINE, query } from '../lib/scenes.mjs';

let browser, server, p;
before(async () => {
  browser = await launchBrowser();
  server = await startServer('/');
  p = await openPage(browser, `${server.url}?probe=false&time=${GOLDEN.time}&${query(GOLDEN.settings)}`,
    { width: GOLDEN.width, height: GOLDEN.height });
});
after(async () => {
  await p?.close();
  await browser?.close();
  await server?.close();
});

// TAA's history is an exponential average with weight 0.1 for the new frame: after 24 frames the
// first frame weighs 0.9^24 = 8 %, and the 8-frame jitter cycle has gone round three times.
const SETTLE = 24;

async function shot(settings, { camera = GOLDEN.camera, frames = SETTLE } = {}) {
  await p.page.evaluate(async ({ settings, camera, frames }) => {
    window.grass.set(settings);
    window.grass.camera(camera);
    await window.grass.frames(frames);
  }, { settings, camera, frames });
  return capture(p.page);
}

test('FXAA and TAA lower the high-frequency energy among far blades', async (t) => {
  const e = {};
  for (const aa of ['off', 'fxaa', 'taa']) e[aa] = laplacianEnergy(await shot({ antiAliasing: aa }), FAR_BLADES);
  const msg = `|Laplacian| off ${e.off.toFixed(1)}, fxaa ${e.fxaa.toFixed(1)}, taa ${e.taa.toFixed(1)}`;
  t.diagnostic(msg);
  // Measured here (llvmpipe, 320x180): off 58.9, fxaa 25.7 (0.44x), taa 14.9 (0.25x). Thresholds
  // with margin: fxaa below 0.7x, taa below 0.55x and below fxaa.
  bound('far blades |Laplacian|: fxaa, against off', e.fxaa, '<', e.off * 0.7, msg);
  bound('far blades |Laplacian|: taa, against off', e.taa, '<', e.off * 0.55, msg);
  bound('far blades |Laplacian|: taa, against fxaa', e.taa, '<', e.fxaa, msg);
  assert.deepEqual(p.messages, []);
});

// Mean absolute difference in the far band between two frames a sub-pixel turn apart (0.05 degrees,
// about 0.15 pixel at 320x180 with a 60-degree vertical field of view).
async function flicker(settings) {
  const a = await shot(settings);
  const b = await shot(settings, { camera: { ...GOLDEN.camera, yaw: GOLDEN.camera.yaw + 0.05 }, frames: 2 });
  const band = (img) => {
    const r0 = Math.floor(FAR_BLADES.y0 * img.height), r1 = Math.ceil(FAR_BLADES.y1 * img.height);
    return { width: img.width, height: r1 - r0, data: img.data.subarray(r0 * img.width * 4, r1 * img.width * 4) };
  };
  return compare(band(a), band(b)).meanAbs;
}

test('with TAA a sub-pixel camera move does not make far blades flicker', async (t) => {
  const off = await flicker({ antiAliasing: 'off' });
  const taa = await flicker({ antiAliasing: 'taa' });
  t.diagnostic(`frame-to-frame difference off ${off.toFixed(2)}, taa ${taa.toFixed(2)}`);
  // Measured: off 4.78, taa 2.22 (0.46x); threshold 0.6x.
  bound('sub-pixel move, far band difference: taa, against off', taa, '<', off * 0.6,
    `frame-to-frame difference off ${off.toFixed(2)}, taa ${taa.toFixed(2)}`);
});

// Mean absolute difference (0..255) between `a` and `b` over the pixels where `old` and `b` differ
// by more than 48 in some channel: the pixels that changed.
function changedDiff(a, b, old) {
  let sum = 0, n = 0;
  for (let i = 0; i < b.data.length; i += 4) {
    let m = 0;
    for (let c = 0; c < 3; ++c) m = Math.max(m, Math.abs(old.data[i + c] - b.data[i + c]));
    if (m <= 48) continue;
    for (let c = 0; c < 3; ++c) sum += Math.abs(a.data[i + c] - b.data[i + c]);
    n += 3;
  }
  return { mean: sum / Math.max(n, 1), pixels: n / 3 };
}

test('TAA rejects stale history when blades move in the wind and when the view jumps', async (t) => {
  // Wind: in a strong wind (10 m/s) settle at t = 1.5, then jump the clock to t = 2 (every blade
  // has swayed) and look two frames later, against TAA settled at t = 2, on the pixels that the
  // sway changed. Without rejection the history (weight 0.9 a frame) would keep 81 % of the old
  // picture there; the neighbourhood clamp pulls it to the new one.
  await p.page.evaluate(() => window.grass.freeze(1.5));
  const old = await shot({ antiAliasing: 'taa', windSpeed: 10 });
  await p.page.evaluate(() => window.grass.freeze(2));
  const fresh = await shot({ antiAliasing: 'taa' }, { frames: 2 });
  const settled = await shot({ antiAliasing: 'taa' });
  const dOld = changedDiff(old, settled, old), dFresh = changedDiff(fresh, settled, old);
  const msg = `on the ${dOld.pixels} pixels the wind changed, mean difference to the settled picture: ` +
    `before the change ${dOld.mean.toFixed(1)}, 2 frames after ${dFresh.mean.toFixed(1)}`;
  t.diagnostic(msg);
  // Measured: 1429 changed pixels, 44.2 before the change, 18.0 two frames after (0.41x; 0.81x
  // would be no rejection at all). Threshold 0.6x.
  bound('wind: pixels the sway changed', dOld.pixels, '>', 500, msg);
  bound('wind: difference to settled 2 frames after, against before the change', dFresh.mean, '<', dOld.mean * 0.6, msg);
  await p.page.evaluate(() => window.grass.set({ windSpeed: 3 }));

  // View jump: from the default view to a slope seen from elsewhere; whatever the history held is
  // off screen or rejected, so one frame later the picture is that of the new view.
  await p.page.evaluate(() => window.grass.freeze(1.5));
  await shot({ antiAliasing: 'taa' });
  const jumped = await shot({ antiAliasing: 'taa' }, { camera: HILL_SHADOW.camera, frames: 1 });
  const there = await shot({ antiAliasing: 'taa' }, { camera: HILL_SHADOW.camera });
  const away = await shot({ antiAliasing: 'taa' }, { camera: GOLDEN.camera });
  const dJump = compare(jumped, there).meanAbs, dAway = compare(away, there).meanAbs;
  t.diagnostic(`one frame after the jump: ${dJump.toFixed(2)} from the settled new view (the old view: ${dAway.toFixed(2)})`);
  // Measured: 5.13 one frame after the jump against 21.29 for the old view (0.24x); threshold 0.4x.
  bound('view jump: difference to the new view one frame after, against the old view', dJump, '<', dAway * 0.4,
    `one frame after the jump: ${dJump.toFixed(2)} from the new view, old view ${dAway.toFixed(2)}`);
  assert.deepEqual(p.messages, []);
});

// The skyline's pixels that are a 20..80 % mix of sky and blade colour, and its blade pixels.
function skylineBlend(img) {
  const sky = meanColor(img, SKYLINE.sky);
  let r = 0, g = 0, b = 0, n = 0;
  const { x0, y0, x1, y1 } = SKYLINE.region;
  for (let y = Math.floor(y0 * img.height); y < Math.ceil(y1 * img.height); ++y)
    for (let x = Math.floor(x0 * img.width); x < Math.ceil(x1 * img.width); ++x) {
      const i = (y * img.width + x) * 4;
      if (img.data[i + 1] - Math.max(img.data[i], img.data[i + 2]) > 25) {
        r += img.data[i]; g += img.data[i + 1]; b += img.data[i + 2]; ++n;
      }
    }
  const blade = { r: r / n, g: g / n, b: b / n };
  return { blend: blendFraction(img, sky, blade, SKYLINE.region, 16), blades: n,
    blocks: blendFraction(blockAverage(img, 2), sky, blade, SKYLINE.region, 16) };
}

test('dithered blade transparency leaves blade tips partly covered against the sky', async (t) => {
  const m = {};
  try {
    for (const aa of ['off', 'fxaa'])
      for (const on of [false, true])
        m[`${aa} ${on}`] = skylineBlend(await shot({ ...SKYLINE.settings, antiAliasing: aa, bladeTransparency: on },
          { camera: SKYLINE.camera, frames: 2 }));
    const pct = (v) => (v * 100).toFixed(2) + ' %';
    const msg = `FXAA: mixed pixels ${pct(m['fxaa false'].blend)} -> ${pct(m['fxaa true'].blend)}; ` +
      `no AA, 2x2 blocks: ${pct(m['off false'].blocks)} -> ${pct(m['off true'].blocks)}; ` +
      `blade pixels ${m['fxaa false'].blades} -> ${m['fxaa true'].blades}`;
    t.diagnostic(msg);
    // Measured in the report's field (SKYLINE), with the meadow's kinds (fine grass, seed stems),
    // under the atmosphere's clear sky: with FXAA 0.73 % -> 0.94 % mixed pixels (1.29x); without
    // AA, 2x2 blocks 1.84 % -> 2.19 % (1.19x); blade pixels 906 -> 909 (+0.3 %; the count of green-dominant pixels only stands in
    // for coverage: partly covered pixels cross its line either way). The effect is about one pixel
    // at each edge and tip, so it is modest; both pictures are deterministic (were the soft edges
    // lost, the two would be the same picture), so thresholds 1.05x and 1.03x, and blade pixels
    // within 8 %.
    bound('skyline, FXAA: mixed pixels with transparency, against without', m['fxaa true'].blend, '>', m['fxaa false'].blend * 1.05, msg);
    bound('skyline, no AA: mixed 2x2 blocks with transparency, against without', m['off true'].blocks, '>', m['off false'].blocks * 1.03, msg);
    // The soft edges are centred on the blade's outline: blades keep their coverage.
    bound('skyline, FXAA: blade pixels with transparency, relative change', Math.abs(m['fxaa true'].blades / m['fxaa false'].blades - 1), '<', 0.08, msg);
  } finally {
    await p.page.evaluate(() => window.grass.set({ bladeTransparency: true, antiAliasing: 'fxaa', reference: false,
      clumping: 0.7, colorVariation: 0.7, flowers: 0.4, cloudCover: 0.35 }));
  }
});

test('renderScale renders at a lower resolution into a window-sized picture, and clamps bad values', async (t) => {
  const full = await shot({ antiAliasing: 'fxaa', renderScale: 1 }, { frames: 3 });
  const fullStats = await p.page.evaluate(() => window.grass.stats());
  const half = await shot({ renderScale: 0.5 }, { frames: 3 });
  const halfStats = await p.page.evaluate(() => window.grass.stats());
  assert.equal(half.width, GOLDEN.width);
  assert.equal(half.height, GOLDEN.height);
  assert.deepEqual([halfStats.width, halfStats.height, halfStats.sceneWidth, halfStats.sceneHeight], [320, 180, 160, 90]);
  assert.deepEqual([fullStats.sceneWidth, fullStats.sceneHeight], [320, 180]);
  bound('half resolution: luma standard deviation (not blank)', lumaStdDev(half), '>', 10);
  // At low frequencies (8x8 block means) the pictures agree.
  const d = compare(blockAverage(full, 8), blockAverage(half, 8));
  t.diagnostic(`8x8 block means differ by ${d.meanAbs.toFixed(2)}; full-resolution pixels by ${compare(full, half).meanAbs.toFixed(2)}`);
  // Measured: 2.81 for 8x8 block means (7.22 per pixel); threshold 6.
  bound('half against full resolution: 8x8 block means difference', d.meanAbs, '<', 6);

  const before = p.messages.length;
  const applied = await p.page.evaluate(() => window.grass.set({ renderScale: 9, antiAliasing: 'msaa' }));
  assert.equal(applied.renderScale, 2);
  assert.equal(applied.antiAliasing, 'fxaa');
  const warnings = p.messages.slice(before);
  bound('renderScale 9 and msaa: warnings', warnings.length, '==', 2, warnings.join('\n'));
  assert.match(warnings.join('\n'), /renderScale.*clamped to 2/);
  assert.match(warnings.join('\n'), /antiAliasing.*msaa/);
  p.messages.length = before;
  await p.page.evaluate(() => window.grass.set({ renderScale: 1 }));
});
test('URL parameters set the image settings', async () => {
  const q = await openPage(browser, `${server.url}?probe=false&ui=false&antiAliasing=taa&bladeTransparency=false&renderScale=0.75`,
    { width: 320, height: 180 });
  try {
    const s = await q.page.evaluate(() => window.grass.settings());
    assert.equal(s.antiAliasing, 'taa');
    assert.equal(s.bladeTransparency, false);
    assert.equal(s.renderScale, 0.75);
    const st = await q.page.evaluate(() => window.grass.stats());
    assert.deepEqual([st.width, st.sceneWidth, st.sceneHeight], [320, 240, 135]);
    assert.deepEqual(q.messages, []);
  } finally {
    await q.close();
  }
});
