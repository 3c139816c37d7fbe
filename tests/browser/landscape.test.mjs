// The endless landscape: walking kilometres in every direction keeps ground under the horizon with
// flat frame times (the one frame that takes a 400 m jump within 3x the median, the others within
// 2x) and a steady heap; the same place gives the same picture after walking away and back; 100 km
// out the meadow looks and holds still like at the start; a slow turn and walks across every
// terrain level's window steps show no holes and no pops.
//
// Holes are found in the G-buffer (grass.capture({coverage: true})): a pixel of the lower half of the
// frame that no geometry covered is sky seen through the terrain.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, openPage, capture } from '../lib/harness.mjs';
import { compare, greenFraction } from '../lib/pixels.mjs';
import { bound } from '../lib/bounds.mjs';
import { GOLDEN, query } from '../lib/scenes.mjs';

const env = useBrowser();

const W = 320, H = 180;

// Pixels of the frame below row `from` (a fraction; the lower half by default) that no geometry
// covered: the sky shows through.
async function holes(page, from = 0.5) {
  const alpha = await page.evaluate(async () => {
    const c = await window.grass.capture({ coverage: true });
    const a = new Uint8Array(c.width * c.height);
    for (let i = 0; i < a.length; ++i) a[i] = c.data[i * 4 + 3];
    let s = '';
    for (let i = 0; i < a.length; i += 0x8000) s += String.fromCharCode.apply(null, a.subarray(i, i + 0x8000));
    return { width: c.width, height: c.height, b64: btoa(s) };
  });
  const a = Buffer.from(alpha.b64, 'base64');
  let n = 0;
  for (let y = Math.floor(alpha.height * from); y < alpha.height; ++y)
    for (let x = 0; x < alpha.width; ++x) if (a[y * alpha.width + x] === 0) ++n;
  return n;
}

// A step's frames look slow when a frame beside its longest, or the longest itself, comes near what
// the assertions below allow against the median frame (2x and 3x): past 1.6x and 2.4x the standing
// frame, a fifth inside them. Such a step is walked once more and the second measurement counts:
// a real cost of moving comes back, a hiccup of the machine does not. (The thresholds were the
// bounds themselves: a run beside a second full test suite had a frame beside a jump at 630 ms
// against a bound of 659 and a re-walk threshold of 669, 1.9x the median, and was not re-walked.)
function slow(ft, still) {
  const sorted = [...ft].sort((a, b) => b - a);
  return sorted[0] > 2.4 * still || (sorted.length > 1 && sorted[1] > 1.6 * still);
}

const median = (a) => { const s = [...a].sort((x, y) => x - y); return s[Math.floor((s.length - 1) / 2)]; };

async function open(settings, camera = GOLDEN.camera, extra = '') {
  const url = `${env.server.url}?probe=false&benchmark=true&time=${GOLDEN.time}&${query({ ...GOLDEN.settings, colorVariation: 0, ...settings })}` +
    `&camera=${camera.x},0,${camera.z},${camera.yaw},${camera.pitch}${extra}`;
  return openPage(env.browser, url, { width: W, height: H });
}

// Moves the camera and draws `frames` frames; returns a capture of the frame after them, unless
// `shot` is false.
async function at(page, camera, frames = 2, shot = true) {
  await page.evaluate(async ({ camera, frames }) => {
    window.grass.camera(camera);
    await window.grass.frames(frames);
  }, { camera, frames });
  return shot ? capture(page) : null;
}

