// Time to first frame in the browser: fresh browser contexts (no cache), the page loaded from the
// local static server, timed from navigation start to the first frame drawn (window.grass.timing),
// and to the end of the start-up probe. Part of `npm run bench`; alone:
//   node scripts/bench-startup.mjs [--runs 5]
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchBrowser, startServer, WEB_DIR } from '../tests/lib/harness.mjs';

const median = (a) => { const s = [...a].sort((x, y) => x - y); return s[Math.floor((s.length - 1) / 2)]; };

export async function measureStartup({ runs = 5, width = 1280, height = 720 } = {}) {
  const server = await startServer('/');
  const browser = await launchBrowser();
  const first = [], probed = [], runtime = [];
  let probe = null;
  try {
    for (let i = 0; i < runs; ++i) {
      const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor: 1 });
      const page = await context.newPage();
      await page.goto(server.url);
      await page.waitForFunction(() => window.grass && window.grass.ready, null, { timeout: 120000 });
      await page.evaluate(() => window.grass.ready);
      probe = await page.evaluate(() => window.grass.probed);
      const t = await page.evaluate(() => ({ ...window.grass.timing(), now: performance.now() }));
      first.push(t.firstFrameMs);
      runtime.push(t.runtimeMs);
      probed.push(t.now);
      await context.close();
    }
  } finally {
    await browser.close();
    await server.close();
  }
  const wasmBytes = fs.statSync(path.join(WEB_DIR, 'grass.wasm')).size;
  const jsBytes = fs.statSync(path.join(WEB_DIR, 'grass.js')).size;
  return { kind: 'startup', width, height, runs, firstFrameMsMedian: +median(first).toFixed(0),
    firstFrameMs: first.map((v) => +v.toFixed(0)), runtimeMsMedian: +median(runtime).toFixed(0), probedMsMedian: +median(probed).toFixed(0), lastProbe: probe,
    wasmBytes, jsBytes };
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const i = process.argv.indexOf('--runs');
  const r = await measureStartup({ runs: i > 0 ? Number(process.argv[i + 1]) : 5 });
  console.log(JSON.stringify(r, null, 2));
}
