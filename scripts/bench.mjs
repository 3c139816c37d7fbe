// The benchmark. Each scenario renders at 1280x720 along a fixed camera path over the default
// terrain, discards warm-up frames, and times frames that each wait until they are drawn (a 1-pixel
// readback in the browser, glFinish natively), so a software GPU cannot queue frames and fake the
// timings. Browser: headless Chromium with ANGLE on GL/EGL, vsync and the frame cap lifted.
//
// The machine is shared and noisy, so the optimized and the reference mode of one scenario are
// measured side by side: alternating blocks of frames (in one page in the browser, in alternating
// processes natively), and each mode's figure is the median over its blocks' frames.
// The image-quality scenario compares the post chain's settings the same way: anti-aliasing off /
// fxaa / taa, dithered blade transparency off, and renderScale 0.5 (each against the defaults).
// The feature scenarios compare the sun's cascades (1 = one map, the default, against 3) and
// trampling (off against on, the default) at 350,000 blades, and the meadow's look (clumping,
// patches, flowers and contact shadows all off, against their defaults) at the default 250,000.
// The passes scenarios compare the fixed full-screen passes (lighting, post, the panel, which is
// shown) as they were (legacyPasses=true) against the new ones, at 0 blades (where those passes are
// most of the frame) and at the default 250,000.
// The walking scenario runs 1,000 frames (200 with --quick) in a straight line east at running
// speed (12 m/s, 0.2 m a frame: every terrain level's window and 20 columns of grass tiles move on
// the way) at the default count and at 1,000,000 blades, at 640x360 so that both targets' four runs
// take minutes rather than an hour on a software GPU; it reports the median, the 99th percentile
// and the longest frame.
// The fixed scenario times the frame with no blades at render scales 1, 0.5 and 0.25 and splits it
// into what follows the pixels and what does not (the terrain's vertices, the passes' fixed work).
// The cap scenario compares 16,777,216 blades with 1,000,000 on the same 100 m field (the screen's
// caps on the drawn density, scene/ScreenDensity.h, bound what the larger count costs).
// The auto-scale scenario runs renderScale=auto (high with 100,000 blades, 600 frames, 120 with --quick, 640x360) along
// the bench camera path after timing the path at the two ends of the level's scale range; its target
// is the geometric mean of those two frame times, so that the scale has to settle inside the range.
// It reports the share of frames within 20 % of the target and how often the scale changed.
// The cache scenario times the frame at 0, 250,000 and 1,000,000 blades with the per-blade cache
// (render/BladeCache.h) on and off; with --baseline DIR (a checkout of an earlier commit, built with
// scripts/build.sh web native) also that build's frame, in alternating blocks of fresh pages (web)
// or processes (native), so the pair 'this build / the earlier one' comes from one run.
// The sky scenario times the default view (250,000 blades) with the clouds and gusts off and on,
// fog off and on, rain off and on;
// with --baseline also the earlier build's default view (before the atmosphere: the analytic dome).
//   node scripts/bench.mjs [--target web|native|both] [--quick] [--baseline DIR]
//                          [--only image|features|passes|fixed|cache|sky|cap|startup|walking|auto|elements|land|layer|floor]
//                          [--out build/bench/bench.json]
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { execFile } from 'node:child_process';
import { launchBrowser, startServer, ROOT } from '../tests/lib/harness.mjs';
import { measureStartup } from './bench-startup.mjs';
import { encodePng } from './land-png.mjs';

const args = process.argv.slice(2);
const opt = (name, def) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : def; };
const target = opt('--target', 'both');
const quick = args.includes('--quick');
// --only image / features / passes / cap / startup: just that scenario (no count change); features
// includes passes.
const only = opt('--only', null);
const outFile = path.resolve(ROOT, opt('--out', 'build/bench/bench.json'));
const baselineDir = opt('--baseline', null) && path.resolve(opt('--baseline', null));
const WIDTH = 1280, HEIGHT = 720;
const WARMUP = quick ? 3 : 6;
const ROUNDS = quick ? 1 : 2;
const BLOCK_SECONDS = quick ? 4 : 12;   // aim per block; at least MIN_BLOCK frames, at most MAX_BLOCK
const MIN_BLOCK = quick ? 4 : 10, MAX_BLOCK = quick ? 10 : 30;

// Blade counts, shadows on; 4M and 16M on fields whose side grows so the density stays that of 1M on
// 100 m. The reference mode (the report's renderer) runs up to 1,000,000.
const FIELD = { 0: 100, 350000: 100, 1000000: 100, 4000000: 200, 16000000: 400 };
const counts = quick ? [0, 350000, 1000000] : [0, 350000, 1000000, 4000000, 16000000];
const scenarios = counts.map((bladeCount) => ({ bladeCount, terrainSize: FIELD[bladeCount], shadows: true,
  modes: bladeCount <= 1000000 ? ['optimized', 'reference'] : ['optimized'] }));
