// The library in a WebAssembly program that is not ours: the grass package the web build made is
// installed into a prefix (cmake --install build/cmake-web), examples/embed-wasm is built against
// it with emcmake and find_package(grass), and its page, which creates its own WebGL2 context on its
// own canvas and flies its own camera, shows the meadow: hills, grass and sky.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFile } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { ROOT, engine, launchBrowser, startServer } from '../lib/harness.mjs';
import { greenFraction, lumaStdDev, meanColor } from '../lib/pixels.mjs';
import { PNG } from 'pngjs';
import { bound } from '../lib/bounds.mjs';

const skip = engine !== 'chromium' ? 'Chromium only (tests/browser/engines.txt)' : false;
let dir, out;

const run = (cmd, args) => new Promise((resolve) => {
  const env = { ...process.env, NODE_PATH: ['/usr/share/nodejs', process.env.NODE_PATH].filter(Boolean).join(':') };
  execFile(cmd, args, { timeout: 300000, maxBuffer: 32 << 20, env }, (err, stdout, stderr) =>
    resolve({ code: err ? (err.code ?? 1) : 0, stdout, stderr }));
});
const ok = (r, what) => assert.equal(r.code, 0, `${what} failed:\n${r.stdout}\n${r.stderr}`);

before(async () => {
  if (skip) return;
  dir = fs.mkdtempSync(path.join(os.tmpdir(), 'grass-wasm-'));
  const prefix = path.join(dir, 'grass-web');
  ok(await run('cmake', ['--install', path.join(ROOT, 'build/cmake-web'), '--prefix', prefix]), 'cmake --install (web)');
  out = path.join(dir, 'build');
  ok(await run('emcmake', ['cmake', '-S', path.join(ROOT, 'examples/embed-wasm'), '-B', out, '-G', 'Ninja',
    '-DCMAKE_BUILD_TYPE=Release', `-DCMAKE_PREFIX_PATH=${prefix}`, `-DCMAKE_FIND_ROOT_PATH=${prefix}`]), 'configuring the example');
  ok(await run('cmake', ['--build', out]), 'building the example');
});
after(() => { if (dir) fs.rmSync(dir, { recursive: true, force: true }); });

test('a WebAssembly program of its own links the package and draws the meadow on its own canvas', { skip }, async () => {
  const browser = await launchBrowser();
  const server = await startServer('/', out);
  try {
    const page = await browser.newPage({ viewport: { width: 640, height: 360 } });
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    // 40 frames of its fixed clock, then it stops: the same picture every run.
    await page.goto(`${server.url}index.html?frames=40`);
    await page.waitForFunction(() => /^(done|error)/.test(document.title), null, { timeout: 180000 });
    const title = await page.title();
    assert.equal(title, 'done 40', `the program said: ${title}`);
    const png = PNG.sync.read(await page.locator('#canvas').screenshot());
    const img = { width: png.width, height: png.height, data: png.data };
    // Grass, not bare earth (0): the lower half was 13.8 % grass-green at 17:00 (120,000 blades a
    // hectare), 5.0 % since the meter takes in the low sun's glow (a darker golden hour) and the
    // clouds took their cumulus sizes (measured in a CI run).
    bound('wasm: grass-green share of the lower half', greenFraction(img, { y0: 0.5 }), '>', 0.01);
    bound('wasm: luma standard deviation', lumaStdDev(img), '>', 10);
    const sky = meanColor(img, { y0: 0, y1: 0.15 });
    bound('wasm: the sky, blue over red', sky.b, '>', sky.r);
    assert.deepEqual(errors, []);
  } finally {
    await browser.close();
    await server.close();
  }
});
