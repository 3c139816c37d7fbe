// The meadow's look, each feature told apart from its absence on pixels: clumping varies colour at
// the clump scale, patches at the 10 m scale, flowers bring hues no grass has, back-lit blades
// glow, the blades' shadows show in the near grass at the default view, and no highlight blows out.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launchBrowser, startServer, openPage, capture } from '../lib/harness.mjs';
import { compare } from '../lib/pixels.mjs';
import { bound } from '../lib/bounds.mjs';
import { GOLDEN, query } from '../lib/scenes.mjs';

let browser, server, p;
before(async () => {
  browser = await launchBrowser();
  server = await startServer('/');
  // No wind: every difference below comes from the setting changed, not from the blades moving.
  const url = `${server.url}?probe=false&time=${GOLDEN.time}&${query({ ...GOLDEN.settings, windSpeed: 0 })}`;
  p = await openPage(browser, url, { width: GOLDEN.width, height: GOLDEN.height });
});
after(async () => {
  await p?.close();
  await browser?.close();
  await server?.close();
});

// The defaults of everything a test here changes (the sun too: the back-lit test moves it).
const DEFAULTS = { clumping: 0.7, flowers: 0.4, colorVariation: 0.7, contactShadows: true, shadows: true, lightPitch: 32, lightYaw: -35 };
const DOWN = { ...GOLDEN.camera, pitch: -40 };  // the near meadow from above

async function shot(settings, camera = GOLDEN.camera) {
  await p.page.evaluate(async ({ settings, camera }) => {
    window.grass.set(settings);
    window.grass.camera(camera);
    await window.grass.frames(3);
  }, { settings: { ...DEFAULTS, ...settings }, camera });
  return capture(p.page);
}

// The standard deviation of block means of `f(r, g, b)` over blocks of bw x bh pixels in a region;
// with `only`, over the pixels it accepts (blocks with fewer than a third of them are left out).
function blockSpread(img, { x0, y0, x1, y1 }, bw, bh, f, only = () => true) {
  const means = [];
  for (let by = Math.floor(y0 * img.height); by + bh <= Math.ceil(y1 * img.height); by += bh)
    for (let bx = Math.floor(x0 * img.width); bx + bw <= Math.ceil(x1 * img.width); bx += bw) {
      let s = 0, n = 0;
      for (let y = by; y < by + bh; ++y)
        for (let x = bx; x < bx + bw; ++x) {
          const i = (y * img.width + x) * 4;
          if (!only(img.data[i], img.data[i + 1], img.data[i + 2])) continue;
          s += f(img.data[i], img.data[i + 1], img.data[i + 2]);
          ++n;
        }
      if (n * 3 >= bw * bh) means.push(s / n);
    }
  const m = means.reduce((a, b) => a + b, 0) / means.length;
  return Math.sqrt(means.reduce((a, b) => a + (b - m) ** 2, 0) / means.length);
}
const luma = (r, g, b) => 0.2126 * r + 0.7152 * g + 0.0722 * b;
const hue = (r, g) => r - g;  // yellow-to-green: dry grass, straw and flowers push it up
const blade = (r, g, b) => g > r + 4 && g > b + 4;  // a grass pixel, not the floor

function count(img, region, pred) {
  let n = 0, all = 0;
  for (let y = Math.floor(region.y0 * img.height); y < Math.ceil(region.y1 * img.height); ++y)
    for (let x = Math.floor(region.x0 * img.width); x < Math.ceil(region.x1 * img.width); ++x) {
      const i = (y * img.width + x) * 4;
      if (pred(img.data[i], img.data[i + 1], img.data[i + 2])) ++n;
      ++all;
    }
  return { n, fraction: n / all };
}

const NEAR = { x0: 0, y0: 0.55, x1: 1, y1: 1 };

test('clumping gathers blades in tufts: more variance at the clump scale', async (t) => {
  // Looking down, a 1 m clump spans about 10 to 20 pixels here. Blades gathered in tufts leave
  // floor between them: the share of blade pixels in 24 x 24 pixel blocks (one or two clumps) varies
  // more from block to block (0.14 -> 0.21 measured), where evenly spread blades cover every block
  // alike.
  const region = { x0: 0, y0: 0.3, x1: 1, y1: 1 };
  const covered = (r, g, b) => (blade(r, g, b) ? 1 : 0);
  const off = blockSpread(await shot({ clumping: 0 }, DOWN), region, 24, 24, covered);
  const on = blockSpread(await shot({ clumping: 1 }, DOWN), region, 24, 24, covered);
  t.diagnostic(`spread of the blade share of 24 px blocks: clumping 0 ${off.toFixed(3)}, 1 ${on.toFixed(3)}`);
  bound('spread of the blade share of 24 px blocks: clumping 1, against 0', on, '>', off * 1.2, `clumping 0 ${off.toFixed(3)}`);
});