if (!quick) scenarios.push({ bladeCount: 1000000, terrainSize: 100, shadows: false, modes: ['optimized', 'reference'] });
// Each mode is a set of settings applied on top of the scenario's. The image modes change one of the
// image settings from its default (fxaa, dithered transparency, scale 1) and keep the others.
const IMAGE_DEFAULTS = { antiAliasing: 'fxaa', bladeTransparency: true, renderScale: 1 };
const MODES = {
  optimized: { reference: false },
  reference: { reference: true },
  'aa=off': { ...IMAGE_DEFAULTS, antiAliasing: 'off' },
  'aa=fxaa': { ...IMAGE_DEFAULTS },
  'aa=taa': { ...IMAGE_DEFAULTS, antiAliasing: 'taa' },
  'dither=off': { ...IMAGE_DEFAULTS, bladeTransparency: false },
  'scale=0.5': { ...IMAGE_DEFAULTS, renderScale: 0.5 },
  'cascades=1': { shadowCascades: 1 },
  'cascades=3': { shadowCascades: 3 },
  'trampling=off': { trampling: false },
  'trampling=on': { trampling: true },
  // The meadow's look (clumps, patches, flowers, contact shadows) against all of it off.
  'look=off': { clumping: 0, flowers: 0, colorVariation: 0, contactShadows: false },
  'look=on': { clumping: 0.7, flowers: 0.4, colorVariation: 0.7, contactShadows: true },
  // Bounded cost (scene/ScreenDensity.h): the most blades against 1,000,000 on the same field.
  'blades=1M': { bladeCount: 1000000 },
  'blades=16.7M': { bladeCount: 16777216 },
  // The fixed full-screen passes, old and new, with the settings panel shown (its cost is one of them).
  'passes=legacy': { legacyPasses: true, ui: true },
  'passes=new': { legacyPasses: false, ui: true },
  // The frame with no blades at three render scales: what follows the pixels and what does not.
  'scale=1': { renderScale: 1 },
  'scale=0.25': { renderScale: 0.25 },
  // The per-blade cache (render/BladeCache.h): off is the placement computed per vertex, as before.
  'cache=off': { bladeCache: false },
  'cache=on': { bladeCache: true },
  // The day's weather (scene/Sky.h): the clouds and the gusts off, and at their defaults.
  'weather=off': { cloudCover: 0, gustiness: 0 },
  'weather=on': { cloudCover: 0.35, gustiness: 0.6 },
  // The height fog (shaders/fog.glsl): none, the default, against a misty day.
  'fog=off': { fog: 0 },
  'fog=on': { fog: 0.6 },
  // Rain (scene/Weather.h): none, the default, against a steady rain (9,600 drops, the overcast,
  // the rain's haze, a wet meadow).
  'rain=off': { rain: 0 },
  'rain=on': { rain: 0.6 },
  // A land (scripts/land-png.mjs's encoder): a 1024 x 1024 16-bit heightmap of 1 m a sample and
  // 60 m of relief, a 1024 x 1024 grass map with bare patches, and 20 clearings along the camera's
  // path, against the procedural hills.
  'land=off': {},
  'land=on': { heightmapRange: '0,60', heightmapSize: 1024, heightmapCenter: '0,0', grassMapSize: 1024 },
  // Water on that land (scene/Water.h): none, against a level of 25 m that fills its lower ground
  // (about two fifths of it) with lakes the camera's path crosses.
  'water=off': { heightmapRange: '0,60', heightmapSize: 1024, heightmapCenter: '0,0' },
  'water=on': { heightmapRange: '0,60', heightmapSize: 1024, heightmapCenter: '0,0', waterLevel: 25 },
};
// Files and arguments a mode needs beyond its settings (made once, under build/bench/).
const LAND_DIR = path.join(ROOT, 'build/bench');
const landFile = (name) => path.join(LAND_DIR, name);
const MODE_ARGS = { 'land=on': ['--clearings', '20'] };
function makeLandFiles() {
  fs.mkdirSync(LAND_DIR, { recursive: true });
  const wave = (x, y, f) => Math.sin(x * f) * Math.cos(y * f * 1.3);
  const make = (n, file, fn, depth = 16) => {
    if (fs.existsSync(file)) return;
    const s = new Array(n * n);
    for (let y = 0; y < n; y++) for (let x = 0; x < n; x++) s[y * n + x] = fn(x / n, y / n);
    fs.writeFileSync(file, encodePng({ width: n, height: n, depth, channels: 1, samples: s }));
  };
  const height = (u, v) => (0.5 + 0.25 * wave(u, v, 19) + 0.15 * wave(u + 0.3, v, 47) + 0.08 * wave(u, v + 0.1, 113)) * 65535;
  make(1024, landFile('land-1024.png'), height);
  make(4096, landFile('land-4096.png'), height);
  // Density: full but for patches where the waves dip (about a tenth of the ground bare).
  make(1024, landFile('grass-1024.png'), (u, v) => (wave(u, v, 31) < -0.8 ? 0 : 255), 8);
  MODES['land=on'].heightmap = landFile('land-1024.png');
  MODES['land=on'].grassMap = landFile('grass-1024.png');
  MODES['water=off'].heightmap = MODES['water=on'].heightmap = landFile('land-1024.png');
}
const IMAGE = { bladeCount: quick ? 350000 : 1000000, terrainSize: 100, shadows: true,
  modes: ['aa=off', 'aa=fxaa', 'aa=taa', 'dither=off', 'scale=0.5'] };
const FEATURES = [
  { bladeCount: 350000, terrainSize: 100, shadows: true, modes: ['cascades=1', 'cascades=3'] },
  { bladeCount: 350000, terrainSize: 100, shadows: true, modes: ['trampling=off', 'trampling=on'] },
  { bladeCount: 250000, terrainSize: 100, shadows: true, modes: ['look=off', 'look=on'] },
];
const CAP = { bladeCount: 1000000, terrainSize: 100, shadows: true, modes: ['blades=1M', 'blades=16.7M'] };
const PASSES = [
  { bladeCount: 0, terrainSize: 100, shadows: true, modes: ['passes=legacy', 'passes=new'] },
  { bladeCount: 250000, terrainSize: 100, shadows: true, modes: ['passes=legacy', 'passes=new'] },
];
// The fixed cost: 0 blades at render scales 1, 0.5 and 0.25 (16x fewer pixels at the last). A
// frame costs about fixed + pixels x scale^2; the fit through the ends splits the two.
const FIXED = { bladeCount: 0, terrainSize: 100, shadows: true, modes: ['scale=1', 'scale=0.5', 'scale=0.25'] };
// The per-blade cache against placement per vertex, at 0, 250,000 and 1,000,000 blades.
const CACHE = [0, 250000, 1000000].map((bladeCount) => ({ bladeCount, terrainSize: 100, shadows: true, modes: ['cache=off', 'cache=on'] }));
// The sky: the default view (250,000 blades) with the clouds and gusts off and on, without fog and
// with fog 0.6, without rain and with rain 0.6, and (with --baseline) against the earlier build's frame.
const SKY = [{ bladeCount: 250000, terrainSize: 100, shadows: true, modes: ['weather=off', 'weather=on'] },
  { bladeCount: 250000, terrainSize: 100, shadows: true, modes: ['fog=off', 'fog=on'] },
  { bladeCount: 250000, terrainSize: 100, shadows: true, modes: ['rain=off', 'rain=on'] }];
const WALK = { frames: quick ? 200 : 1000, width: 640, height: 360, counts: [250000, 1000000] };
// renderScale=auto: the frames timed at each end of the range, the frames it may take to settle, the
// frames counted.
// The high level's settings with 100,000 blades (a custom mix: scale 0.25..1), so that pixels weigh
// in the frame and a software GPU draws the run in minutes.
// A land against the hills at the default count (and, with --baseline, the earlier build's hills).
const LAND = { bladeCount: 250000, terrainSize: 100, shadows: true, modes: ['land=off', 'land=on'] };
const WATER = { bladeCount: 250000, terrainSize: 100, shadows: true, modes: ['water=off', 'water=on'] };
const AUTO = { quality: 'high', bladeCount: 100000, ends: quick ? 10 : 20, settle: quick ? 60 : 120,
  frames: quick ? 120 : 600, width: 640, height: 360 };
if (only) scenarios.length = 0;
if (!only || only === 'image') scenarios.push(IMAGE);
if (!only || only === 'features') scenarios.push(...FEATURES);
if (!only || only === 'cap') scenarios.push(CAP);
if (!only || only === 'features' || only === 'passes') scenarios.push(...PASSES);
if (!only || only === 'fixed') scenarios.push(FIXED);
if (!only || only === 'cache') scenarios.push(...CACHE);
if (!only || only === 'sky') scenarios.push(...SKY);
if (!only || only === 'land') { makeLandFiles(); scenarios.push(LAND, WATER); }
// What --baseline compares: each scenario's modes with the earlier build's frame beside them.
const BASELINE = [...(!only || only === 'cache' ? CACHE : []), ...(!only || only === 'sky' ? SKY : []),
  ...(!only || only === 'land' ? [LAND] : [])];
// The count change: optimized, 1M -> 4M on the 100 m field in the middle of a run.
const CHANGE = { bladeCount: 1000000, terrainSize: 100, shadows: true, changeTo: 4000000 };
const settingsOf = (sc, mode) => ({ ui: false, bladeCount: sc.bladeCount, shadows: sc.shadows, terrainSize: sc.terrainSize,
  reference: false, ...MODES[mode] });

const p99 = (a) => { const s = [...a].sort((x, y) => x - y); return s[Math.min(s.length - 1, Math.ceil(0.99 * (s.length - 1)))]; };
const median = (a) => { const s = [...a].sort((x, y) => x - y); return s.length ? s[Math.floor((s.length - 1) / 2)] : NaN; };
const p95 = (a) => { const s = [...a].sort((x, y) => x - y); return s[Math.min(s.length - 1, Math.ceil(0.95 * (s.length - 1)))]; };
const blockFrames = (msPerFrame) => Math.max(MIN_BLOCK, Math.min(MAX_BLOCK, Math.floor((BLOCK_SECONDS * 1000) / Math.max(msPerFrame, 1))));

