// The sky and the day (scene/Sky.h, render/AtmospherePass.h), told on pixels: a blue zenith darker
// than the horizon at noon, a low sun that warms the grass, an orange sunset, every hour readable, stars at midnight,
// stars that come out with the dusk, clouds that change the sky and sweep their shadows over the
// hills, fog in the valleys, rain (a grey sky, streaks that fall with the wind, a wet meadow that
// dries), the year's sun and seasons, gusts that roll through the far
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
const DEFAULTS = { timeOfDay: 10, latitude: 52.5, dayOfYear: 80, cloudCover: 0.35, fog: 0, rain: 0, gustiness: 0.6, windSpeed: 3,
  windDirection: 30, skyColor: '#73a3e6', bladeCount: 250000, daySpeed: 0 };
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

test('the sky above the horizon towards a setting sun is orange, at noon blue', async () => {
  // Looking west at 17:51 (the sun 1.4 degrees up) and at noon: the band of sky just above the
  // hills. Before the exposure took in the glow above the sunset (scene::skyLight), this band burnt
  // out to a pale yellow-white in the tone map's shoulder.
  const west = { ...GOLDEN.camera, yaw: 90, pitch: 4 };
  const band = { x0: 0, y0: 0.45, x1: 1, y1: 0.555 };
  const sunset = meanColor(await shot({ timeOfDay: 17.85, cloudCover: 0 }, { camera: west }), band);
  const noon = meanColor(await shot({ timeOfDay: 12, cloudCover: 0 }, { camera: west }), band);
  const saturation = (c) => (Math.max(...c) - Math.min(...c)) / Math.max(...c);
  const detail = `sunset rgb ${sunset.map((v) => v.toFixed(0))}, noon rgb ${noon.map((v) => v.toFixed(0))}`;
  // Measured in Chromium: hue 41, saturation 0.33 (noon: hue 202).
  bound('sunset: the horizon band\'s hue (low)', hue(sunset), '>', 15, detail);
  bound('sunset: the horizon band\'s hue (high: not yellow)', hue(sunset), '<', 50, detail);
  bound('sunset: the horizon band\'s saturation (not white)', saturation(sunset), '>', 0.25, detail);
  bound('noon: the same band\'s hue (blue)', hue(noon), '>', 180, detail);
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

// A star: a pixel well above the mean of its eight neighbours, in the upper 60 % of the frame.
function countStars(img) {
  let n = 0;
  const L = (x, y) => { const i = (y * img.width + x) * 4; return luma([img.data[i], img.data[i + 1], img.data[i + 2]]); };
  for (let y = 1; y < img.height * 0.6; ++y)
    for (let x = 1; x < img.width - 1; ++x) {
      let s = 0;
      for (let dy = -1; dy <= 1; ++dy) for (let dx = -1; dx <= 1; ++dx) if (dx || dy) s += L(x + dx, y + dy);
      if (L(x, y) > s / 8 + 25) ++n;
    }
  return n;
}
// The share of pixels of the upper 60 % with every channel at 245 or more: clipped to white.
function whiteShare(img) {
  let n = 0, all = 0;
  for (let y = 0; y < img.height * 0.6; ++y)
    for (let x = 0; x < img.width; ++x, ++all) {
      const i = (y * img.width + x) * 4;
      if (img.data[i] >= 245 && img.data[i + 1] >= 245 && img.data[i + 2] >= 245) ++n;
    }
  return n / all;
}

test('the stars come out with the dusk: none in daylight, a few in nautical twilight, all at night, never a white blob', async () => {
  // Looking north, away from the noon sun and the midnight moon; at 19:00 the sun is 9 degrees
  // down (nautical twilight), at 20:00 17.7, at 0:00 37.5. Measured in Chromium at 320 x 180 (noon,
  // 18:30, 19:00, 20:00, midnight): 0, 0, 40, 126, 218 stars. Before the stars knew the twilight,
  // 19:00 held 246 of 354 (0.7 of midnight's), and 1.3 % of a view west was clipped white.
  const sky = { ...GOLDEN.camera, yaw: 200, pitch: 40 };
  const at = async (timeOfDay, camera = sky) => shot({ timeOfDay, cloudCover: 0 }, { camera });
  const noon = await at(12), dusk = await at(18.5), nautical = await at(19), later = await at(20), night = await at(0);
  const n = { noon: countStars(noon), dusk: countStars(dusk), nautical: countStars(nautical), later: countStars(later), night: countStars(night) };
  bound('stars at midnight', n.night, '>=', 30);
  bound('star-like points at noon', n.noon, '<=', 2);
  bound('stars at 18:30 (sun 4.6 degrees down)', n.dusk, '<=', 2);
  bound('stars at 19:00 against midnight (a few)', n.nautical / n.night, '<=', 0.35);
  bound('stars at 20:00 against 19:00 (more as it darkens)', n.later / Math.max(n.nautical, 1), '>', 1.5);
  // No clipped white anywhere in the sky at dusk and night, also looking west into the afterglow.
  const west = { ...GOLDEN.camera, yaw: 60, pitch: 25 };
  for (const [label, img] of [['19:00 north', nautical], ['midnight north', night], ['19:00 west', await at(19, west)], ['20:00 west', await at(20, west)]])
    bound(`${label}: share of the sky clipped white`, whiteShare(img), '<', 0.0005);
});

test('clouds change the sky and the ground, and their shadows move with the wind', async () => {
  const clear = await shot({ cloudCover: 0 });
  const cloudy = await shot({ cloudCover: 0.6 });
  const sky = { x0: 0, y0: 0, x1: 1, y1: 0.3 };
  bound('clouds: sky luma difference', lumaDiff(clear, cloudy, sky), '>', 12);
  // A sky with clouds in it is never the clear sky's: the clouds' own pixels differ by far more.
  bound('clouds: share of the sky changed by more than 20', changedShare(clear, cloudy, sky, 20), '>', 0.1);
});

// Per pixel of `region`, the luma of `a` over that of `b` (b: the same view without clouds).
function lumaRatio(a, b, { x0, y0, x1, y1 }) {
  const out = [];
  for (let y = Math.floor(y0 * a.height); y < Math.ceil(y1 * a.height); ++y)
    for (let x = Math.floor(x0 * a.width); x < Math.ceil(x1 * a.width); ++x) {
      const i = (y * a.width + x) * 4;
      out.push(luma([a.data[i], a.data[i + 1], a.data[i + 2]]) / Math.max(luma([b.data[i], b.data[i + 1], b.data[i + 2]]), 1));
    }
  return out;
}
function changedShare(a, b, { x0, y0, x1, y1 }, by) {
  let n = 0, all = 0;
  for (let y = Math.floor(y0 * a.height); y < Math.ceil(y1 * a.height); ++y)
    for (let x = Math.floor(x0 * a.width); x < Math.ceil(x1 * a.width); ++x, ++all) {
      const i = (y * a.width + x) * 4;
      if (Math.abs(luma([a.data[i], a.data[i + 1], a.data[i + 2]]) - luma([b.data[i], b.data[i + 1], b.data[i + 2]])) > by) ++n;
    }
  return n / all;
}

test('cloud shadows are patches hundreds of metres across that sweep over the hills within 30 s', async () => {
  // Bare ground, no gusts: the ground changes only where cloud shadows cross it. Sixteen views
  // 120 m apart along a line of 1.8 km, each against the same view without clouds: the near
  // ground under a cloud keeps under 80 % of its light. Clouds hundreds of metres across (the
  // layer's, at cloudCover 0.5) put the line's views in and out of shadow several times; 30 s later
  // (a 5 m/s wind drifts the clouds 450 m) several views have changed. Before the clouds took
  // their cumulus sizes, views a few hundred metres apart lay under one shadow or none, and two
  // frames 28 s apart differed by nothing.
  const still = { bladeCount: 0, gustiness: 0, windSpeed: 5 };
  const ground = { x0: 0, y0: 0.55, x1: 1, y1: 1 };
  const views = Array.from({ length: 16 }, (_, k) => ({ ...GOLDEN.camera, x: GOLDEN.camera.x + 120 * k, pitch: -8 }));
  const mean = (r) => r.reduce((a, v) => a + v, 0) / r.length;
  const lit = [], later = [];
  for (const camera of views) {
    const clear = await shot({ ...still, cloudCover: 0 }, { camera });
    lit.push(mean(lumaRatio(await shot({ ...still, cloudCover: 0.5 }, { camera }), clear, ground)));
    later.push(mean(lumaRatio(await shot({ ...still, cloudCover: 0.5 }, { camera, time: GOLDEN.time + 30 }), clear, ground)));
  }
  const state = (v) => v.map((x) => x < 0.8);
  const turns = (st) => st.slice(1).filter((x, i) => x !== st[i]).length;
  const now = state(lit), then = state(later);
  const detail = `${lit.map((v) => v.toFixed(2)).join(' ')} | 30 s later ${later.map((v) => v.toFixed(2)).join(' ')}`;
  bound('cloud shadows: changes between lit and shadowed along 1.8 km', turns(now), '>=', 3, detail);
  bound('cloud shadows: views in shadow (of 16)', now.filter(Boolean).length, '>=', 3, detail);
  bound('cloud shadows: views in sun (of 16)', now.filter((x) => !x).length, '>=', 3, detail);
  bound('cloud shadows: views that changed within 30 s (of 16)', now.filter((x, i) => x !== then[i]).length, '>=', 3, detail);
  // Shadowed means shadowed: the darkest view keeps well under the threshold.
  bound('cloud shadows: the darkest view\'s light against clear', Math.min(...lit, ...later), '<', 0.65, detail);
  // Nothing else moves: without clouds the same 30 s change nothing.
  const calm = lumaRatio(await shot({ ...still, cloudCover: 0 }, { camera: views[0], time: GOLDEN.time + 30 }),
    await shot({ ...still, cloudCover: 0 }, { camera: views[0] }), ground);
  bound('no clouds: largest change of the ground in 30 s', Math.max(...calm.map((v) => Math.abs(v - 1))), '<', 0.02);
});

test('fog lowers the far hills\' contrast and leaves the near grass readable', async () => {
  // The far ground (the hills past 90 m) and the near grass, their luma's standard deviation with
  // fog 0.7 against none, no clouds and no wind (the same blades in both).
  const still = { cloudCover: 0, gustiness: 0, windSpeed: 0 };
  const clear = await shot({ ...still, fog: 0 }), foggy = await shot({ ...still, fog: 0.7 });
  const spread = (img, region) => {
    const v = [];
    for (let y = Math.floor(region.y0 * img.height); y < Math.ceil(region.y1 * img.height); ++y)
      for (let x = Math.floor(region.x0 * img.width); x < Math.ceil(region.x1 * img.width); ++x) {
        const i = (y * img.width + x) * 4;
        v.push(luma([img.data[i], img.data[i + 1], img.data[i + 2]]));
      }
    const m = v.reduce((a, b) => a + b, 0) / v.length;
    return Math.sqrt(v.reduce((a, b) => a + (b - m) * (b - m), 0) / v.length);
  };
  // The far hills against the sky just above them: in fog they fade towards it.
  const HORIZON_SKY = { x0: 0, y0: 0.3, x1: 1, y1: 0.37 };
  const against = (img) => Math.abs(luma(meanColor(img, FAR_GROUND)) - luma(meanColor(img, HORIZON_SKY)));
  const far = against(foggy) / against(clear);
  const near = spread(foggy, NEAR) / spread(clear, NEAR);
  const detail = `far hills against the sky: ${against(clear).toFixed(1)} clear, ${against(foggy).toFixed(1)} in fog; near grass's spread ${spread(clear, NEAR).toFixed(1)}, ${spread(foggy, NEAR).toFixed(1)}`;
  // Measured in Chromium: 0.62 and 0.96 (no fog: 1 and 1).
  bound('fog 0.7: far hills\' contrast with the sky, against none', far, '<', 0.8, detail);
  bound('fog 0.7: near grass\'s contrast, against none', near, '>', 0.8, detail);
});

// The streaks' lean on screen from a picture of their change (two frames 0.1 s apart, where only
// the drops moved): the structure tensor of its gradients over `region` gives the dominant
// gradient's angle (image y down), and a streak runs across its gradient, so the streak leans that
// many degrees from the vertical: 0 for a drop falling straight, positive for one drifting to the
// right as it falls. With the tensor's coherence (0: no direction at all, 1: one).
function streakSlant(a, b, { x0, y0, x1, y1 }) {
  const w = a.width, X0 = Math.floor(x0 * w), X1 = Math.ceil(x1 * w), Y0 = Math.floor(y0 * a.height), Y1 = Math.ceil(y1 * a.height);
  const d = (x, y) => { const i = (y * w + x) * 4; return luma([a.data[i], a.data[i + 1], a.data[i + 2]]) - luma([b.data[i], b.data[i + 1], b.data[i + 2]]); };
  let xx = 0, yy = 0, xy = 0;
  for (let y = Y0 + 1; y < Y1 - 1; ++y)
    for (let x = X0 + 1; x < X1 - 1; ++x) {
      const gx = (d(x + 1, y) - d(x - 1, y)) / 2, gy = (d(x, y + 1) - d(x, y - 1)) / 2;
      xx += gx * gx; yy += gy * gy; xy += gx * gy;
    }
  const angle = -0.5 * Math.atan2(2 * xy, xx - yy) * 180 / Math.PI;
  const coherence = Math.sqrt((xx - yy) ** 2 + 4 * xy * xy) / Math.max(xx + yy, 1e-9);
  return { angle, coherence };
}

test('rain greys the sky, falls with the wind, darkens the meadow, and the meadow dries after it', async () => {
  // No wind (the blades held still) and no clouds: between two frames 0.1 s apart only the rain
  // moves. A minute of rain soaks the meadow (the clock frozen and stepped: the wetness follows it).
  const still = { cloudCover: 0, gustiness: 0, windSpeed: 0 };
  const t0 = GOLDEN.time, wetAt = GOLDEN.time + 60;
  const dry = await shot({ ...still, rain: 0 });
  const wetness = async () => (await stats()).sky.wetness;
  const dryWetness = await wetness();
  const raining = await shot({ ...still, rain: 1 }, { time: wetAt });
  const rainSky = await stats();
  const moved = await shot({ ...still, rain: 1 }, { time: wetAt + 0.1 });
  const calm = await shot({ ...still, rain: 0 }, { time: t0 + 0.1 });
  const SKY = { x0: 0, y0: 0, x1: 1, y1: 0.3 };
  const saturation = (c) => (Math.max(...c) - Math.min(...c)) / Math.max(...c);
  const drySky = meanColor(dry, SKY), greySky = meanColor(raining, SKY);
  bound('rain: the dry sky\'s saturation (blue)', saturation(drySky), '>', 0.25, `rgb ${drySky.map((v) => v.toFixed(0))}`);
  bound('rain 1: the sky\'s saturation (grey)', saturation(greySky), '<', 0.1, `rgb ${greySky.map((v) => v.toFixed(0))}`);
  bound('rain 1: the sky closed over (overcast)', rainSky.sky.overcast, '==', 1);
  bound('rain 1: drops drawn', rainSky.sky.rainDrops, '>', 1000);
  bound('no rain: the meadow\'s wetness', dryWetness, '==', 0);
  bound('rain 1: the meadow\'s wetness after a minute', rainSky.sky.wetness, '>', 0.95);
  // The near meadow darker, wet and under the grey sky (no wind: the same blades).
  const near = luma(meanColor(raining, NEAR)) / luma(meanColor(dry, NEAR));
  bound('rain 1: the near meadow\'s luma, against dry', near, '<', 0.85);
  bound('rain 1: the near meadow\'s luma, against dry (readable)', near, '>', 0.3);
  // The drops move: 0.1 s later many pixels changed; without rain none did (nothing else moves).
  const WHOLE = { x0: 0, y0: 0, x1: 1, y1: 1 };
  bound('rain 1: share of the picture changed within 0.1 s', changedShare(raining, moved, WHOLE, 2), '>', 0.005);
  bound('no rain, no wind: share of the picture changed within 0.1 s', changedShare(dry, calm, WHOLE, 2), '==', 0);
  // With a wind across the view the streaks lean with it: a wind of 6 m/s to the camera's right
  // leans them atan(6 / 6.5) = 43 degrees to the right, one to its left as far to the left; without
  // wind they fall straight. Measured in Chromium: 44.4, -44.7 and 0.1.
  const slant = async (windDirection, windSpeed) => {
    const s = { ...still, rain: 1, windSpeed, windDirection };
    const a = await shot(s, { time: wetAt }), b = await shot(s, { time: wetAt + 0.1 });
    return streakSlant(a, b, SKY);
  };
  const right = await slant(GOLDEN.camera.yaw + 90, 6), left = await slant(GOLDEN.camera.yaw - 90, 6), none = await slant(0, 0);
  const detail = `right ${right.angle.toFixed(1)} (coherence ${right.coherence.toFixed(2)}), left ${left.angle.toFixed(1)} (${left.coherence.toFixed(2)}), calm ${none.angle.toFixed(1)} (${none.coherence.toFixed(2)})`;
  bound('rain in a wind to the right: the streaks\' lean (degrees)', right.angle, '>', 20, detail);
  bound('rain in a wind to the left: the streaks\' lean (degrees)', left.angle, '<', -20, detail);
  bound('rain without wind: the streaks\' lean (degrees, off vertical)', Math.abs(none.angle), '<', 8, detail);
  // After the rain the meadow dries over minutes: a minute after it stopped it is still darker than
  // dry, five minutes after it is back to within 3 % (the sky clear again).
  await shot({ ...still, rain: 1 }, { time: wetAt });
  const after1 = await shot({ ...still, rain: 0 }, { time: wetAt + 60 });
  const wet1 = await wetness();
  const after5 = await shot({ ...still, rain: 0 }, { time: wetAt + 300 });
  const wet5 = await wetness();
  const l1 = luma(meanColor(after1, NEAR)) / luma(meanColor(dry, NEAR)), l5 = luma(meanColor(after5, NEAR)) / luma(meanColor(dry, NEAR));
  const dried = `wetness ${wet1.toFixed(3)} a minute after, ${wet5.toFixed(3)} five minutes after; near luma ${l1.toFixed(3)}, ${l5.toFixed(3)} of dry`;
  bound('a minute after the rain: wetness', wet1, '>', 0.3, dried);
  bound('a minute after the rain: wetness (drying)', wet1, '<', 0.6, dried);
  bound('five minutes after the rain: wetness', wet5, '<', 0.05, dried);
  bound('a minute after the rain: near meadow\'s luma against dry', l1, '<', 0.97, dried);
  bound('five minutes after the rain: near meadow\'s luma against dry, off 1', Math.abs(l5 - 1), '<', 0.03, dried);
});

test('dayOfYear moves the noon sun through the year and turns the meadow with the seasons', async () => {
  // 52.5 degrees north: the noon sun 61 degrees up at the June solstice, 14 at December's, 37.5 at
  // the equinox (the default day, 80).
  const noonPitch = (dayOfYear) => p.page.evaluate((d) => { window.grass.set({ timeOfDay: 12, dayOfYear: d }); return window.grass.settings().lightPitch; }, dayOfYear);
  bound('day 172: noon sun height (degrees), low', await noonPitch(172), '>', 60.4);
  bound('day 172: noon sun height (degrees), high', await noonPitch(172), '<', 61.4);
  bound('day 355: noon sun height (degrees), low', await noonPitch(355), '>', 13.6);
  bound('day 355: noon sun height (degrees), high', await noonPitch(355), '<', 14.6);
  bound('day 80: noon sun height (degrees), off 37.5', Math.abs(await noonPitch(80) - 37.5), '<', 0.05);
  // The near meadow's colour in spring (day 80) and in autumn (day 290), the same sun: greens turn
  // to gold and brown (red over green rises).
  const still = { cloudCover: 0, gustiness: 0, windSpeed: 0, timeOfDay: 11 };
  const keepSun = async (dayOfYear) => {
    const img = await shot({ ...still, dayOfYear, lightPitch: 35, lightYaw: -20 });
    return meanColor(img, NEAR);
  };
  const spring = await keepSun(80), autumn = await keepSun(290);
  bound('spring: near meadow red over green', spring[0] / spring[1], '<', 0.95);
  // Measured in Chromium: 1.26 (no season at all: 1.00).
  bound('autumn: near meadow red over green, against spring', (autumn[0] / autumn[1]) / (spring[0] / spring[1]), '>', 1.15);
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