test('patches of drier and lusher grass: more colour variance at the 10 m scale', async (t) => {
  // Ten looks down at the near meadow, 15 m apart (about a patch apart): the spread of their mean
  // hue is what the patches add over the terrain's own shading.
  const spread = async (colorVariation) => {
    const hues = [];
    for (let k = 0; k < 10; ++k) {
      const img = await shot({ colorVariation }, { x: -8 + 13 * k, y: 0, z: 22 + 7 * k, yaw: 20, pitch: -40 });
      let s = 0, n = 0;
      for (let y = Math.floor(0.3 * img.height); y < img.height; ++y)
        for (let x = 0; x < img.width; ++x, ++n) s += hue(img.data[(y * img.width + x) * 4], img.data[(y * img.width + x) * 4 + 1]);
      hues.push(s / n);
    }
    const m = hues.reduce((a, b) => a + b, 0) / hues.length;
    return { sd: Math.sqrt(hues.reduce((a, b) => a + (b - m) ** 2, 0) / hues.length), hues };
  };
  const off = await spread(0);
  const on = await spread(1);
  t.diagnostic(`mean (red - green) per view: colorVariation 0 ${off.hues.map((h) => h.toFixed(1)).join(' ')} (spread ${off.sd.toFixed(2)}); ` +
    `1 ${on.hues.map((h) => h.toFixed(1)).join(' ')} (spread ${on.sd.toFixed(2)})`);
  bound('spread of the mean hue per view: colorVariation 1, against 0', on.sd, '>', off.sd * 1.8,
    `colorVariation 0 spread ${off.sd.toFixed(2)}`);
});

test('wildflowers add hues no grass has', async (t) => {
  // Grass and soil are never bluer than green, nor much redder than green and bright.
  const flower = (r, g, b) => b > g + 12 || (r > g + 35 && r > 120);
  const none = count(await shot({ flowers: 0 }, DOWN), NEAR, flower);
  const some = count(await shot({ flowers: 1 }, DOWN), NEAR, flower);
  t.diagnostic(`flower-coloured pixels: flowers 0 ${none.n}, 1 ${some.n}`);
  bound('flower-coloured pixels with flowers 1', some.n, '>=', 30);
  bound('flower-coloured pixels with flowers 1, against flowers 0', some.n, '>', 5 * none.n + 10, `flowers 0: ${none.n} px`);
});

test('back-lit blades glow: the sun behind the blades keeps them bright', async (t) => {
  // A low sun straight ahead of the camera (behind the blades) and straight behind it (in front).
  const grassPx = (img) => {
    let s = 0, n = 0;
    for (let y = Math.floor(0.55 * img.height); y < img.height; ++y)
      for (let x = 0; x < img.width; ++x) {
        const i = (y * img.width + x) * 4;
        const [r, g, b] = [img.data[i], img.data[i + 1], img.data[i + 2]];
        if (g - Math.max(r, b) > 20) { s += luma(r, g, b); ++n; }
      }
    return { mean: s / Math.max(n, 1), n };
  };
  const yaw = GOLDEN.camera.yaw;  // the camera looks along this yaw; the sun comes from lightYaw
  const back = grassPx(await shot({ lightPitch: 12, lightYaw: yaw }));
  const front = grassPx(await shot({ lightPitch: 12, lightYaw: yaw > 0 ? yaw - 180 : yaw + 180 }));
  t.diagnostic(`grass luma: back-lit ${back.mean.toFixed(1)} (${back.n} px), front-lit ${front.mean.toFixed(1)} (${front.n} px)`);
  // Seen from their shaded side, opaque blades keep only the sky's light: with the transmitted term
  // removed from lighting.frag, back-lit measured 0.93x front-lit here (51.9 vs 55.8, at an earlier
  // tuning of the look that gave 1.18x with it); with it, now 1.26x (79.3 vs 63.1).
  bound('grass pixels in view, back-lit', back.n, '>', 500);
  bound('grass pixels in view, front-lit', front.n, '>', 500);
  bound('grass luma back-lit, against front-lit', back.mean, '>', 1.08 * front.mean, `front-lit ${front.mean.toFixed(1)}`);
});