function row(targetName, sc, mode, times, stats) {
  return {
    target: targetName, mode, bladeCount: MODES[mode]?.bladeCount ?? sc.bladeCount, terrainSize: sc.terrainSize, shadows: sc.shadows,
    frameMsMedian: +median(times).toFixed(2), frameMsP95: +p95(times).toFixed(2), frames: times.length,
    gpuMs: stats.gpuMs ?? null, bladesDrawn: stats.bladesDrawn, instancesDrawn: stats.instancesDrawn,
    verticesDrawn: stats.verticesDrawn, lodInstances: stats.lodInstances, drawCalls: stats.drawCalls,
    bytesPerBlade: stats.bytesPerBlade, renderer: stats.renderer, cpuMs: stats.cpuMs, bladeCache: stats.bladeCache,
  };
}

// --- browser ------------------------------------------------------------------------------------------
async function openBenchPage(browser, server, settings, { width = WIDTH, height = HEIGHT } = {}) {
  const page = await browser.newPage({ viewport: { width, height }, deviceScaleFactor: 1 });
  const q = 'probe=false&benchmark=true&cameraPath=bench&' + Object.entries(settings).map(([k, v]) => `${k}=${v}`).join('&');
  await page.goto(`${server.url}?${q}`);
  await page.waitForFunction(() => window.grass && window.grass.ready, null, { timeout: 300000 });
  await page.evaluate(() => window.grass.ready);
  return page;
}

// Sets the mode, lets two frames settle (the reference mode builds its buffer), times `n` frames.
async function webBlock(page, mode, n) {
  return page.evaluate(async ({ settings, n }) => {
    const g = window.grass;
    g.set(settings);
    await g.frames(3);
    g.frameTimes();
    await g.frames(n);
    return { times: g.frameTimes(), stats: g.stats() };
  }, { settings: MODES[mode], n });
}

async function benchWeb() {
  const server = await startServer('/');
  const browser = await launchBrowser(['--disable-gpu-vsync', '--disable-frame-rate-limit']);
  const results = [];
  try {
    for (const sc of scenarios) {
      if (sc === LAND || sc === WATER) continue;  // natively only: the page would fetch its maps from the bench's files
      const page = await openBenchPage(browser, server, settingsOf(sc, sc.modes[0]));
      const times = {}, stats = {};
      for (const m of sc.modes) {
        times[m] = [];
        // A short probe per mode sizes its blocks.
        const probe = await webBlock(page, m, 2);
        stats[m] = { n: blockFrames(median(probe.times)) };
      }
      await page.evaluate((w) => window.grass.frames(w), WARMUP);
      for (let r = 0; r < ROUNDS; ++r)
        for (const m of sc.modes) {
          const b = await webBlock(page, m, stats[m].n);
          times[m].push(...b.times);
          stats[m].last = b.stats;
        }
      await page.close();
      for (const m of sc.modes) {
        results.push(row('web', sc, m, times[m], stats[m].last));
        print(results[results.length - 1]);
      }
    }
    if (baselineDir && BASELINE.length) {
      const baseServer = await startServer('/', path.join(baselineDir, 'build/web'));
      try {
        results.push(...await benchWebBaseline(browser, server, baseServer));
      } finally {
        await baseServer.close();
      }
    }
    if (!only || only === 'walking') results.push(...await benchWebWalking(browser, server));
    if (!only || only === 'land') results.push(await benchWebLandLoad(browser, server));
    if (!only || only === 'auto') results.push(await benchWebAuto(browser, server));
    if (!only || only === 'elements') results.push(await benchWebElements(browser, server));
    if (!only || only === 'layer') results.push(await benchWebLayer(browser, server));
    if (only === 'floor') results.push(...await benchWebFloor(browser, server));
    // Count change: the longest of the two frames after it against the settled frames at the new count.
    if (only) return results;
    const page = await openBenchPage(browser, server, settingsOf(CHANGE, 'optimized'));
    const r = await page.evaluate(async ({ warmup, to }) => {
      const g = window.grass;
      await g.frames(warmup);
      g.frameTimes();
      await g.frames(8);
      const before = g.frameTimes();
      g.set({ bladeCount: to });
      await g.frames(12);
      return { before, after: g.frameTimes() };
    }, { warmup: WARMUP, to: CHANGE.changeTo });
    await page.close();
    results.push(changeResult('web', r.before, r.after));
  } finally {
    await browser.close();
    await server.close();
  }
  return results;
}

// <grass-meadow> (web/grass-meadow.js) on a page: two elements of half the area each against one
// of the full area, at the default settings with the clock frozen. Both layouts are on one page
// and blocks of frames alternate between them (the other layout hidden: it draws nothing). An
// element's frames are requestAnimationFrame ticks, each waited for until the GPU has drawn it
// (the element's benchmark attribute): a block's time over its frames is what a frame costs.
// A 4096 x 4096 16-bit heightmap handed to our page (grass.loadHeightmap): from the call to the land
// in use (fetched from the page's own server, decoded in the module), three fresh pages.
async function benchWebLandLoad(browser, server) {
  const served = path.join(ROOT, 'build/web/bench');
  fs.mkdirSync(served, { recursive: true });
  fs.copyFileSync(landFile('land-4096.png'), path.join(served, 'land-4096.png'));
  const loads = [], fetches = [];
  let land = null;
  try {
    for (let i = 0; i < 3; ++i) {
      const page = await openBenchPage(browser, server, { ui: false, bladeCount: 0, heightmapRange: '0,60', heightmapSize: 4096 });
      const r = await page.evaluate(async () => {
        // The fetch alone first (not cached), to tell the network's share from the module's.
        const f0 = performance.now();
        await (await fetch('bench/land-4096.png', { cache: 'no-store' })).arrayBuffer();
        const fetchMs = performance.now() - f0;
        const t0 = performance.now();
        const l = await window.grass.loadHeightmap('bench/land-4096.png');
        return { ms: performance.now() - t0, fetchMs, land: l };
      });
      await page.close();
      loads.push(r.ms);
      fetches.push(r.fetchMs);
      land = r.land;
    }
  } finally {
    fs.rmSync(served, { recursive: true, force: true });
  }
  const r = { target: 'web', kind: 'landLoad', size: `${land.width}x${land.height}`, loadMs: loads.map((v) => +v.toFixed(1)),
    loadMsMedian: +median(loads).toFixed(1), fetchMs: fetches.map((v) => +v.toFixed(1)), decodeMs: +land.loadMs.toFixed(1), cpuBytes: land.bytes };
  console.log(`web     4096 x 4096 heightmap: in use ${r.loadMs.join(', ')} ms after grass.loadHeightmap (median ${r.loadMsMedian}; ` +
    `its fetch alone ${r.fetchMs.join(', ')} ms; ` +
    `the last one's decode and placement ${r.decodeMs} ms); ${(r.cpuBytes / 1048576).toFixed(1)} MiB in the heap`);
  return r;
}

