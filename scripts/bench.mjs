// The benchmark: each scenario renders at 1280x720 along a fixed camera path over the default
// terrain, discards warm-up frames, and times frames that each wait until they are drawn (a 1-pixel
// readback in the browser, glFinish natively), so a software GPU cannot queue frames and fake the
// timings. Browser: headless Chromium with ANGLE on GL/EGL, vsync and the frame cap lifted.
//   node scripts/bench.mjs [--target web|native|both] [--quick] [--out build/bench/bench.json]
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { execFile } from 'node:child_process';
import { launchBrowser, startServer, ROOT } from '../tests/lib/harness.mjs';

const args = process.argv.slice(2);
const opt = (name, def) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : def; };
const target = opt('--target', 'both');
const quick = args.includes('--quick');
const outFile = path.resolve(ROOT, opt('--out', 'build/bench/bench.json'));
const WIDTH = 1280, HEIGHT = 720;
const WARMUP = quick ? 2 : 5;
const MAX_FRAMES = quick ? 8 : 40;
const MAX_SECONDS = quick ? 6 : 25;  // per scenario, after warm-up (at least 5 frames are timed)

// The scenarios: blade counts with shadows on and off.
const COUNTS = quick ? [0, 20000, 350000] : [0, 20000, 350000, 1000000];
const scenarios = [];
for (const shadows of [true, false]) for (const bladeCount of COUNTS) scenarios.push({ bladeCount, shadows });

function summarize(times) {
  const s = [...times].sort((a, b) => a - b);
  const q = (p) => s[Math.min(s.length - 1, Math.floor(p * (s.length - 1) + 0.5))];
  return { frameMsMedian: +q(0.5).toFixed(2), frameMsP95: +q(0.95).toFixed(2), frames: s.length };
}

async function benchWeb() {
  const server = await startServer('/');
  const browser = await launchBrowser(['--disable-gpu-vsync', '--disable-frame-rate-limit']);
  const results = [];
  try {
    for (const sc of scenarios) {
      const page = await browser.newPage({ viewport: { width: WIDTH, height: HEIGHT }, deviceScaleFactor: 1 });
      const q = `probe=false&benchmark=true&cameraPath=bench&ui=false&bladeCount=${sc.bladeCount}&shadows=${sc.shadows}`;
      await page.goto(`${server.url}?${q}`);
      await page.waitForFunction(() => window.grass && window.grass.ready, null, { timeout: 120000 });
      const r = await page.evaluate(async ({ warmup, maxFrames, maxSeconds }) => {
        const g = window.grass;
        await g.ready;
        await g.frames(warmup);
        g.frameTimes();  // forget the warm-up
        const t0 = performance.now();
        let n = 0;
        while (n < maxFrames && (n < 5 || performance.now() - t0 < maxSeconds * 1000)) { await g.frames(1); ++n; }
        return { times: g.frameTimes(), stats: g.stats() };
      }, { warmup: WARMUP, maxFrames: MAX_FRAMES, maxSeconds: MAX_SECONDS });
      await page.close();
      results.push(row('web', sc, r.times, r.stats));
      print(results[results.length - 1]);
    }
  } finally {
    await browser.close();
    await server.close();
  }
  return results;
}

function runNative(sc) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'grass-bench-'));
  const stats = path.join(dir, 'stats.json');
  // Native runs a fixed number of frames; pick it from a first short run's frame time.
  return new Promise((resolve, reject) => {
    const frames = sc.frames;
    const a = ['-a', '-s', `-screen 0 ${WIDTH}x${HEIGHT}x24`, path.join(ROOT, 'build/native/grass'), '--benchmark',
      '--camera-path', '--width', String(WIDTH), '--height', String(HEIGHT), '--frames', String(frames),
      '--stats', stats, '--set', 'ui=false', '--set', `bladeCount=${sc.bladeCount}`, '--set', `shadows=${sc.shadows}`];
    execFile('xvfb-run', a, { timeout: 600000 }, (err, stdout, stderr) => {
      if (err) return reject(new Error(`native benchmark failed: ${stderr || err.message}`));
      const s = JSON.parse(fs.readFileSync(stats, 'utf8'));
      fs.rmSync(dir, { recursive: true, force: true });
      resolve(s);
    });
  });
}

async function benchNative() {
  const results = [];
  for (const sc of scenarios) {
    const probe = await runNative({ ...sc, frames: WARMUP + 3 });
    const per = Math.max(...probe.frameTimes.slice(-2), 1);
    const frames = Math.max(5, Math.min(MAX_FRAMES, Math.floor((MAX_SECONDS * 1000) / per)));
    const s = await runNative({ ...sc, frames: WARMUP + frames });
    const times = s.frameTimes.slice(WARMUP - 1);  // frame i's time is measured at frame i+1's start
    results.push(row('native', sc, times, s));
    print(results[results.length - 1]);
  }
  return results;
}

function row(targetName, sc, times, stats) {
  return {
    target: targetName,
    mode: 'reference',
    bladeCount: sc.bladeCount,
    terrainSize: 100,
    shadows: sc.shadows,
    ...summarize(times),
    gpuMs: stats.gpuMs ?? null,
    bladesDrawn: stats.bladeCount,
    instancesDrawn: stats.instancesDrawn,
    verticesDrawn: stats.verticesDrawn,
    bytesPerBlade: stats.bytesPerBlade,
    renderer: stats.renderer,
  };
}

function fmtGpu(g) {
  if (!g) return '-';
  return Object.entries(g).map(([k, v]) => `${k} ${v === null ? '-' : v.toFixed(1)}`).join(', ');
}

let headerShown = false;
function print(r) {
  if (!headerShown) {
    console.log('target  mode       blades     shadows  median ms  p95 ms  frames  instances   vertices     GPU ms by pass');
    headerShown = true;
  }
  console.log(`${r.target.padEnd(7)} ${r.mode.padEnd(10)} ${String(r.bladeCount).padStart(9)}  ${String(r.shadows).padEnd(7)}` +
    ` ${r.frameMsMedian.toFixed(1).padStart(9)} ${r.frameMsP95.toFixed(1).padStart(7)} ${String(r.frames).padStart(7)}` +
    ` ${String(r.instancesDrawn).padStart(10)} ${String(r.verticesDrawn).padStart(10)}   ${fmtGpu(r.gpuMs)}`);
}

const results = [];
console.log(`Benchmark at ${WIDTH}x${HEIGHT}; ${os.cpus().length} CPU cores (${os.cpus()[0]?.model ?? 'unknown CPU'})`);
if (target === 'web' || target === 'both') results.push(...await benchWeb());
if (target === 'native' || target === 'both') results.push(...await benchNative());
fs.mkdirSync(path.dirname(outFile), { recursive: true });
fs.writeFileSync(outFile, JSON.stringify(results, null, 2) + '\n');
console.log(`\nwrote ${path.relative(ROOT, outFile)}`);