test('the blades\' shadows show in the near grass at the default view', async (t) => {
  const on = await shot({ shadows: true });
  const off = await shot({ shadows: false });
  const crop = (img) => {
    const r0 = Math.floor(NEAR.y0 * img.height);
    return { width: img.width, height: img.height - r0, data: img.data.subarray(r0 * img.width * 4) };
  };
  const d = compare(crop(on), crop(off)).meanAbs;
  t.diagnostic(`near grass, shadows on vs off: mean difference ${d.toFixed(2)} of 255`);
  bound('near grass, shadows on against off: mean difference', d, '>=', 3);
});

test('contact shadows darken the near grass the shadow map is too coarse for', async (t) => {
  const crop = (img) => {
    const r0 = Math.floor(NEAR.y0 * img.height);
    return { width: img.width, height: img.height - r0, data: img.data.subarray(r0 * img.width * 4) };
  };
  const on = crop(await shot({ contactShadows: true }));
  const off = crop(await shot({ contactShadows: false }));
  const mean = (img) => { let s = 0; for (let i = 0; i < img.data.length; i += 4) s += luma(img.data[i], img.data[i + 1], img.data[i + 2]); return s / (img.data.length / 4); };
  const d = compare(on, off).meanAbs;
  t.diagnostic(`near grass, contactShadows on vs off: mean difference ${d.toFixed(2)} of 255, luma ${mean(off).toFixed(1)} -> ${mean(on).toFixed(1)}`);
  bound('near grass, contactShadows on against off: mean difference', d, '>=', 1.5);
  bound('near grass luma, contactShadows on against off', mean(on), '<', mean(off) - 1, `off ${mean(off).toFixed(1)}`);
});

test('no highlight blows out: at most 0.2 % near-white pixels in the near grass', async (t) => {
  const img = await shot({});
  const white = count(img, NEAR, (r, g, b) => Math.min(r, g, b) >= 215);
  t.diagnostic(`near-white: ${(white.fraction * 100).toFixed(3)} % (${white.n} px)`);
  bound('near grass: share of near-white pixels', white.fraction, '<=', 0.002, `${white.n} px`);
  assert.deepEqual(p.messages, []);
});

// The meadow's floor (terrain.frag): between few blades the ground reads as grass, not bare soil.
// At noon, the share of grass-green pixels in the lower third at 100,000 and 250,000 blades on the
// 100 m field, against 1,000,000 (before the floor: 0.095 and 0.191 against 0.436 in an element of
// 640 x 360 at its default view, which reads as tufts on brown soil), and no green where the
// meadow is cleared.
test('a dense look at any count: the near floor between few blades is green, as between many', async (t) => {
  const green = (img) => count(img, { x0: 0, y0: 0.67, x1: 1, y1: 1 }, (r, g, b) => g - Math.max(r, b) > 25).fraction;
  const at = async (bladeCount) => green(await shot({ bladeCount, terrainSize: 100, timeOfDay: 12 }, { ...GOLDEN.camera, pitch: -12 }));
  const dense = await at(1000000), mid = await at(250000), sparse = await at(100000);
  t.diagnostic(`green share of the lower third: ${sparse.toFixed(3)} at 100,000, ${mid.toFixed(3)} at 250,000, ${dense.toFixed(3)} at 1,000,000`);
  bound('floor: green share at 1,000,000', dense, '>', 0.2);
  bound('floor: green share at 250,000 over that at 1,000,000', mid / dense, '>=', 0.85);
  bound('floor: green share at 100,000 over that at 1,000,000', sparse / dense, '>=', 0.85);
  // No blades drawn (reference mode's bare field, blade count 0): the soil's own colour, no floor.
  const bare = green(await shot({ bladeCount: 0, terrainSize: 100, timeOfDay: 12 }, { ...GOLDEN.camera, pitch: -12 }));
  bound('floor: green share with no blades', bare, '<', 0.02);
  await shot({ bladeCount: GOLDEN.settings.bladeCount, terrainSize: GOLDEN.settings.terrainSize, timeOfDay: GOLDEN.settings.timeOfDay ?? 9 });
});