async function benchWebElements(browser, server) {
  const page = await browser.newPage({ viewport: { width: WIDTH, height: HEIGHT }, deviceScaleFactor: 1 });
  try {
    await page.goto(`${server.url}examples/embed-web/dynamic.html`);
    await page.waitForFunction(() => customElements.get('grass-meadow'), null, { timeout: 60000 });
    const r = await page.evaluate(async ({ w, h, rounds, frames }) => {
      document.body.replaceChildren();
      document.body.style.cssText = 'margin: 0; padding: 0; overflow: hidden';  // the two side by side, both in view
      const make = (width) => {
        const m = document.createElement('grass-meadow');
        m.loading = 'eager';
        m.setAttribute('benchmark', '');  // every frame waited for, as the page's benchmark=true
        m.style.cssText = `width: ${width}px; height: ${h}px; float: left`;
        return m;
      };
      const one = document.createElement('div'), two = document.createElement('div');
      one.append(make(w));
      two.append(make(w / 2), make(w / 2));
      two.style.display = 'none';
      document.body.append(one, two);
      const block = async (show, hide) => {
        hide.style.display = 'none';
        show.style.display = 'block';
        const m = show.lastElementChild;
        await m.frames(4);  // the other layout's observers have stopped it; this one has started
        for (const e of show.children) e.freeze(10);
        const f0 = m.stats().frame, t0 = performance.now();
        await m.frames(frames);
        return (performance.now() - t0) / (m.stats().frame - f0);
      };
      const times = { one: [], two: [] };
      for (let i = 0; i < rounds; ++i) {
        times.one.push(await block(one, two));
        times.two.push(await block(two, one));
      }
      return { times, one: one.firstElementChild.stats(), two: two.firstElementChild.stats() };
    }, { w: WIDTH, h: HEIGHT, rounds: quick ? 3 : 6, frames: quick ? 10 : 20 });
    const result = {
      target: 'web', kind: 'elements', oneMs: +median(r.times.one).toFixed(2), twoMs: +median(r.times.two).toFixed(2),
      blocks: r.times, renderer: r.one.renderer, bladesDrawn: { one: r.one.bladesDrawn, twoEach: r.two.bladesDrawn },
    };
    console.log(`web elements: one of ${WIDTH}x${HEIGHT} ${result.oneMs} ms a frame, two of ${WIDTH / 2}x${HEIGHT} ` +
      `${result.twoMs} ms (blocks: ${r.times.one.map((t) => t.toFixed(1)).join(' ')} / ${r.times.two.map((t) => t.toFixed(1)).join(' ')})`);
    return result;
  } finally {
    await page.close();
  }
}

// The three.js layer (web/grass-three.js) against <grass-meadow> on one page, at the same settings,
// size and camera: alternating blocks of frames, each frame a requestAnimationFrame tick waited for
// until the GPU has drawn it (the element's benchmark attribute; the layer's frame read back one
// pixel), the layer's frame being meadow.render() then renderer.render() of an empty scene.
const LAYER = { bladeCount: 250000, timeOfDay: 15, cloudCover: 0.2, renderScale: 1 };
async function benchWebLayer(browser, server) {
  const page = await browser.newPage({ viewport: { width: WIDTH + 20, height: HEIGHT * 2 + 40 }, deviceScaleFactor: 1 });
  try {
    await page.goto(`${server.url}examples/embed-three/index.html?still`);
    await page.waitForFunction(() => window.example, null, { timeout: 120000 });
    await page.addScriptTag({ type: 'module', content: "import '../../grass-meadow.js'; window.__elementDefined = true;" });
    await page.waitForFunction(() => window.__elementDefined && customElements.get('grass-meadow'), null, { timeout: 60000 });
    const r = await page.evaluate(async ({ w, h, rounds, frames, settings }) => {
      const { THREE, renderer, meadow: exampleLayer, MeadowLayer } = window.example;
      exampleLayer.dispose();
      document.body.replaceChildren();
      document.body.style.cssText = 'margin: 0; padding: 0';
      const canvas = renderer.domElement;
      canvas.style.cssText = `width: ${w}px; height: ${h}px; display: block`;
      renderer.setSize(w, h, false);
      const el = document.createElement('grass-meadow');
      el.loading = 'eager';
      el.setAttribute('benchmark', '');
      el.style.cssText = `width: ${w}px; height: ${h}px; display: block`;
      document.body.append(canvas, el);
      el.set(settings);
      await new Promise((res) => el.addEventListener('load', res, { once: true }));
      el.camera({ x: 0, z: 0, yaw: 0, pitch: -6 });
      await el.frames(4);
      el.freeze(10);
      const layer = await MeadowLayer.create(renderer, settings);
      const scene = new THREE.Scene();
      layer.applyLighting(scene);
      // The element's camera: its pose (the walker's eye) and its lens (60 degrees, 0.05 m to 6 km).
      const pose = el.camera();
      const camera = new THREE.PerspectiveCamera(60, w / h, 0.05, 6000);
      const yaw = pose.yaw * Math.PI / 180, pitch = pose.pitch * Math.PI / 180;
      camera.position.set(pose.x, pose.y, pose.z);
      camera.lookAt(pose.x + Math.cos(pitch) * Math.sin(yaw), pose.y + Math.sin(pitch), pose.z - Math.cos(pitch) * Math.cos(yaw));
      const gl = renderer.getContext(), px = new Uint8Array(4);
      const layerFrames = (n) => new Promise((res) => {
        let i = 0;
        const tick = () => {
          layer.render(camera, 10);
          renderer.render(scene, camera);
          gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
          if (++i < n) requestAnimationFrame(tick); else res();
        };
        requestAnimationFrame(tick);
      });
      const blockLayer = async () => {
        el.style.display = 'none';
        await layerFrames(4);
        const t0 = performance.now();
        await layerFrames(frames);
        return (performance.now() - t0) / frames;
      };
      const blockElement = async () => {
        el.style.display = 'block';
        await el.frames(4);
        const f0 = el.stats().frame, t0 = performance.now();
        await el.frames(frames);
        return (performance.now() - t0) / (el.stats().frame - f0);
      };
      const times = { layer: [], element: [] };
      for (let i = 0; i < rounds; ++i) {
        times.element.push(await blockElement());
        times.layer.push(await blockLayer());
      }
      const stats = el.stats();
      layer.dispose();
      return { times, renderer: stats.renderer, bladesDrawn: stats.bladesDrawn, sceneSize: [stats.sceneWidth, stats.sceneHeight] };
    }, { w: WIDTH, h: HEIGHT, rounds: quick ? 3 : 6, frames: quick ? 10 : 20, settings: LAYER });
    const layerMs = median(r.times.layer), elementMs = median(r.times.element);
    const result = { target: 'web', kind: 'layer', settings: LAYER, layerMs: +layerMs.toFixed(2), elementMs: +elementMs.toFixed(2),
      ratio: +(layerMs / elementMs).toFixed(3), blocks: r.times, renderer: r.renderer, bladesDrawn: r.bladesDrawn, sceneSize: r.sceneSize };
    console.log(`web three.js layer: ${result.layerMs} ms a frame against the element's ${result.elementMs} ms at ${WIDTH}x${HEIGHT}, ` +
      `${LAYER.bladeCount} blades: ${result.ratio}x (blocks: ${r.times.layer.map((t) => t.toFixed(1)).join(' ')} / ` +
      `${r.times.element.map((t) => t.toFixed(1)).join(' ')})`);
    return result;
  } finally {
    await page.close();
  }
}

