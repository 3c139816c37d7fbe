// Quality levels in the browser: the start-up probe picks a level (a slow machine a cheaper one than
// a fast one), its choice keeps the near ground about as densely covered as a million blades do, and
// renderScale=auto holds a frame-time target without oscillating. Chromium only (CPU throttling and
// unthrottled frames are Chromium's command line and CDP).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { launchBrowser, startServer, openPage, capture, engine, ROOT } from '../lib/harness.mjs';
import { differsFraction, writePng } from '../lib/pixels.mjs';
import { bound } from '../lib/bounds.mjs';

const OUT = path.join(ROOT, 'build/test-output/quality');
const skip = engine !== 'chromium' ? 'Chromium only: CPU throttling and frames without vsync' : false;

let browser, server;
before(async () => {
  if (skip) return;
  fs.mkdirSync(OUT, { recursive: true });
  browser = await launchBrowser();
  server = await startServer('/');
});
after(async () => {
  await browser?.close();
  await server?.close();
});

const levelIndex = (levels, name) => levels.findIndex((l) => l.name === name);

// Runs the probe in a fresh page (fresh storage); `throttle`: Chromium's CPU slowdown from the start.
async function probe(query, { throttle = 1 } = {}) {
  const p = await openPage(browser, `${server.url}?time=1&ui=false${query}`, { probe: true, wait: false });
  if (throttle > 1) await p.cpuThrottle(throttle);
  await p.page.waitForFunction(() => window.grass && window.grass.ready, null, { timeout: 60000 });
  const r = await p.page.evaluate(() => window.grass.probed);
  const levels = await p.page.evaluate(() => window.grass.qualityLevels());
  return { p, r, levels };
}

// The share of the lower half of the frame (the near ground) whose colour differs from `bare`.
// 24 of 255 in the largest channel: blades against soil differ by far more; the soil's own
// shading under the blades' contact shadows and dithered tips stays mostly below.
const nearCoverage = (img, bare) => differsFraction(img, bare, { y0: 0.5 }, 24);

test('the probe picks a cheaper level on a slow machine than on a fast one', { skip }, async () => {
  // Slow: this machine with its CPU slowed 4x (the wasm frame and the page; llvmpipe's GPU work is
  // not throttled, so it is slower still only in part). Fast: the probe told that each frame took
  // 4 ms (probeFrameMs, a page parameter for tests only): this shared software GPU is never fast.
  const slow = await probe('', { throttle: 4 });
  let slowIndex;
  try {
    assert.equal(slow.r.ran, true, JSON.stringify(slow.r));
    slowIndex = levelIndex(slow.levels, slow.r.quality);
    assert.ok(slowIndex >= 0, JSON.stringify(slow.r));
    const s = await slow.p.page.evaluate(() => window.grass.settings());
    assert.equal(s.quality, slow.r.quality);
    assert.equal(s.renderScale, 'auto', 'the probe turns renderScale=auto on');
    assert.deepEqual(slow.p.messages, []);
  } finally {
    await slow.p.close();
  }
  const fast = await probe('&probeFrameMs=4');
  try {
    assert.equal(fast.r.ran, true, JSON.stringify(fast.r));
    const fastIndex = levelIndex(fast.levels, fast.r.quality);
    console.log(`probe: slow (4x throttled) -> ${slow.r.quality} ${JSON.stringify(slow.r.tried)}; ` +
      `fast (probeFrameMs=4) -> ${fast.r.quality} ${JSON.stringify(fast.r.tried)}`);
    bound('probe: level index on a fast machine, against a slow one', fastIndex, '>', slowIndex,
      `fast ${fast.r.quality} above slow ${slow.r.quality}`);
    assert.equal(fast.r.quality, 'ultra');
    assert.deepEqual(fast.p.messages, []);
  } finally {
    await fast.p.close();
  }
});

