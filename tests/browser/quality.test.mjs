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
      // window.__medianAt(scale): the median of 15 frames at a fixed scale (after 5 to settle);
      // window.__pairAt(a, b): the medians of 24 frames at each of two scales, taken in turns of 8
      // (after 3 to settle), so that a drift of the machine's speed falls on both alike.
      const range = await p.page.evaluate(async () => {
        const g = window.grass;
        window.__medianAt = async (scale) => {
          g.set({ renderScale: scale });
          await g.frames(5);
          g.frameTimes();
          await g.frames(15);
          const t = g.frameTimes().sort((a, b) => a - b);
          return t[t.length >> 1];
        };
        window.__pairAt = async (a, b) => {
          const ta = [], tb = [];
          for (let round = 0; round < 3; ++round) {
            for (const [scale, into] of [[a, ta], [b, tb]]) {
              g.set({ renderScale: scale });
              await g.frames(3);
              g.frameTimes();
              await g.frames(8);
              into.push(...g.frameTimes());
            }
          }
          const median = (t) => t.sort((x, y) => x - y)[t.length >> 1];
          return [median(ta), median(tb)];
        };
        g.set({ renderScale: 'auto' });
        await g.frames(1);
        const [minAutoScale, renderScale] = g.stats().autoScaleRange;
        const level = { minAutoScale, renderScale };
        return { level, top: await window.__medianAt(level.renderScale), bottom: await window.__medianAt(level.minAutoScale) };
      });
      const targetMs = Math.sqrt(range.top * range.bottom);
      const r = await p.page.evaluate(async ({ target, level }) => {
        const g = window.grass;
        g.set({ renderScale: 'auto', targetFrameMs: target });
        await g.frames(120);  // converge: a few steps of settle (12 frames) and cool-down (20) each
        const s0 = g.stats();
        g.frameTimes();
        const scales = [];  // every frame's
        for (let i = 0; i < 200; ++i) { await g.frames(1); scales.push(g.stats().renderScale); }
        const times = g.frameTimes();
        const s1 = g.stats();
        // The top's and the bottom's frame again, right after: the machine's speed drifts over the
        // minute between (a run settled at the top, which met the target by then: 1 < 1 failed).
        const [top, bottom] = await window.__pairAt(level.renderScale, level.minAutoScale);
        const now = { top, bottom };
        return { s0, s1, times, scales, now };
      }, { target: targetMs, level: range.level });
      // Turns of the scale's course while holding: a move against the one before. A controller that
      // oscillates turns at nearly every move (a move takes about 19 frames: some 9 turns in 200);
      // one following a machine whose speed drifts moves one way (seen: 4 moves, one down and three
      // up to the top as the machine got faster: 4 changes against the count's bound of 3, which
      // failed), and a tried step up that overshoots comes back once.
      const scales = [r.s0.renderScale, ...r.scales];
      const course = scales.filter((x, i) => i === 0 || x !== scales[i - 1]);
      let turns = 0;
      for (let i = 2; i < course.length; ++i) if ((course[i] - course[i - 1]) * (course[i - 1] - course[i - 2]) < 0) ++turns;
      const within = r.times.filter((t) => Math.abs(t - targetMs) <= 0.2 * targetMs).length / r.times.length;
      console.log(`auto scale: ${range.top.toFixed(1)} ms at ${range.level.renderScale}, ${range.bottom.toFixed(1)} ms at ` +
        `${range.level.minAutoScale}; target ${targetMs.toFixed(1)} ms; scale ${course.map((x) => x.toFixed(3)).join(' -> ')}; ` +
        `${(within * 100).toFixed(0)} % of ${r.times.length} frames within 20 % ` +
        `(frames ${[0.1, 0.5, 0.9, 1].map((q) => [...r.times].sort((a, b) => a - b)[Math.min(r.times.length - 1, Math.floor(q * r.times.length))].toFixed(0)).join('/')} ms at 10/50/90/100 %); ` +
        `${r.s1.autoScaleChanges - r.s0.autoScaleChanges} changes while holding; then ${r.now.top.toFixed(1)} ms at the top, ` +
        `${r.now.bottom.toFixed(1)} ms at the bottom`);
      assert.equal(r.s1.autoScale, true);
      bound('auto scale: turns of the scale once converged', turns, '<=', 2,
        `${r.s1.autoScaleChanges - r.s0.autoScaleChanges} moves: ${course.join(' ')}`);
      // Converging needs frames whose cost follows the scale. On a machine shared with other jobs
      // the frame time may not (measured once here: 685 ms at scale 1, 1308 ms at 0.25): then only
      // the absence of oscillation is checked, and the unit tests (AutoScaleTest) hold the rest.
      // The scale must move only where the top of the range is clearly outside the controller's
      // band (15 %) around the target, the geometric mean: top / target = sqrt(top / bottom) > 1.15
      // needs bottom < 0.756 top; 0.7 leaves a margin.
      if (range.bottom < 0.7 * range.top) {
        // Where the scale settled, judged by the frames of the same minute (r.now, measured right
        // after the holding): at the top of the range, the top's frame must be within the
        // controller's band (15 %) around the target (the machine got faster: staying there is
        // right); a controller stuck at the top while the top is slower than that fails. At the
        // floor, the floor's frame must be no more than the band under the target (a controller
        // stuck at the floor with room to climb fails). Between them, the frames held the target.
        const top = r.s1.renderScale >= range.level.renderScale, floor = r.s1.renderScale <= range.level.minAutoScale;
        if (top)
          bound("auto scale: settled at the top, the top's frame then against the target (high)", r.now.top / targetMs, '<=', 1.15,
            `target ${targetMs.toFixed(1)} ms, the top's frame then ${r.now.top.toFixed(1)} ms`);
        else if (floor)
          bound("auto scale: settled at the floor, the floor's frame then against the target (low)", r.now.bottom / targetMs, '>=', 0.85,
            `target ${targetMs.toFixed(1)} ms, the floor's frame then ${r.now.bottom.toFixed(1)} ms`);
        else {
          // Between them, the frames held the target: their median within a third of it. (The
          // share of frames within 20 %, held at 0.6 before, is the frames' spread as much as the
          // controller's: 0.605 in a run on a machine busier than one loaded core, whose median
          // was 1.16 x the target.) Catches a controller that settled away from the target: one
          // that stopped moving holds the top's or the floor's frame, 1.2 x or 0.83 x the
          // target at the least (the range's ends are clear of the band, above).
          const held = [...r.times].sort((a, b) => a - b)[r.times.length >> 1] / targetMs;
          bound('auto scale: median frame while holding, against the target (low)', held, '>', 0.75,
            `target ${targetMs.toFixed(1)} ms; ${(within * 100).toFixed(0)} % of the frames within 20 %`);
          bound('auto scale: median frame while holding, against the target (high)', held, '<', 1.33,
            `target ${targetMs.toFixed(1)} ms; ${(within * 100).toFixed(0)} % of the frames within 20 %`);
        }
      } else {
        t.diagnostic(`frame time does not follow the scale here (${range.top.toFixed(0)} ms at the top, ` +
          `${range.bottom.toFixed(0)} ms at the bottom): convergence not checked`);
      }
      // A target no scale reaches (half the bottom's frame): lowering the resolution stops where it
      // stops buying frame time, so the scale comes back up from the floor to where a frame is at
      // most 15 % slower than the floor's.
      const out = await p.page.evaluate(async ({ target, level }) => {
        const g = window.grass;
        g.set({ renderScale: 'auto', targetFrameMs: target });
        // From the top: steps of 0.8 down to the floor (seven on this range, about 19 frames each
        // with frames this slow), one back; then 30 frames held. Every frame's time, and the scale
        // and the goal after it.
        g.frameTimes();
        const course = [];
        for (let i = 0; i < 220; ++i) {
          await g.frames(1);
          const st = g.stats();
          course.push([st.renderScale, st.autoScaleGoalMs]);
        }
        const times = g.frameTimes();
        const s = g.stats();
        // The floor's and the top's frame again, right after (the machine's speed drifts over the
        // minutes between), in turns.
        const [floor, top] = await window.__pairAt(level.minAutoScale, level.renderScale);
        return { s, course, times, floor, top };
      }, { target: range.bottom * 0.5, level: range.level });
      assert.equal(out.times.length, out.course.length, 'one frame time for every frame sampled');
      const sorted = (a) => [...a].sort((x, y) => x - y);
      const median = sorted(out.times.slice(-30))[15];
      // The cost model of AutoScale.h, fitted to the floor's and the top's frames of the same
      // minute, taken in turns: frame = floor + perPixel * (scale^2 - floor scale^2).
      const [lo, hi] = [range.level.minAutoScale, range.level.renderScale];
      const perPixel = Math.max(0, (out.top - out.floor) / (hi * hi - lo * lo));
      const msAt = (scale) => out.floor + perPixel * (scale * scale - lo * lo);
      // The goal's reference: the floor's frame when the goal was last set. The controller raises
      // it from its smoothed frame time at the scale it was at (AutoScale.cpp: 2 frames skipped
      // after a move, the median of 5, then a running mean at weight 1/n down to 0.1, each frame at
      // most 3x the mean), worked out here from the same frames; moved to the floor by the model's
      // ratio (about 1 where the frame is mostly fixed cost), that is the floor's frame of the same
      // seconds. A goal never raised: the floor's frame measured after.
      const target = range.bottom * 0.5;
      let raisedAt = -1;
      for (let i = out.course.length - 1; i >= 0; --i) {
        if (out.course[i][1] > target && (i === 0 || out.course[i - 1][1] !== out.course[i][1])) { raisedAt = i; break; }
      }
      let goalFloor = out.floor, raisedFrom = null;
      if (raisedAt > 0) {
        // Frame i's time is the frame before it, drawn at the scale the course has at i - 1.
        raisedFrom = out.course[raisedAt - 1][0];
        let from = raisedAt;
        while (from > 1 && out.course[from - 2][0] === raisedFrom) --from;
        const seen = out.times.slice(from, raisedAt + 1).slice(2);
        let smoothed = sorted(seen.slice(0, 5))[Math.min(5, seen.length) >> 1];
        for (let n = 2, i = 5; i < seen.length; ++i, ++n)
          smoothed += (Math.min(seen[i], 3 * smoothed) - smoothed) * Math.max(0.1, 1 / n);
        goalFloor = smoothed * out.floor / msAt(raisedFrom);
      }
      // The scale a healthy controller climbs back to: where the model gives 1.15 x the floor's
      // frame (the top, where even the top is no slower than that).
      const modelScale = perPixel > 0 ? Math.min(hi, Math.sqrt(lo * lo + 0.15 * out.floor / perPixel)) : hi;
      const climbed = Math.log(out.s.renderScale / lo) / Math.log(modelScale / lo);
      console.log(`auto scale out of reach (target ${target.toFixed(1)} ms): scale ${out.s.renderScale}, ` +
        `goal ${out.s.autoScaleGoalMs.toFixed(1)} ms (set at frame ${raisedAt} from scale ${raisedFrom}: the floor's frame then ${goalFloor.toFixed(1)} ms), ` +
        `median frame ${median.toFixed(1)} ms, ${out.s.autoScaleChanges} changes; then the floor's frame ${out.floor.toFixed(1)} ms, ` +
        `the top's ${out.top.toFixed(1)} ms: the model's scale for 1.15 x the floor ${modelScale.toFixed(3)}; ` +
        `course ${out.course.filter((c, i) => i === 0 || c[0] !== out.course[i - 1][0]).map((c) => c[0].toFixed(3)).join(' ')}`);
      // The goal, raised past a target no scale reaches, against that target. Catches a goal never
      // raised (or dropped back to the target): exactly 1. AutoScale.cpp raises it only once the
      // frame it aims from (the floor's, settled, or its model's) is over the goal by the band,
      // and to that frame plus the band, so a raised goal is more than 1.15^2 = 1.32 x the target
      // whatever the machine's speed. Counted in steps of the band (the controller's steps are
      // multiplications): a goal never raised gives 0, a raised one more than 2; the bound is 1,
      // midway. Measured 6.2 to 7.7 (2.4 to 2.9 x the target) in five runs, three of them with
      // one core kept busy.
      bound('auto scale out of reach: goal over the target, in steps of the band', Math.log(out.s.autoScaleGoalMs / target) / Math.log(1.15), '>', 1,
        `goal ${out.s.autoScaleGoalMs.toFixed(1)} ms, target ${target.toFixed(1)} ms`);
      // The goal against the floor's frame of the seconds it was set in: the controller aims for a
      // frame the band (1.15 x) over the floor's. Catches a goal raised past what the floor asks
      // (a scale held high with a frame slower than it need be). Measured 1.04 to 1.39 (1.04 to
      // 1.16 under two suites at once: the floor's frame moves between the goal's setting and its
      // measurement); the bound is twice the aim (2 x 1.15).
      bound("auto scale out of reach: goal against the floor's frame it was set from", out.s.autoScaleGoalMs / goalFloor, '<', 2.3,
        `goal ${out.s.autoScaleGoalMs.toFixed(1)} ms, the floor's frame ${goalFloor.toFixed(1)} ms`);
      // The scale, against the one the model gives for that goal, as the share of the way from the
      // floor it climbed (in steps of scale, as the controller moves). Catches a scale pinned at the
      // floor: 0, whatever the split of the cost (a bound on the scale alone, such as 1.05 x the
      // floor, sits next to the healthy scale where the cost is mostly pixels: 1.07 x the floor).
      // A healthy one about 1 (measured 0.77 to 1.36 on a quiet machine): it follows a model of its
      // own, fitted to the frames of its descent seconds earlier, and any scale whose frame lies
      // within its band around the goal is one it keeps.
      // The fault gives 0 (the scale at the floor); a healthy controller ends at least one of its
      // steps (1 / 0.8) above the floor, 0.19 of the way to a model's scale of 0.79, and where the
      // frame is mostly fixed cost it stops its descent before the floor (seen under a load of more
      // than one busy core: 1 -> 0.8 -> 0.64 -> 0.49 -> 0.39, climbed 0.39, which failed the bound
      // of 0.5 held before). The bound lies midway between the fault and one step. Where the
      // model's own scale is less than one step above the floor (a frame that is mostly pixels),
      // staying at the floor is right and nothing is held. A climb past the model's scale counts
      // as 1: this bound judges the climb from the floor only (the median against the goal, below,
      // judges a climb too far), and the controller keeps any scale in its band, so past 1 the
      // value only spread (0.99 to 1.56 in four runs).
      const oneStep = Math.log(1 / 0.8) / Math.log(modelScale / lo);
      if (modelScale > lo / 0.8)
        bound("auto scale out of reach: scale's climb from the floor, against the model's (at most 1)", Math.min(climbed, 1), '>', oneStep / 2,
          `scale ${out.s.renderScale}, the model's ${modelScale.toFixed(3)}, the floor ${lo}; one step up ${oneStep.toFixed(3)}`);
      else
        t.diagnostic(`the model's scale ${modelScale.toFixed(3)} is within a step of the floor ${lo}: the climb is not held`);
      // The frame it holds, against its own goal: the controller moves once its smoothed frame
      // leaves the band (15 %) around the goal for a few frames, so the median of the last 30
      // frames lies within about the band. Catches a controller that holds a frame over the goal
      // it set (climbing back towards the top regardless): the bound is twice the band. Held
      // against the floor's frame measured after it before, it failed a healthy run under load:
      // the goal, set from a floor of 96.9 ms, held a frame of 125.8 ms, 1.015 x the goal, while
      // the machine had meanwhile sped up to a floor of 85.0 ms (1.48 x, against 1.4).
      bound('auto scale out of reach: median frame, against the goal', median / out.s.autoScaleGoalMs, '<', 1.3,
        `median ${median.toFixed(1)} ms, goal ${out.s.autoScaleGoalMs.toFixed(1)} ms`);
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