// The meadow's floor at few blades (terrain.frag): an element of 640 x 360 at noon at its default
// view, at 100,000, 250,000 and 1,000,000 blades, in this build and (with --baseline DIR) that
// build's build/web: the share of grass-green pixels (green over red and blue by more than 25
// levels) in its lower third and its frame, in alternating rounds of fresh pages.
const FLOOR = { counts: [100000, 250000, 1000000], width: 640, height: 360, frames: quick ? 4 : 8 };
async function benchWebFloor(browser, server) {
  const builds = [['this', server]];
  let baseServer = null;
  if (baselineDir) {
    baseServer = await startServer('/', path.join(baselineDir, 'build/web'));
    builds.push(['baseline', baseServer]);
  }
  const out = {};
  try {
    for (let round = 0; round < (quick ? 1 : 2); ++round)
      for (const bladeCount of FLOOR.counts)
        for (const [name, srv] of builds) {
          const page = await browser.newPage({ viewport: { width: FLOOR.width + 40, height: FLOOR.height + 40 }, deviceScaleFactor: 1 });
          try {
            await page.goto(`${srv.url}examples/embed-web/dynamic.html`);
            await page.waitForFunction(() => customElements.get('grass-meadow') && document.getElementById('grid'), null, { timeout: 60000 });
            const r = await page.evaluate(async ({ bladeCount, w, h, frames }) => {
              document.getElementById('grid').replaceChildren();
              const m = document.createElement('grass-meadow');
              m.style.cssText = `width: ${w}px; height: ${h}px`;
              m.setAttribute('loading', 'eager');
              m.setAttribute('benchmark', '');
              m.setAttribute('time-of-day', '12');
              m.setAttribute('blade-count', String(bladeCount));
              document.getElementById('grid').append(m);
              await new Promise((res) => m.addEventListener('load', res, { once: true }));
              m.freeze(5);
              await m.frames(3);
              const f0 = m.stats().frame, t0 = performance.now();
              await m.frames(frames);
              const ms = (performance.now() - t0) / (m.stats().frame - f0);
              const c = await m.capture();
              let green = 0, n = 0;
              for (let y = Math.floor(c.height * 0.67); y < c.height; y++)
                for (let x = 0; x < c.width; x++, n++) {
                  const i = (y * c.width + x) * 4;
                  if (c.data[i + 1] - Math.max(c.data[i], c.data[i + 2]) > 25) green++;
                }
              return { ms, green: green / n };
            }, { bladeCount, w: FLOOR.width, h: FLOOR.height, frames: FLOOR.frames });
            const key = `${bladeCount}`;
            out[key] = out[key] || {};
            out[key][name] = out[key][name] || { ms: [], green: [] };
            out[key][name].ms.push(+r.ms.toFixed(1));
            out[key][name].green.push(+r.green.toFixed(3));
          } finally {
            await page.close();
          }
        }
  } finally {
    if (baseServer) await baseServer.close();
  }
  const results = [];
  const dense = out['1000000'].this.green;
  for (const bladeCount of FLOOR.counts) {
    const e = out[`${bladeCount}`];
    const r = { target: 'web', kind: 'floor', bladeCount, ms: e.this.ms, green: e.this.green, greenOfDense: +(median(e.this.green) / median(dense)).toFixed(3) };
    if (e.baseline) {
      r.baselineMs = e.baseline.ms;
      r.baselineGreen = e.baseline.green;
      r.frameRatio = +(median(e.this.ms) / median(e.baseline.ms)).toFixed(3);
    }
    console.log(`web floor, ${bladeCount} blades: green share ${e.this.green.join(', ')} (${r.greenOfDense}x that at 1,000,000), ` +
      `frame ${e.this.ms.join(', ')} ms` + (e.baseline ? `; baseline: green ${e.baseline.green.join(', ')}, frame ${e.baseline.ms.join(', ')} ms ` +
      `(this / baseline ${r.frameRatio}x)` : ''));
    results.push(r);
  }
  return results;
}

// The walking run: `frames` frames of scene::walkingPose, every one waited for.
async function benchWebWalking(browser, server) {
  const results = [];
  for (const bladeCount of WALK.counts) {
    const page = await browser.newPage({ viewport: { width: WALK.width, height: WALK.height }, deviceScaleFactor: 1 });
    await page.goto(`${server.url}?probe=false&benchmark=true&cameraPath=walk&ui=false&bladeCount=${bladeCount}`);
    await page.waitForFunction(() => window.grass && window.grass.ready, null, { timeout: 300000 });
    const r = await page.evaluate(async ({ warmup, frames }) => {
      const g = window.grass;
      await g.frames(warmup);
      g.frameTimes();
      const start = g.camera();
      await g.frames(frames);
      return { times: g.frameTimes(), start, end: g.camera(), stats: g.stats() };
    }, { warmup: WARMUP, frames: WALK.frames });
    await page.close();
    results.push(walkResult('web', bladeCount, r.times, r.end.x - r.start.x, r.stats));
  }
  return results;
}

// renderScale=auto along the bench camera path (see AUTO).
async function benchWebAuto(browser, server) {
  const page = await openBenchPage(browser, server, { ui: false, quality: AUTO.quality, bladeCount: AUTO.bladeCount }, AUTO);
  const r = await page.evaluate(async ({ ends, settle, frames, warmup }) => {
    const g = window.grass;
    g.set({ renderScale: 'auto' });
    await g.frames(1);
    const range = g.stats().autoScaleRange;
    const level = { name: g.settings().quality, minAutoScale: range[0], renderScale: range[1] };
    const med = (a) => { const s = [...a].sort((x, y) => x - y); return s[Math.floor((s.length - 1) / 2)]; };
    const at = async (scale) => {
      g.set({ renderScale: scale });
      await g.frames(warmup);
      g.frameTimes();
      await g.frames(ends);
      return med(g.frameTimes());
    };
    const top = await at(level.renderScale), bottom = await at(level.minAutoScale);
    const target = Math.sqrt(top * bottom);
    g.set({ renderScale: 'auto', targetFrameMs: target });
    await g.frames(settle);
    const before = g.stats();
    g.frameTimes();
    await g.frames(frames);
    return { level, top, bottom, target, times: g.frameTimes(), before, after: g.stats() };
  }, { ...AUTO, warmup: WARMUP });
  await page.close();
  return autoResult('web', r.level, r.top, r.bottom, r.target, r.times, r.before, r.after);
}

function autoResult(targetName, level, top, bottom, targetMs, times, before, after) {
  const within = times.filter((t) => Math.abs(t - targetMs) <= 0.2 * targetMs).length / times.length;
  const a = { target: targetName, kind: 'autoScale', quality: level.name, width: AUTO.width, height: AUTO.height,
    scaleRange: [level.minAutoScale, level.renderScale], frameMsAtTop: +top.toFixed(2), frameMsAtBottom: +bottom.toFixed(2),
    targetFrameMs: +targetMs.toFixed(2), frames: times.length, frameMsMedian: +median(times).toFixed(2),
    withinShare: +within.toFixed(3), scaleChanges: after.autoScaleChanges - before.autoScaleChanges,
    scaleBefore: before.renderScale, scaleAfter: after.renderScale };
  console.log(`${a.target.padEnd(7)} renderScale=auto (${a.quality}, scale ${a.scaleRange.join('..')}): ${a.frameMsAtTop} ms at the top, ` +
    `${a.frameMsAtBottom} ms at the bottom, target ${a.targetFrameMs} ms; ${(a.withinShare * 100).toFixed(1)} % of ${a.frames} frames ` +
    `within 20 % of it (median ${a.frameMsMedian} ms), scale ${a.scaleBefore} -> ${a.scaleAfter}, ${a.scaleChanges} changes`);
  return a;
}