test("the probe's choice covers the near ground nearly as densely as a million blades", { skip }, async () => {
  const { p, r } = await probe('');
  try {
    assert.equal(r.ran, true, JSON.stringify(r));
    const s = await p.page.evaluate(() => window.grass.settings());
    const st = await p.page.evaluate(() => window.grass.stats());
    // The same view and quality for all three pictures: the level's settings at the scale auto
    // chose, fixed, and the animation clock frozen.
    await p.page.evaluate((scale) => { window.grass.freeze(1); window.grass.set({ renderScale: scale }); }, st.renderScale);
    const shot = async (bladeCount) => {
      await p.page.evaluate(async (n) => { window.grass.set({ bladeCount: n }); await window.grass.frames(3); }, bladeCount);
      const img = await capture(p.page);
      writePng(path.join(OUT, `near-${bladeCount}.png`), img);
      return img;
    };
    const chosen = await shot(s.bladeCount);
    const bare = await shot(0);
    const million = await shot(1000000);
    const a = nearCoverage(chosen, bare), b = nearCoverage(million, bare);
    console.log(`probe chose ${r.quality} (${s.bladeCount} blades, scale ${st.renderScale}, median ${r.medianMs} ms, ` +
      `tried ${JSON.stringify(r.tried)}): near ground covered ${(a * 100).toFixed(1)} % vs ${(b * 100).toFixed(1)} % ` +
      `with 1,000,000 blades: ratio ${(a / b).toFixed(3)}`);
    bound('near-ground cover with a million blades', b, '>', 0.3);
    bound("near-ground cover with the probe's choice, against a million blades", a, '>=', 0.8 * b,
      `${r.quality}, ${s.bladeCount} blades: ${(a / b * 100).toFixed(1)} % as much as 1,000,000 blades`);
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});

test('renderScale=auto converges to the target frame time and holds it without oscillating', { skip }, async (t) => {
  // Frames without vsync, each waited for (benchmark=true): the time between frames is what a frame
  // costs, as on a machine slower than its display.
  const fastBrowser = await launchBrowser(['--disable-gpu-vsync', '--disable-frame-rate-limit']);
  try {
    // 30,000 blades: a custom mix (scale 0.25..1) whose cost is mostly pixels, cheap enough for a
    // test on a software GPU.
    const p = await openPage(fastBrowser, `${server.url}?benchmark=true&time=1&ui=false&quality=high&bladeCount=30000`,
      { width: 480, height: 270 });
    try {
      // What a frame costs at the top and the bottom of auto's range, fixed; the target between.
      const range = await p.page.evaluate(async () => {
        const g = window.grass;
        g.set({ renderScale: 'auto' });
        await g.frames(1);
        const [minAutoScale, renderScale] = g.stats().autoScaleRange;
        const level = { minAutoScale, renderScale };
        const median = async (scale) => {
          g.set({ renderScale: scale });
          await g.frames(5);
          g.frameTimes();
          await g.frames(15);
          const t = g.frameTimes().sort((a, b) => a - b);
          return t[t.length >> 1];
        };
        return { level, top: await median(level.renderScale), bottom: await median(level.minAutoScale) };
      });
      const targetMs = Math.sqrt(range.top * range.bottom);
      const r = await p.page.evaluate(async (target) => {
        const g = window.grass;
        g.set({ renderScale: 'auto', targetFrameMs: target });
        await g.frames(120);  // converge: a few steps of settle (12 frames) and cool-down (20) each
        const s0 = g.stats();
        g.frameTimes();
        const scales = [];
        for (let i = 0; i < 10; ++i) { await g.frames(20); scales.push(g.stats().renderScale); }
        const times = g.frameTimes();
        return { s0, s1: g.stats(), times, scales };
      }, targetMs);
      const within = r.times.filter((t) => Math.abs(t - targetMs) <= 0.2 * targetMs).length / r.times.length;
      console.log(`auto scale: ${range.top.toFixed(1)} ms at ${range.level.renderScale}, ${range.bottom.toFixed(1)} ms at ` +
        `${range.level.minAutoScale}; target ${targetMs.toFixed(1)} ms; scale ${r.s0.renderScale} -> ${r.scales.join(' ')}; ` +
        `${(within * 100).toFixed(0)} % of ${r.times.length} frames within 20 % ` +
        `(frames ${[0.1, 0.5, 0.9, 1].map((q) => [...r.times].sort((a, b) => a - b)[Math.min(r.times.length - 1, Math.floor(q * r.times.length))].toFixed(0)).join('/')} ms at 10/50/90/100 %); ` +
        `${r.s1.autoScaleChanges - r.s0.autoScaleChanges} changes while holding`);
      assert.equal(r.s1.autoScale, true);
      bound('auto scale: scale changes once converged', r.s1.autoScaleChanges - r.s0.autoScaleChanges, '<=', 3);
      // Converging needs frames whose cost follows the scale. On a machine shared with other jobs
      // the frame time may not (measured once here: 685 ms at scale 1, 1308 ms at 0.25): then only
      // the absence of oscillation is checked, and the unit tests (AutoScaleTest) hold the rest.
      // The scale must move only where the top of the range is clearly outside the controller's
      // band (15 %) around the target, the geometric mean: top / target = sqrt(top / bottom) > 1.15
      // needs bottom < 0.756 top; 0.7 leaves a margin.
      if (range.bottom < 0.7 * range.top) {
        bound('auto scale: converged scale (low)', r.s1.renderScale, '>', range.level.minAutoScale);
        bound('auto scale: converged scale (high)', r.s1.renderScale, '<', range.level.renderScale);
        bound('auto scale: share of frames within 20 % of the target', within, '>=', 0.6,
          `target ${targetMs.toFixed(1)} ms`);
      } else {
        t.diagnostic(`frame time does not follow the scale here (${range.top.toFixed(0)} ms at the top, ` +
          `${range.bottom.toFixed(0)} ms at the bottom): convergence not checked`);
      }
      // A target no scale reaches (half the bottom's frame): lowering the resolution stops where it
      // stops buying frame time, so the scale comes back up from the floor to where a frame is at
      // most 15 % slower than the floor's.
      const out = await p.page.evaluate(async (target) => {
        const g = window.grass;
        g.set({ renderScale: 'auto', targetFrameMs: target });
        // From the top: steps of 0.8 down to the floor (seven on this range, about 19 frames each
        // with frames this slow), one back.
        await g.frames(190);
        g.frameTimes();
        await g.frames(30);
        const t = g.frameTimes().sort((a, b) => a - b);
        const s = g.stats();
        // The floor's frame again, right after: the machine's speed drifts over the minutes between.
        g.set({ renderScale: s.autoScaleRange[0] });
        await g.frames(5);
        g.frameTimes();
        await g.frames(15);
        const f = g.frameTimes().sort((a, b) => a - b);
        return { s, median: t[t.length >> 1], floor: f[f.length >> 1] };
      }, range.bottom * 0.5);
      console.log(`auto scale out of reach (target ${(range.bottom * 0.5).toFixed(1)} ms): scale ${out.s.renderScale}, ` +
        `goal ${out.s.autoScaleGoalMs.toFixed(1)} ms, median frame ${out.median.toFixed(1)} ms, ${out.s.autoScaleChanges} changes; ` +
        `the floor's frame then ${out.floor.toFixed(1)} ms`);
      bound('auto scale out of reach: goal (ms), against the target', out.s.autoScaleGoalMs, '>', range.bottom * 0.5);
      bound('auto scale out of reach: scale, against the floor', out.s.renderScale, '>', 1.05 * range.level.minAutoScale);
      // Against the floor's frame measured right after it (the machine's speed drifts: seen, a floor
      // of 90.6 ms measured minutes before and a median of 141.5 ms, slower than the top's own
      // 115.8 ms). Only where the frame clearly follows the scale (as for convergence above): where
      // the floor's frame is 0.7 of the top's or more, every scale's frame lies within 1.43x of the
      // floor's and the bound measures nothing.
      if (range.bottom < 0.7 * range.top)
        bound("auto scale out of reach: median frame (ms), against the floor's", out.median, '<', 1.4 * out.floor,
          `the floor's frame ${out.floor.toFixed(1)} ms`);
      else
        t.diagnostic(`the frame at the floor is ${(range.bottom / range.top).toFixed(2)} of the top's: the out-of-reach frame time is not checked`);
      // Fixed numbers still fix the scale.
      const fixed = await p.page.evaluate(async () => {
        window.grass.set({ renderScale: 0.5 });
        await window.grass.frames(2);
        return window.grass.stats();
      });
      assert.equal(fixed.autoScale, false);
      assert.equal(fixed.renderScale, 0.5);
      assert.equal(fixed.sceneWidth, 240);
      assert.deepEqual(p.messages, []);
    } finally {
      await p.close();
    }
  } finally {
    await fastBrowser.close();
  }
});