test('walking 2 km east, north, west and south keeps ground below the horizon, frame times flat and the heap steady', async (t) => {
  // Few blades: the frame is then cheap, and any cost of moving the rings and tiles stands out.
  const p = await open({ bladeCount: 30000 });
  try {
    const { page } = p;
    await page.evaluate(() => window.grass.frames(4));
    // One coverage capture first: its read-back buffer is the page's from then on, and what the
    // heap holds after the walk is held against what it held with that buffer (the bound is for
    // what grows with the walk: the tiles' and the cache's books).
    await holes(page);
    const heap0 = await page.evaluate(() => window.grass.memory());
    await page.evaluate(() => window.grass.frameTimes());
    const legs = [[1, 0, 90], [0, -1, 0], [-1, 0, -90], [0, 1, 180]];  // east, north, west, south
    let x = GOLDEN.camera.x, z = GOLDEN.camera.z;
    const holed = [];
    const times = [];
    // The frame time standing still, for reference.
    await page.evaluate(() => window.grass.frames(6));
    const still = median(await page.evaluate(() => window.grass.frameTimes()));
    // One step: the frames after jumping from `from` to `to` (the rings refill, new tiles come in).
    const step = async (from, to) => {
      await at(page, to, 3, false);
      const n = await holes(page);
      if (n) holed.push(`${n} px at (${to.x}, ${to.z})`);
      return page.evaluate(() => window.grass.frameTimes());
    };
    for (const [dx, dz, yaw] of legs)
      for (let s = 0; s < 5; ++s) {
        const from = { x, z, yaw, pitch: -6 };
        x += dx * 400;
        z += dz * 400;
        const to = { x, z, yaw, pitch: -6 };
        let ft = await step(from, to);
        // The machine is shared: a step whose frames look slow is walked once more from where it
        // began, and that measurement counts (a real cost of moving comes back the second time).
        if (slow(ft, still)) {
          await at(page, from, 2, false);
          await page.evaluate(() => window.grass.frameTimes());
          ft = await step(from, to);
        }
        // A jump of 400 m has one frame that takes it: the fine clipmap levels are sampled anew on
        // the main thread and uploaded, and the sun map's kept terrain is drawn again. The step's
        // longest frame is that one; the others show whether anything else of moving stands out.
        const jump = ft.indexOf(Math.max(...ft));
        ft.forEach((ms, i) => times.push({ ms, jump: i === jump, at: `(${x}, ${z}) frame ${i}` }));
      }
    // ...and a few real steps with the keyboard (KeyW, the physical key).
    const before = await page.evaluate(() => window.grass.camera());
    await page.keyboard.down('KeyW');
    await page.evaluate(() => window.grass.frames(6));
    await page.keyboard.up('KeyW');
    const walked = await page.evaluate(() => window.grass.camera());
    bound('keyboard walk, metres walked', Math.hypot(walked.x - before.x, walked.z - before.z), '>', 0.05);
    const after = await holes(page);
    if (after) holed.push(`${after} px after walking with the keyboard`);
    (await page.evaluate(() => window.grass.frameTimes())).forEach((ms, i) => times.push({ ms, at: `keyboard frame ${i}` }));

    bound('walk: places with sky below the horizon', holed.length, '==', 0, holed.join('; '));
    const m = median(times.map((f) => f.ms));
    const longest = (list) => [...list].sort((a, b) => b.ms - a.ms).slice(0, 4);
    const list = (frames) => frames.map((f) => `${f.ms.toFixed(0)} ms at ${f.at}`).join(', ');
    const jumps = longest(times.filter((f) => f.jump)), others = longest(times.filter((f) => !f.jump));
    const msg = `${times.length} frames: median ${m.toFixed(1)} ms (standing ${still.toFixed(1)} ms); ` +
      `longest jump frames ${list(jumps)}; longest others ${list(others)}`;
    t.diagnostic(msg);
    bound('walk: longest frame beside the jumps, ms', others[0].ms, '<=', 2 * m, msg);
    bound('walk: longest jump frame, ms', jumps[0].ms, '<=', 3 * m, msg);
    const heap1 = await page.evaluate(() => window.grass.memory());
    bound('walk: wasm heap bytes after 8 km against the start', heap1.heapBytes, '==', heap0.heapBytes);
    bound("walk: malloc'd bytes grown over 8 km", heap1.usedBytes - heap0.usedBytes, '<', 512 * 1024);
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});

test('the same place gives the same picture after walking 500 m away and back', async () => {
  const p = await open({});
  try {
    const { page } = p;
    const a = await at(page, GOLDEN.camera, 3);
    for (let s = 1; s <= 5; ++s) await at(page, { ...GOLDEN.camera, x: GOLDEN.camera.x + 100 * s }, 1);
    for (let s = 4; s >= 1; --s) await at(page, { ...GOLDEN.camera, x: GOLDEN.camera.x + 100 * s }, 1);
    const b = await at(page, GOLDEN.camera, 3);
    const d = compare(a, b);
    bound('mean difference after walking 500 m away and back', d.meanAbs, '<', 1);
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});

// The near meadow's green cover at a place: the mean over four views looking down in the four
// directions (so the lie of the land there matters less than the blades).
async function nearGreen(page, x, z) {
  let sum = 0;
  for (const yaw of [0, 90, 180, 270]) sum += greenFraction(await at(page, { x, z, yaw, pitch: -40 }, 2), NEAR);
  return sum / 4;
}
const NEAR = { x0: 0, y0: 0.4, x1: 1, y1: 1 };

test('100 km from the start the near blades look like those at the start and hold still', async (t) => {
  // The meadow's dry and lush patches (colorVariation) make places differ on purpose, and so does
  // the green ground between the blades (groundCover), lit as the slope there lies: both off here,
  // so the blades themselves are compared.
  const p = await open({ colorVariation: 0, groundCover: 0 });
  try {
    const { page } = p;
    const g0 = await nearGreen(page, GOLDEN.camera.x, GOLDEN.camera.z);
    const results = [];
    for (const x of [10000, 100000]) {
      const g1 = await nearGreen(page, GOLDEN.camera.x + x, GOLDEN.camera.z);
      const a = await at(page, { ...GOLDEN.camera, x: GOLDEN.camera.x + x }, 3);
      const b = await at(page, { ...GOLDEN.camera, x: GOLDEN.camera.x + x }, 2);
      const still = compare(a, b).meanAbs;
      results.push(`${x / 1000} km: green ${(g1 * 100).toFixed(1)} % (start ${(g0 * 100).toFixed(1)} %), frame to frame ${still.toFixed(3)}`);
      // Within 5 percentage points of the start's near-grass cover.
      bound(`${x / 1000} km: near green share against the start`, Math.abs(g1 - g0), '<=', 0.05, results.at(-1));
      // A frozen clock and a still camera draw the same frame: nothing jitters.
      bound(`${x / 1000} km: mean difference frame to frame standing still`, still, '<', 0.05, results.at(-1));
    }
    t.diagnostic(results.join('; '));
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});

test('a slow turn and walks across every terrain level\'s window steps show no holes and no pops', async (t) => {
  const p = await open({ antiAliasing: 'taa', bladeCount: 30000 });
  try {
    const { page } = p;
    const holed = [];
    // Steps of 45 degrees: the view is 91 degrees wide, so each heading overlaps the next by half.
    for (let yaw = 0; yaw < 360; yaw += 45) {
      await at(page, { ...GOLDEN.camera, yaw }, 1);
      const n = await holes(page);
      if (n) holed.push(`${n} px at yaw ${yaw}`);
    }
    bound('turning: places with sky through the terrain', holed.length, '==', 0, holed.join('; '));

    // Level l's window steps where x / 2^l crosses n + 0.5: walking 1.2 m across x = 8, 16, 32 and
    // 64 steps levels 4, 5, 6 and 7 (and level 0 twice, at x +- 0.5 m).
    const band = { y0: 0.3, y1: 0.6 };  // the far terrain and the horizon
    const crop = (img) => {
      const r0 = Math.floor(band.y0 * img.height), r1 = Math.ceil(band.y1 * img.height);
      return { width: img.width, height: r1 - r0, data: img.data.subarray(r0 * img.width * 4, r1 * img.width * 4) };
    };
    const report = [];
    for (const cx of [8, 16, 32, 64]) {
      const diffs = [];
      let prev = null;
      for (let s = -3; s <= 3; ++s) {
        const img = await at(page, { x: cx + 0.2 * s, z: 22, yaw: 90, pitch: 0 }, s === -3 ? 8 : 2);
        // Looking level, the rows just below the middle reach the terrain's far end (3.8 km).
        const n = await holes(page, 0.55);
        if (n) holed.push(`${n} px walking at x ${cx + 0.2 * s}`);
        if (prev) diffs.push(compare(crop(prev), crop(img)).meanAbs);
        prev = img;
      }
      const excess = Math.max(...diffs) - median(diffs);
      report.push(`x ${cx}: steps ${diffs.map((d) => d.toFixed(2)).join(' ')}, pop ${excess.toFixed(2)}`);
      // A pop would stand out of the steady change of a slow walk by more than TAA's residual
      // flicker (2.2 of 255 in the antialias test's sub-pixel turn).
      bound(`x ${cx}: largest step above the median step`, excess, '<=', 2.2, report.at(-1));
    }
    t.diagnostic(report.join('; '));
    bound('level steps: places with sky through the terrain', holed.length, '==', 0, holed.join('; '));
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});

// The ground's distance along the view for pixels of a frame (every 8th column), by marching the
// terrain the walker stands on (grass.heightAt) along each pixel's ray; -1 where no ground is hit
// within 160 m, and pixels within 2 rows of such a pixel (where anti-aliasing blends in the sky).
async function groundDistances(page, width, height) {
  return page.evaluate(({ W, H }) => {
    const g = window.grass, c = g.camera();
    const rad = Math.PI / 180, tanY = Math.tan(30 * rad), tanX = tanY * W / H;
    const yw = c.yaw * rad, pt = c.pitch * rad;
    const f = [Math.cos(pt) * Math.sin(yw), Math.sin(pt), -Math.cos(pt) * Math.cos(yw)];
    const r = [Math.cos(yw), 0, Math.sin(yw)];
    const u = [r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]];
    const cols = [];
    for (let x = 4; x < W; x += 8) {
      const d = new Array(H).fill(-1);
      for (let y = 0; y < H; ++y) {
        const sx = ((x + 0.5) / W * 2 - 1) * tanX, sy = (1 - (y + 0.5) / H * 2) * tanY;
        const v = [f[0] + r[0] * sx + u[0] * sy, f[1] + r[1] * sx + u[1] * sy, f[2] + r[2] * sx + u[2] * sy];
        const n = Math.hypot(v[0], v[1], v[2]);
        for (let t = 1; t < 160; t += 0.5) {
          const px = c.x + v[0] / n * t, py = c.y + v[1] / n * t, pz = c.z + v[2] / n * t;
          if (py <= g.heightAt(px, pz)) { d[y] = t * Math.hypot(v[0], v[2]) / n; break; }
        }
      }
      for (let y = H - 1; y >= 0; --y) if (d[y] < 0) for (let k = 1; k <= 2 && y + k < H; ++k) d[y + k] = -1;
      cols.push({ x, d });
    }
    return cols;
  }, { W: width, H: height });
}

test('beyond the last blades the ground wears the meadow: no line where the blades stop', async (t) => {
  const width = 640, height = 360;
  // The meadow's dry and lush patches (colorVariation, 12 to 32 m across) make two bands 10 m
  // apart differ on purpose, on the ground as on the blades: off here, so that what is compared is
  // the blades' end against the ground beyond. Cloud shadows and gusts (patches of shade and of
  // bent grass, tens of metres across) would too: also off.
  const url = `${env.server.url}?probe=false&time=${GOLDEN.time}&${query({ ...GOLDEN.settings, colorVariation: 0, cloudCover: 0, gustiness: 0 })}`;
  const p = await openPage(env.browser, url, { width, height });
  try {
    const { page } = p;
    const report = [];
    // Looking across the meadow from the start, where the grass distance (90 m) falls on open ground.
    for (const yaw of [20, 60]) {
      const img = await at(page, { ...GOLDEN.camera, yaw, pitch: -3 }, 3);
      const cols = await groundDistances(page, width, height);
      const sums = { before: [0, 0, 0, 0], after: [0, 0, 0, 0] };
      for (const { x, d } of cols)
        d.forEach((dist, y) => {
          const side = dist >= 78 && dist < 88 ? 'before' : dist >= 92 && dist < 102 ? 'after' : null;
          if (!side) return;
          for (let dx = -4; dx < 4; ++dx) {
            const i = (y * width + x + dx) * 4;
            for (let c = 0; c < 3; ++c) sums[side][c] += img.data[i + c];
            sums[side][3] += 1;
          }
        });
      const mean = (s) => s.slice(0, 3).map((v) => v / s[3]);
      const a = mean(sums.before), b = mean(sums.after);
      report.push(`yaw ${yaw}: 78-88 m ${a.map((v) => v.toFixed(1)).join('/')} (${sums.before[3]} px), ` +
        `92-102 m ${b.map((v) => v.toFixed(1)).join('/')} (${sums.after[3]} px)`);
      // Both sides of the grass distance in view.
      bound(`yaw ${yaw}: pixels sampled at 78-88 m`, sums.before[3], '>', 500, report.at(-1));
      bound(`yaw ${yaw}: pixels sampled at 92-102 m`, sums.after[3], '>', 500, report.at(-1));
      // Within 5 of 255 per channel on either side of the line where the blades stop. Measured with
      // the meadow's look: yaw 20 near side lighter by 4.1/3.4/1.2, yaw 60 darker by 1.5/2.0/2.5
      // (opposite signs: the lie of the land in each band, not the blades' end); with the patches
      // on, 8.3 in red (the two bands lie in differently dry patches there).
      for (let c = 0; c < 3; ++c)
        bound(`yaw ${yaw}: ${['red', 'green', 'blue'][c]} difference across the grass distance`, Math.abs(a[c] - b[c]), '<=', 5,
          report.at(-1));
    }
    t.diagnostic(report.join('; '));
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});