// `stats`: the last frame's; its blade cache counts cover the whole run (the walk's time is its
// frames at 60 a second: 0.2 m a frame at 12 m/s).
function walkResult(targetName, bladeCount, times, metres, stats) {
  const w = { target: targetName, kind: 'walking', mode: 'optimized', bladeCount, width: WALK.width, height: WALK.height,
    frames: times.length, metres: +metres.toFixed(1), frameMsMedian: +median(times).toFixed(2),
    frameMsP99: +p99(times).toFixed(2), frameMsMax: +Math.max(...times).toFixed(2) };
  w.maxToMedian = +(w.frameMsMax / w.frameMsMedian).toFixed(2);
  const c = stats?.bladeCache;
  if (c) {
    const seconds = (WARMUP + times.length) / 60;
    w.cacheMiB = +(c.bytesUsed / 1048576).toFixed(1);
    w.cacheBuildsPerSecond = +(c.builds / seconds).toFixed(1);
    w.cacheRecordsPerSecond = Math.round(c.recordsBuilt / seconds);
    w.cacheEvictions = c.evictions;
  }
  console.log(`${w.target.padEnd(7)} walking ${String(bladeCount).padStart(8)} blades, ${w.frames} frames over ${w.metres} m at ` +
    `${w.width}x${w.height}: median ${w.frameMsMedian} ms, p99 ${w.frameMsP99} ms, longest ${w.frameMsMax} ms (${w.maxToMedian}x the median)` +
    (c ? `; blade cache ${w.cacheMiB} MiB, ${w.cacheBuildsPerSecond} tile builds (${w.cacheRecordsPerSecond} blades) a walked second, ${c.evictions} evictions` : ''));
  return w;
}

// --- native -------------------------------------------------------------------------------------------
function runNative(settings, frames, extra = [], { path: cameraPath = '--camera-path', width = WIDTH, height = HEIGHT, root = ROOT } = {}) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'grass-bench-'));
  const stats = path.join(dir, 'stats.json');
  const a = ['-a', '-s', `-screen 0 ${WIDTH}x${HEIGHT}x24`, path.join(root, 'build/native/grass'), '--benchmark',
    cameraPath, '--width', String(width), '--height', String(height), '--frames', String(frames), '--stats', stats,
    ...Object.entries(settings).flatMap(([k, v]) => ['--set', `${k}=${v}`]), ...extra];
  return new Promise((resolve, reject) => {
    execFile('xvfb-run', a, { timeout: 900000 }, (err, stdout, stderr) => {
      if (err) return reject(new Error(`native benchmark failed: ${stderr || err.message}`));
      const s = JSON.parse(fs.readFileSync(stats, 'utf8'));
      fs.rmSync(dir, { recursive: true, force: true });
      resolve(s);
    });
  });
}

async function benchNativeWalking() {
  const results = [];
  for (const bladeCount of WALK.counts) {
    const s = await runNative({ ui: false, bladeCount }, WARMUP + WALK.frames, [], { path: '--walk-path', width: WALK.width, height: WALK.height });
    const times = s.frameTimes.slice(WARMUP - 1);
    results.push(walkResult('native', bladeCount, times, (times.length * 12) / 60, s));
  }
  return results;
}

async function benchNativeAuto() {
  // The level's range, as one frame with renderScale=auto reports it.
  const size = { width: AUTO.width, height: AUTO.height };
  const base = { ui: false, quality: AUTO.quality, bladeCount: AUTO.bladeCount };
  const first = await runNative({ ...base, renderScale: 'auto' }, 1, [], size);
  const level = { name: 'custom', minAutoScale: first.autoScaleRange[0], renderScale: first.autoScaleRange[1] };
  const at = async (scale) => median((await runNative({ ...base, renderScale: scale },
    WARMUP + AUTO.ends, [], size)).frameTimes.slice(WARMUP - 1));
  const top = await at(level.renderScale), bottom = await at(level.minAutoScale);
  const target = Math.sqrt(top * bottom);
  // The stats of the frame before the counted ones are not written natively: the changes counted are
  // those of the whole run, settling included.
  const s = await runNative({ ...base, renderScale: 'auto', targetFrameMs: target },
    WARMUP + AUTO.settle + AUTO.frames, [], size);
  const times = s.frameTimes.slice(WARMUP - 1 + AUTO.settle);
  return autoResult('native', level, top, bottom, target, times, { autoScaleChanges: 0, renderScale: level.renderScale }, s);
}

async function benchNative() {
  const results = [];
  for (const sc of scenarios) {
    const times = {}, stats = {}, n = {};
    for (const m of sc.modes) {
      const probe = await runNative(settingsOf(sc, m), WARMUP + 2, MODE_ARGS[m] || []);
      n[m] = blockFrames(median(probe.frameTimes.slice(-2)));
      times[m] = [];
    }
    for (let r = 0; r < ROUNDS; ++r)
      for (const m of sc.modes) {
        const s = await runNative(settingsOf(sc, m), WARMUP + n[m], MODE_ARGS[m] || []);
        times[m].push(...s.frameTimes.slice(WARMUP - 1));  // interval i: frame i start to frame i+1 start
        stats[m] = s;
      }
    for (const m of sc.modes) {
      results.push(row('native', sc, m, times[m], stats[m]));
      print(results[results.length - 1]);
    }
  }
  if (baselineDir && BASELINE.length) results.push(...await benchNativeBaseline());
  if (!only || only === 'walking') results.push(...await benchNativeWalking());
  if (!only || only === 'auto') results.push(await benchNativeAuto());
  if (!only || only === 'land') results.push(await benchNativeLandLoad(), await benchNativeClearingCost());
  if (only) return results;
  const at = WARMUP + 8;
  const s = await runNative(settingsOf(CHANGE, 'optimized'), at + 12, ['--change-at', String(at), `bladeCount=${CHANGE.changeTo}`]);
  // frameTimes[i] spans frame i to i+1; frame `at` applies the change.
  results.push(changeResult('native', s.frameTimes.slice(WARMUP, at), s.frameTimes.slice(at)));
  return results;
}

// How long a 4096 x 4096 16-bit heightmap takes from its bytes to a land in use (decode, shrink
// check, placement: Meadow::landJson's loadMs), three runs, and the memory it takes.
async function benchNativeLandLoad() {
  const loads = [];
  let land = null;
  for (let i = 0; i < 3; ++i) {
    const s = await runNative({ ui: false, bladeCount: 0, heightmap: landFile('land-4096.png'), heightmapRange: '0,60', heightmapSize: 4096 }, 2);
    loads.push(s.land.loadMs);
    land = s.land;
  }
  const r = { target: 'native', kind: 'landLoad', size: `${land.width}x${land.height}`, loadMs: loads.map((v) => +v.toFixed(1)),
    loadMsMedian: +median(loads).toFixed(1), cpuBytes: land.bytes };
  console.log(`native  4096 x 4096 heightmap: in use after ${r.loadMs.join(', ')} ms (median ${r.loadMsMedian}); ` +
    `${(r.cpuBytes / 1048576).toFixed(1)} MiB kept on the CPU`);
  return r;
}

