// The sky and the day (scene/Sky.h, render/AtmospherePass.h), told on pixels: a blue zenith darker
// than the horizon at noon, a low sun that warms the grass, every hour readable, stars at midnight,
// clouds that change the sky and move their shadows over the ground, gusts that roll through the far
// meadow, far hills lighter and bluer than near ones, skyColor tinting the zenith, and the LUTs
// redrawn only when the sun moves.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launchBrowser, startServer, openPage, capture } from '../lib/harness.mjs';
import { meanColor as meanRgb } from '../lib/pixels.mjs';
import { bound } from '../lib/bounds.mjs';
import { GOLDEN, query } from '../lib/scenes.mjs';

let browser, server, p;
before(async () => {
  browser = await launchBrowser();
  server = await startServer('/');
  const url = `${server.url}?probe=false&time=${GOLDEN.time}&${query(GOLDEN.settings)}`;
  p = await openPage(browser, url, { width: GOLDEN.width, height: GOLDEN.height });
});
after(async () => {
  await p?.close();
  await browser?.close();
  await server?.close();
});

// Everything a test here changes, at its default: each shot starts from the same state.
const DEFAULTS = { timeOfDay: 10, latitude: 52.5, cloudCover: 0.35, gustiness: 0.6, windSpeed: 3, skyColor: '#73a3e6', bladeCount: 250000, daySpeed: 0 };
const UP = { ...GOLDEN.camera, pitch: 89 };      // the zenith fills the frame
const LEVEL = { ...GOLDEN.camera, pitch: 0 };    // the horizon across the middle

async function shot(settings, { camera = GOLDEN.camera, time = GOLDEN.time } = {}) {
  await p.page.evaluate(async ({ settings, camera, time }) => {
    window.grass.freeze(time);
    window.grass.set(settings);
    window.grass.camera(camera);
    await window.grass.frames(3);
  }, { settings: { ...DEFAULTS, ...settings }, camera, time });
  return capture(p.page);
}
const meanColor = (img, region) => { const c = meanRgb(img, region); return [c.r, c.g, c.b]; };
const stats = () => p.page.evaluate(() => window.grass.stats());

const luma = (c) => 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
function hue([r, g, b]) {
  const max = Math.max(r, g, b), min = Math.min(r, g, b);
  if (max === min) return 0;
  const d = max - min;
  const h = max === r ? ((g - b) / d) % 6 : max === g ? (b - r) / d + 2 : (r - g) / d + 4;
  return (h * 60 + 360) % 360;
}
const CENTRE = { x0: 0.3, y0: 0.3, x1: 0.7, y1: 0.7 };
const NEAR = { x0: 0, y0: 0.6, x1: 1, y1: 1 };
// From the hills' outline down to the far blades: mostly the meadow drawn as ground, past 90 m.
const FAR_GROUND = { x0: 0, y0: 0.4, x1: 1, y1: 0.467 };

// Mean absolute difference of the mean luma of 16 x 6 pixel blocks of two pictures over a region:
// what a patch of the meadow does, not single blades swaying.
function blockDiff(a, b, { x0, y0, x1, y1 }) {
  let sum = 0, n = 0;
  const mean = (img, bx, by) => {
    let s = 0;
    for (let y = by; y < by + 6; ++y)
      for (let x = bx; x < bx + 16; ++x) { const i = (y * img.width + x) * 4; s += luma([img.data[i], img.data[i + 1], img.data[i + 2]]); }
    return s / 96;
  };
  for (let by = Math.floor(y0 * a.height); by + 6 <= Math.ceil(y1 * a.height); by += 6)
    for (let bx = Math.floor(x0 * a.width); bx + 16 <= Math.ceil(x1 * a.width); bx += 16) {
      sum += Math.abs(mean(a, bx, by) - mean(b, bx, by));
      ++n;
    }
  return sum / n;
}

// Mean absolute difference of the luma of two pictures over a region, per pixel.
function lumaDiff(a, b, { x0, y0, x1, y1 }) {
  let sum = 0, n = 0;
  for (let y = Math.floor(y0 * a.height); y < Math.ceil(y1 * a.height); ++y)
    for (let x = Math.floor(x0 * a.width); x < Math.ceil(x1 * a.width); ++x) {
      const i = (y * a.width + x) * 4;
      sum += Math.abs(luma([a.data[i], a.data[i + 1], a.data[i + 2]]) - luma([b.data[i], b.data[i + 1], b.data[i + 2]]));
      ++n;
    }
  return sum / n;
}

