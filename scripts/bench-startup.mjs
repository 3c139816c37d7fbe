// Time to first frame in the browser: fresh browser contexts (no cache), the page loaded from the
// local static server, timed from navigation start to the first frame drawn (window.grass.timing:
// the start's picture), to the full meadow (timing().meadowMs; a build without a progressive start
// has its first frame for both), and to the end of the start-up probe. Part of `npm run bench`; alone:
//   node scripts/bench-startup.mjs [--runs 5] [--params shaders=eager] [--dir build/web]
// --dir serves another build of the page (to compare builds in one run); --params adds URL
// parameters. Each run also reports the page's start-up stages (timing().stages: milliseconds
// from navigation to the start of each stage).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchBrowser, startServer, WEB_DIR } from '../tests/lib/harness.mjs';

const median = (a) => { const s = [...a].sort((x, y) => x - y); return s[Math.floor((s.length - 1) / 2)]; };

export async function measureStartup({ runs = 5, width = 1280, height = 720, params = '', dir = WEB_DIR } = {}) {
  const server = await startServer('/', dir);
  const browser = await launchBrowser();
  const first = [], meadow = [], probed = [], runtime = [], stages = [];
  let probe = null, programs = null;
  try {
    for (let i = 0; i < runs; ++i) {
      const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor: 1 });
      const page = await context.newPage();
      await page.goto(server.url + (params ? '?' + params : ''));
      await page.waitForFunction(() => window.grass && window.grass.ready, null, { timeout: 120000 });
      await page.evaluate(() => window.grass.ready);
      await page.evaluate(() => window.grass.meadowReady);
      probe = await page.evaluate(() => window.grass.probed);
      const t = await page.evaluate(() => ({ ...window.grass.timing(), now: performance.now() }));
      programs = await page.evaluate(() => window.grass.stats().programsCompiled);
      first.push(t.firstFrameMs);
      meadow.push(t.meadowMs ?? t.firstFrameMs);
      runtime.push(t.runtimeMs);
      probed.push(t.now);
      if (t.stages) stages.push(Object.fromEntries(Object.entries(t.stages).map(([k, v]) => [k, +v.toFixed(0)])));
      await context.close();
    }
  } finally {
    await browser.close();
    await server.close();
  }
  const wasmBytes = fs.statSync(path.join(dir, 'grass.wasm')).size;
  const jsBytes = fs.statSync(path.join(dir, 'grass.js')).size;
  return { kind: 'startup', width, height, runs, params, firstFrameMsMedian: +median(first).toFixed(0),
    firstFrameMs: first.map((v) => +v.toFixed(0)), meadowMsMedian: +median(meadow).toFixed(0), meadowMs: meadow.map((v) => +v.toFixed(0)), runtimeMsMedian: +median(runtime).toFixed(0), probedMsMedian: +median(probed).toFixed(0), lastProbe: probe,
    programsCompiled: programs, stages, wasmBytes, jsBytes };
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const arg = (name, fallback) => { const i = process.argv.indexOf(name); return i > 0 ? process.argv[i + 1] : fallback; };
  const r = await measureStartup({ runs: Number(arg('--runs', 5)), params: arg('--params', ''),
    dir: path.resolve(arg('--dir', WEB_DIR)) });
  console.log(JSON.stringify(r, null, 2));
}