// What a clearing costs in the frame it is added (its rectangle of the growth window rasterised):
// on the land of 'land=on' (a grass map, 20 clearings), a circle of 2 m added 6 m ahead of the
// camera at six frames; each such frame's time against the median of the 8 frames before it.
async function benchNativeClearingCost() {
  const at = [WARMUP + 10, WARMUP + 20, WARMUP + 30, WARMUP + 40, WARMUP + 50, WARMUP + 60];
  const s = await runNative(settingsOf(LAND, 'land=on'), WARMUP + 70, [...MODE_ARGS['land=on'], ...at.flatMap((n) => ['--clear-at', String(n)])]);
  // frameTimes[i] spans frame i to i+1 (the clearing is added before frame n is drawn).
  const ratios = at.map((n) => s.frameTimes[n] / median(s.frameTimes.slice(n - 8, n)));
  const r = { target: 'native', kind: 'clearingCost', frames: at, ratios: ratios.map((v) => +v.toFixed(3)),
    ratioMedian: +median(ratios).toFixed(3), ratioMax: +Math.max(...ratios).toFixed(3) };
  console.log(`native  a clearing added: its frame ${r.ratios.join(', ')} x the 8 before (median ${r.ratioMedian}, most ${r.ratioMax})`);
  return r;
}

function changeResult(targetName, before, after) {
  const settled = median(after.slice(4));
  const longest = Math.max(...after.slice(0, 2));
  const c = { target: targetName, kind: 'countChange', mode: 'optimized', from: CHANGE.bladeCount, to: CHANGE.changeTo,
    terrainSize: CHANGE.terrainSize, frameMsMedianBefore: +median(before).toFixed(2),
    frameMsMedianAfter: +settled.toFixed(2), longestFrameMsAfterChange: +longest.toFixed(2),
    ratioToSettled: +(longest / settled).toFixed(2) };
  console.log(`${c.target.padEnd(7)} bladeCount ${c.from} -> ${c.to}: median ${c.frameMsMedianBefore} ms before, ` +
    `${c.frameMsMedianAfter} ms settled after; longest of the 2 frames after the change ${c.longestFrameMsAfterChange} ms ` +
    `(${c.ratioToSettled}x a settled frame)`);
  return c;
}

// --- against an earlier build (--baseline) ---------------------------------------------------------------
// Mode 'baseline' (the earlier build, at the scenario's count with its own defaults) and the
// scenario's modes (this build), each block in a fresh page or process so that no other page draws
// while one is timed. Settings the earlier build lacks are left out of its run.
const modesWithBaseline = (sc) => ['baseline', ...sc.modes];
const baselineSettings = (sc) => {
  const settings = settingsOf(sc, sc.modes[0]);
  for (const m of sc.modes) for (const k of Object.keys(MODES[m])) delete settings[k];
  return settings;
};
async function benchWebBaseline(browser, server, baseServer) {
  const results = [];
  for (const sc of BASELINE) {
    if (sc === LAND) continue;
    const times = {}, stats = {};
    const modes = modesWithBaseline(sc);
    for (const m of modes) times[m] = [];
    for (let r = 0; r < ROUNDS; ++r)
      for (const m of modes) {
        const settings = m === 'baseline' ? baselineSettings(sc) : settingsOf(sc, m);
        const page = await openBenchPage(browser, m === 'baseline' ? baseServer : server, settings);
        const probe = await webBlock(page, m === 'baseline' ? 'optimized' : m, 2);
        await page.evaluate((w) => window.grass.frames(w), WARMUP);
        const b = await webBlock(page, m === 'baseline' ? 'optimized' : m, blockFrames(median(probe.times)));
        await page.close();
        times[m].push(...b.times);
        stats[m] = b.stats;
      }
    for (const m of modes) {
      results.push({ ...row('web', sc, m, times[m], stats[m]), kind: 'baseline' });
      print(results[results.length - 1]);
    }
  }
  return results;
}

async function benchNativeBaseline() {
  const results = [];
  for (const sc of BASELINE) {
    const times = {}, stats = {};
    const modes = modesWithBaseline(sc);
    for (const m of modes) times[m] = [];
    const n = blockFrames(median((await runNative(settingsOf(sc, sc.modes[sc.modes.length - 1]), WARMUP + 2)).frameTimes.slice(-2)));
    for (let r = 0; r < ROUNDS + 1; ++r)
      for (const m of modes) {
        const settings = m === 'baseline' ? baselineSettings(sc) : settingsOf(sc, m);
        const s = await runNative(settings, WARMUP + n, m === 'baseline' ? [] : MODE_ARGS[m] || [], { root: m === 'baseline' ? baselineDir : ROOT });
        times[m].push(...s.frameTimes.slice(WARMUP - 1));
        stats[m] = s;
      }
    for (const m of modes) {
      results.push({ ...row('native', sc, m, times[m], stats[m]), kind: 'baseline' });
      print(results[results.length - 1]);
    }
  }
  return results;
}

// --- output -------------------------------------------------------------------------------------------
function fmtGpu(g) {
  if (!g) return '-';
  return Object.entries(g).map(([k, v]) => `${k} ${v === null ? '-' : v.toFixed(1)}`).join(', ');
}

let headerShown = false;
function print(r) {
  if (!headerShown) {
    console.log('target  mode           blades  field shadows  median ms  p95 ms frames  blades drawn   vertices B/blade  GPU ms by pass');
    headerShown = true;
  }
  console.log(`${r.target.padEnd(7)} ${r.mode.padEnd(13)} ${String(r.bladeCount).padStart(8)} ${String(r.terrainSize).padStart(5)} ${String(r.shadows).padEnd(7)}` +
    ` ${r.frameMsMedian.toFixed(1).padStart(9)} ${r.frameMsP95.toFixed(1).padStart(7)} ${String(r.frames).padStart(6)}` +
    ` ${String(r.bladesDrawn).padStart(13)} ${String(r.verticesDrawn).padStart(10)} ${String(r.bytesPerBlade).padStart(7)}  ${fmtGpu(r.gpuMs)}`);
}