test('the zenith at noon is blue and darker than the horizon', async () => {
  const zenith = meanColor(await shot({ timeOfDay: 12, cloudCover: 0 }, { camera: UP }), CENTRE);
  const horizon = meanColor(await shot({ timeOfDay: 12, cloudCover: 0 }, { camera: LEVEL }), { x0: 0, y0: 0.3, x1: 1, y1: 0.36 });
  const h = hue(zenith);
  bound('noon zenith hue (low)', h, '>=', 195, `rgb ${zenith.map((v) => v.toFixed(0))}`);
  bound('noon zenith hue (high)', h, '<=', 235, `rgb ${zenith.map((v) => v.toFixed(0))}`);
  bound("noon zenith luma, against the horizon's", luma(zenith), '<', luma(horizon) - 15,
    `horizon luma ${luma(horizon).toFixed(1)}`);
});

test('a low sun warms the light on the grass', async () => {
  const noon = meanColor(await shot({ timeOfDay: 12, cloudCover: 0 }), NEAR);
  // 3 degrees up, where the default's sun stands in azimuth.
  const low = meanColor(await shot({ timeOfDay: 12, cloudCover: 0, lightPitch: 3 }), NEAR);
  const ratio = (c) => c[0] / Math.max(c[2], 1);
  bound('grass red over blue at a 3 degree sun, against noon', ratio(low), '>=', 1.5 * ratio(noon),
    `${ratio(noon).toFixed(2)} at noon`);
});

test('every hour of the day gives a picture a person can read', async () => {
  // Every hour is checked and logged; the failures are gathered and reported together at the end.
  const bad = [];
  const check = (...args) => { try { bound(...args); } catch (e) { bad.push(e.message); } };
  for (let h = 0; h < 24; ++h) {
    const img = await shot({ timeOfDay: h });
    let sum = 0, clipped = 0;
    const n = img.width * img.height;
    for (let i = 0; i < n * 4; i += 4) {
      sum += luma([img.data[i], img.data[i + 1], img.data[i + 2]]);
      if (img.data[i] >= 245 && img.data[i + 1] >= 245 && img.data[i + 2] >= 245) ++clipped;
    }
    const mean = sum / n;
    const detail = `${h}:00 mean luma ${mean.toFixed(1)}, ${(100 * clipped / n).toFixed(2)} % clipped`;
    check(`${h}:00 mean luma (low)`, mean, '>=', 8, detail);
    check(`${h}:00 mean luma (high)`, mean, '<=', 220, detail);
    check(`${h}:00 share of clipped pixels`, clipped / n, '<', 0.01, detail);
  }
  assert.deepEqual(bad, []);
});

test('at midnight the sky shows stars', async () => {
  // A star: a pixel well above the mean of its eight neighbours.
  const count = (img) => {
    let n = 0;
    const L = (x, y) => { const i = (y * img.width + x) * 4; return luma([img.data[i], img.data[i + 1], img.data[i + 2]]); };
    for (let y = 1; y < img.height * 0.6; ++y)
      for (let x = 1; x < img.width - 1; ++x) {
        let s = 0;
        for (let dy = -1; dy <= 1; ++dy) for (let dx = -1; dx <= 1; ++dx) if (dx || dy) s += L(x + dx, y + dy);
        if (L(x, y) > s / 8 + 25) ++n;
      }
    return n;
  };
  // Looking north, away from the noon sun and the midnight moon.
  const sky = { ...GOLDEN.camera, yaw: 200, pitch: 40 };
  const night = count(await shot({ timeOfDay: 0, cloudCover: 0 }, { camera: sky }));
  const day = count(await shot({ timeOfDay: 12, cloudCover: 0 }, { camera: sky }));
  bound('stars at midnight', night, '>=', 30);
  bound('star-like points at noon', day, '<=', 2);
});

test('clouds change the sky and the ground, and their shadows move with the wind', async () => {
  const clear = await shot({ cloudCover: 0 });
  const cloudy = await shot({ cloudCover: 0.6 });
  const sky = { x0: 0, y0: 0, x1: 1, y1: 0.3 };
  bound('clouds: sky luma difference', lumaDiff(clear, cloudy, sky), '>', 12);
  bound('clouds: near ground luma difference', lumaDiff(clear, cloudy, NEAR), '>', 2);
  // No blades and no gusts: the ground changes in time only where cloud shadows cross it. The
  // layer's clouds are kilometres wide, so over the few hundred metres of ground in view a shadow
  // comes and goes as a whole: the ground's mean luma, every 20 s for 4 minutes of a wind of 8 m/s
  // (the layer drifts 24 m/s, 5.8 km in all), must swing between lit and shadowed. Measured in
  // Chromium: 29.0 to 74.2.
  const still = { bladeCount: 0, gustiness: 0 };
  const ground = { x0: 0, y0: 0.45, x1: 1, y1: 1 };
  const series = async (settings) => {
    const out = [];
    for (let k = 0; k <= 12; ++k) out.push(luma(meanColor(await shot({ ...still, ...settings }, { time: 1.5 + 20 * k }), ground)));
    return out;
  };
  const swing = (v) => Math.max(...v) - Math.min(...v);
  const moving = await series({ cloudCover: 0.6, windSpeed: 8 });
  bound("cloud shadows: swing of the ground's luma", swing(moving), '>', 20, moving.map((v) => v.toFixed(1)).join(', '));
  const calm = (await series({ cloudCover: 0, windSpeed: 0 })).map((v, i, a) => Math.abs(v - a[0]));
  bound("no clouds, no wind: largest change of the ground's luma", Math.max(...calm), '<', 0.05);
});

test('gusts roll through the far meadow; without gustiness it stands still', async (t) => {
  const vary = async (gustiness) => {
    const a = await shot({ gustiness, cloudCover: 0, windSpeed: 6 }, { time: 1.5 });
    const b = await shot({ gustiness, cloudCover: 0, windSpeed: 6 }, { time: 9.5 });
    return blockDiff(a, b, FAR_GROUND);
  };
  const gusty = await vary(1), calm = await vary(0);
  t.diagnostic(`far meadow change: gusty ${gusty.toFixed(3)}, calm ${calm.toFixed(3)}`);
  // Measured in Chromium: 11.0 against 0.12 (what is left is far blades swaying within a block).
  bound("gustiness 1: far meadow's brightness change", gusty, '>', 3);
  bound("gustiness 0: far meadow's brightness change", calm, '<', 0.4);
  bound("gustiness 1: far meadow's brightness change, against gustiness 0", gusty, '>', 10 * calm, `calm ${calm.toFixed(2)}`);
});

test('far hills are lighter and bluer than near ones', async () => {
  // The ground alone: the far hills against the meadow ground 100 m out.
  const img = await shot({ bladeCount: 0, cloudCover: 0 });
  const far = meanColor(img, { x0: 0, y0: 0.40, x1: 1, y1: 0.43 });
  const near = meanColor(img, { x0: 0, y0: 0.52, x1: 1, y1: 0.56 });
  const blueness = (c) => c[2] / (c[0] + c[1] + c[2]);
  bound('far hills luma, against near', luma(far), '>', luma(near) + 5, `near ${luma(near).toFixed(1)}`);
  bound('far hills blue share, against near', blueness(far), '>', blueness(near) + 0.03, `near ${blueness(near).toFixed(3)}`);
});

test('skyColor tints the sky: a red one gives a red zenith, a blue one a bluer one', async () => {
  const red = meanColor(await shot({ timeOfDay: 12, cloudCover: 0, skyColor: '#ff0000' }, { camera: UP }), CENTRE);
  const h = hue(red);
  // h <= 25 || h >= 340 (h in [0, 360)): the hue turned 20 degrees on, within 45 of 0.
  bound('red skyColor: zenith hue, turned 20 degrees on', (h + 20) % 360, '<=', 45,
    `zenith ${red.map((v) => v.toFixed(0))}, hue ${h.toFixed(0)}`);
  bound('red skyColor: zenith red, against green and blue', red[0], '>', 1.5 * Math.max(red[1], red[2]),
    `zenith ${red.map((v) => v.toFixed(0))}`);
  const base = meanColor(await shot({ timeOfDay: 12, cloudCover: 0 }, { camera: UP }), CENTRE);
  const blue = meanColor(await shot({ timeOfDay: 12, cloudCover: 0, skyColor: '#0000ff' }, { camera: UP }), CENTRE);
  const share = (c) => c[2] / (c[0] + c[1] + c[2]);
  bound("blue skyColor: zenith blue share, against the default's", share(blue), '>', share(base) + 0.08,
    `default ${share(base).toFixed(3)}`);
});