function ratios(results) {
  const el = results.find((r) => r.kind === 'elements');
  if (el) console.log(`web: two <grass-meadow> of half the area / one of the full area: ${(el.twoMs / el.oneMs).toFixed(2)}x ` +
    `(${el.oneMs} -> ${el.twoMs} ms a frame)`);
  for (const t of ['web', 'native']) {
    const get = (mode, n, shadows = true) => results.find((r) => r.target === t && r.mode === mode && r.bladeCount === n && r.shadows === shadows);
    const ref = get('reference', 1000000), optim = get('optimized', 1000000), big = get('optimized', 16000000);
    if (ref && optim) console.log(`${t}: reference / optimized at 1,000,000 blades with shadows: ${(ref.frameMsMedian / optim.frameMsMedian).toFixed(2)}x`);
    if (big && optim) console.log(`${t}: optimized 16,000,000 (400 m) / 1,000,000 (100 m): ${(big.frameMsMedian / optim.frameMsMedian).toFixed(2)}x`);
    const image = (m) => results.find((r) => r.target === t && r.mode === m && r.bladeCount === IMAGE.bladeCount);
    const base = image('aa=off');
    if (base)
      console.log(`${t}: image modes at ${IMAGE.bladeCount} blades, median frame / aa=off: ` +
        IMAGE.modes.filter(image).map((m) => `${m} ${(image(m).frameMsMedian / base.frameMsMedian).toFixed(2)}x`).join(', '));
    for (const [a, b] of [['cascades=1', 'cascades=3'], ['trampling=off', 'trampling=on']]) {
      const ra = get(a, 350000), rb = get(b, 350000);
      if (ra && rb) console.log(`${t}: ${b} / ${a} at 350,000 blades: ${(rb.frameMsMedian / ra.frameMsMedian).toFixed(2)}x` +
        ` (shadow pass ${ra.gpuMs?.shadow ?? '-'} -> ${rb.gpuMs?.shadow ?? '-'} ms)`);
    }
    const few = get('blades=1M', 1000000), most = get('blades=16.7M', 16777216);
    if (few && most) console.log(`${t}: 16,777,216 / 1,000,000 blades on the same 100 m field: ${(most.frameMsMedian / few.frameMsMedian).toFixed(2)}x` +
      ` (instances ${few.instancesDrawn} -> ${most.instancesDrawn})`);
    const lookOff = get('look=off', 250000), lookOn = get('look=on', 250000);
    if (lookOff && lookOn) console.log(`${t}: look=on / look=off at 250,000 blades: ${(lookOn.frameMsMedian / lookOff.frameMsMedian).toFixed(2)}x` +
      ` (G-buffer ${lookOff.gpuMs?.gbuffer ?? '-'} -> ${lookOn.gpuMs?.gbuffer ?? '-'} ms, lighting ${lookOff.gpuMs?.lighting ?? '-'} -> ${lookOn.gpuMs?.lighting ?? '-'} ms)`);
    for (const sc of PASSES) {
      const old = get('passes=legacy', sc.bladeCount), now = get('passes=new', sc.bladeCount);
      const pass = (r, k) => (r.gpuMs?.[k] == null ? '-' : r.gpuMs[k].toFixed(1));
      if (old && now) console.log(`${t}: passes new / legacy at ${sc.bladeCount.toLocaleString('en')} blades: ` +
        `${(now.frameMsMedian / old.frameMsMedian).toFixed(2)}x (${old.frameMsMedian} -> ${now.frameMsMedian} ms; ` +
        ['lighting', 'post', 'ui'].map((k) => `${k} ${pass(old, k)} -> ${pass(now, k)} ms`).join(', ') + ')');
    }
    for (const sc of CACHE) {
      const base = (m) => results.find((r) => r.target === t && r.kind === 'baseline' && r.mode === m && r.bladeCount === sc.bladeCount);
      const b = base('baseline'), bOff = base('cache=off'), bOn = base('cache=on');
      const pass = (r, k) => (r.gpuMs?.[k] == null ? '-' : r.gpuMs[k].toFixed(1));
      if (b && bOn && bOff) console.log(`${t}: this build / the baseline at ${sc.bladeCount.toLocaleString('en')} blades: ` +
        `cache on ${(bOn.frameMsMedian / b.frameMsMedian).toFixed(2)}x, cache off ${(bOff.frameMsMedian / b.frameMsMedian).toFixed(2)}x ` +
        `(${b.frameMsMedian} -> ${bOn.frameMsMedian} / ${bOff.frameMsMedian} ms; ` +
        ['shadow', 'gbuffer', 'lighting', 'post'].map((k) => `${k} ${pass(b, k)} -> ${pass(bOn, k)}`).join(', ') +
        `; cpu ${b.cpuMs?.toFixed(1) ?? '-'} -> ${bOn.cpuMs?.toFixed(1) ?? '-'} ms)`);
    }
    for (const sc of SKY) {
      const base = (m) => results.find((r) => r.target === t && r.kind === 'baseline' && r.mode === m && r.bladeCount === sc.bladeCount);
      const b = base('baseline'), bOff = base('weather=off'), bOn = base('weather=on');
      const pass = (r, k) => (r.gpuMs?.[k] == null ? '-' : r.gpuMs[k].toFixed(1));
      if (b && bOn && bOff) console.log(`${t}: the sky against the baseline at ${sc.bladeCount.toLocaleString('en')} blades: ` +
        `weather on ${(bOn.frameMsMedian / b.frameMsMedian).toFixed(2)}x, off ${(bOff.frameMsMedian / b.frameMsMedian).toFixed(2)}x ` +
        `(${b.frameMsMedian} -> ${bOn.frameMsMedian} / ${bOff.frameMsMedian} ms; ` +
        ['shadow', 'gbuffer', 'lighting', 'post'].map((k) => `${k} ${pass(b, k)} -> ${pass(bOn, k)}`).join(', ') + ')');
    }
    for (const sc of CACHE) {
      const off = get('cache=off', sc.bladeCount), on = get('cache=on', sc.bladeCount);
      const pass = (r, k) => (r.gpuMs?.[k] == null ? '-' : r.gpuMs[k].toFixed(1));
      if (off && on) console.log(`${t}: blade cache on / off at ${sc.bladeCount.toLocaleString('en')} blades: ` +
        `${(on.frameMsMedian / off.frameMsMedian).toFixed(2)}x (${off.frameMsMedian} -> ${on.frameMsMedian} ms; ` +
        ['shadow', 'gbuffer', 'lighting', 'post'].map((k) => `${k} ${pass(off, k)} -> ${pass(on, k)} ms`).join(', ') +
        `; cpu ${off.cpuMs?.toFixed(1) ?? '-'} -> ${on.cpuMs?.toFixed(1) ?? '-'} ms; cache ${((on.bladeCache?.bytesUsed ?? 0) / 1048576).toFixed(1)} MiB)`);
    }
    // frame = fixed + pixels * scale^2, through the scales 1 and 0.25.
    const s1 = get('scale=1', 0), s05 = get('scale=0.5', 0), s025 = get('scale=0.25', 0);
    if (s1 && s025) {
      const perPixels = (s1.frameMsMedian - s025.frameMsMedian) / (1 - 0.0625);
      const fixed = s1.frameMsMedian - perPixels;
      const pass = (r, k) => (r?.gpuMs?.[k] == null ? '-' : r.gpuMs[k].toFixed(1));
      console.log(`${t}: 0 blades at scale 1 / 0.5 / 0.25: ${s1.frameMsMedian} / ${s05?.frameMsMedian ?? '-'} / ${s025.frameMsMedian} ms: ` +
        `fixed ${fixed.toFixed(1)} ms (${(100 * fixed / s1.frameMsMedian).toFixed(0)} %), pixels ${perPixels.toFixed(1)} ms at scale 1; ` +
        'G-buffer ' + [s1, s05, s025].map((r) => pass(r, 'gbuffer')).join(' / ') + ' ms, shadow ' +
        [s1, s05, s025].map((r) => pass(r, 'shadow')).join(' / ') + ' ms, vertices ' + s1.verticesDrawn);
    }
  }
}

const results = [];
console.log(`Benchmark at ${WIDTH}x${HEIGHT}; ${os.cpus().length} CPU cores (${os.cpus()[0]?.model ?? 'unknown CPU'})`);
if (target === 'web' || target === 'both') results.push(...await benchWeb());
if (target === 'native' || target === 'both') results.push(...await benchNative());
if ((target === 'web' || target === 'both') && (only === null || only === 'startup')) {
  // Time to first frame: fresh contexts, default settings, the start-up probe on.
  const s = await measureStartup({ runs: quick ? 3 : 5, width: WIDTH, height: HEIGHT });
  console.log(`web start-up: runtime up ${s.runtimeMsMedian} ms, first frame ${s.firstFrameMsMedian} ms ` +
    `(runs: ${s.firstFrameMs.join(', ')}), probe done ${s.probedMsMedian} ms; grass.wasm ${s.wasmBytes} bytes`);
  results.push(s);
}
console.log();
ratios(results);
fs.mkdirSync(path.dirname(outFile), { recursive: true });
fs.writeFileSync(outFile, JSON.stringify(results, null, 2) + '\n');
console.log(`wrote ${path.relative(ROOT, outFile)}`);