test('the LUTs are redrawn when the sun moves, not every frame', async () => {
  await shot({});
  const before = (await stats()).sky;
  await p.page.evaluate(() => window.grass.frames(5));
  const still = (await stats()).sky;
  bound('sky-view LUT draws with the sun still, against before', still.skyLuts, '==', before.skyLuts);
  bound('transmittance LUT draws with the air unchanged, against before', still.airLuts, '==', before.airLuts);
  // The day passing (the clock running) moves the sun a little every frame.
  await p.page.evaluate(async () => {
    window.grass.freeze(null);
    window.grass.set({ daySpeed: 30 });
    await window.grass.frames(5);
  });
  const moving = (await stats()).sky;
  bound('sky-view LUT draws in 5 frames of a passing day, against before', moving.skyLuts, '>=', still.skyLuts + 3,
    `${moving.skyLuts - still.skyLuts} redraws`);
  bound('transmittance LUT draws in a passing day, against before', moving.airLuts, '==', still.airLuts);
  assert.notEqual(moving.timeOfDay, 10, 'the clock did not move');
  await p.page.evaluate(() => window.grass.set({ daySpeed: 0 }));
});

test('without float render targets the LUTs fall back to 8 bits: the same sky, not a black one', async (t) => {
  // The page as on a GPU without EXT_color_buffer_float: the extension is hidden from it.
  const hide = () => {
    const C = WebGL2RenderingContext.prototype;
    const get = C.getExtension, list = C.getSupportedExtensions;
    const hidden = (n) => /^EXT_color_buffer_(half_)?float$/.test(n);
    C.getExtension = function (n) { return hidden(n) ? null : get.call(this, n); };
    C.getSupportedExtensions = function () { return list.call(this).filter((n) => !hidden(n)); };
  };
  const shoot = async (page) => {
    await page.evaluate(async (camera) => { window.grass.camera(camera); await window.grass.frames(3); }, UP);
    const c = meanRgb(await capture(page), CENTRE);
    await page.evaluate(async (camera) => { window.grass.camera(camera); await window.grass.frames(3); }, GOLDEN.camera);
    return { zenith: [c.r, c.g, c.b], view: meanRgb(await capture(page)) };
  };
  // The float picture first: a page in the background draws no frames in some engines.
  await shot({ timeOfDay: 12, cloudCover: 0 });
  const full = await shoot(p.page);
  const url = `${server.url}?probe=false&time=${GOLDEN.time}&${query({ ...GOLDEN.settings, ...DEFAULTS, timeOfDay: 12, cloudCover: 0 })}`;
  const q = await openPage(browser, url, { width: GOLDEN.width, height: GOLDEN.height, init: hide });
  try {
    assert.equal((await q.page.evaluate(() => window.grass.stats())).floatNormals, false, 'the extension was not hidden');
    const eight = await shoot(q.page);
    t.diagnostic(`8-bit zenith ${eight.zenith.map((v) => v.toFixed(1))}, view luma ${eight.view.luma.toFixed(2)}; float ${full.zenith.map((v) => v.toFixed(1))}, ${full.view.luma.toFixed(2)}`);
    const h = hue(eight.zenith);
    const zenith = `8-bit zenith ${eight.zenith.map((v) => v.toFixed(0))}`;
    bound('8-bit LUTs: zenith hue (low)', h, '>=', 195, zenith);
    bound('8-bit LUTs: zenith hue (high)', h, '<=', 235, zenith);
    bound('8-bit LUTs: zenith luma', luma(eight.zenith), '>', 25, zenith);
    // Measured in Chromium: the zenith within 0.2 per channel, the view's luma within 0.06 (1.35
    // when the ambient texel was stored unencoded).
    for (let i = 0; i < 3; ++i)
      bound(`8-bit LUTs: zenith channel ${i}, difference from float targets`, Math.abs(eight.zenith[i] - full.zenith[i]), '<', 4,
        `zenith ${eight.zenith} against ${full.zenith} with float targets`);
    bound("8-bit LUTs: the view's luma, difference from float targets", Math.abs(eight.view.luma - full.view.luma), '<', 0.6,
      `${eight.view.luma.toFixed(1)} against ${full.view.luma.toFixed(1)}`);
    assert.deepEqual(q.messages.filter((m) => m.startsWith('error')), []);
  } finally {
    await q.close();
  }
});
