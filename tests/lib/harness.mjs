// Shared by the browser tests: one static server on a free loopback port, one browser of the engine
// chosen by GRASS_ENGINE (tests/lib/driver.mjs: chromium, firefox or webkit), pages that record
// console messages, and pixel capture. The calls are the same in every engine.
import http from 'node:http';
import { before, after } from 'node:test';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { createHandler } from '../../scripts/serve.mjs';
import * as driver from './driver.mjs';

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const WEB_DIR = path.join(ROOT, 'build/web');

// The engine the tests run in, and what its driver can do (tests/lib/driver.mjs).
export const engine = driver.engine;
export const caps = driver.caps;

// Chromium's command line (Chromium only; the benchmark scripts add to it).
export const chromiumArgs = driver.chromiumArgs;

// `root`: the folder served (the page as built, unless a benchmark compares another build).
export async function startServer(prefix = '/', root = WEB_DIR) {
  const hooks = driver.serverHooks;
  const handler = createHandler(root, { prefix, inject: hooks && hooks.inject });
  const server = http.createServer((req, res) => { if (!(hooks && hooks.route(req, res))) handler(req, res); });
  await new Promise((res, rej) => server.listen(0, '127.0.0.1', res).on('error', rej));
  const { port } = server.address();
  return { server, url: `http://127.0.0.1:${port}${prefix}`, close: () => new Promise((r) => server.close(r)) };
}

// extraArgs: Chromium command-line flags; the other engines take none. In Chromium this is
// playwright's Browser.
export async function launchBrowser(extraArgs = []) {
  if (extraArgs.length && engine !== 'chromium') throw new Error(`launchBrowser: browser flags are for Chromium, not ${engine}`);
  return driver.launch(extraArgs);
}

// Opens the page and waits for window.grass.ready. `messages` collects console warnings/errors and
// page errors ('warning: ...', 'error: ...', 'pageerror: ...'), so each test can assert there were
// none. The start-up probe is off (probe=false) unless `probe` is true; `init` is a function run in
// the page before its own scripts, on every load (addInitScript), called with `initArg`.
// `mobile` (where caps.mobile): an emulated phone. Where caps.touch the result has `touch(type,
// points)` (tests/lib/driver.mjs); in Chromium also `cdp(method, params)`.
// Each page has its own storage. Resolves {page, messages, close, download, background} (driver.mjs).
// One browser and the static server for a whole test file: registers node:test's before and after
// hooks and returns the object that holds them once before has run ({browser, server}).
export function useBrowser(prefix = '/') {
  const env = { browser: null, server: null };
  before(async () => {
    env.browser = await launchBrowser();
    env.server = await startServer(prefix);
  });
  after(async () => {
    await env.browser?.close();
    await env.server?.close();
  });
  return env;
}

//
// A browser process that dies while the page loads (the driver marks its error `browserLost`: so
// far only WebKitGTK's MiniBrowser, once in a CI run, under load) is started again once, with a
// line saying so and what the browser last printed; a second loss fails the test. Nothing the test
// measures has happened yet at that point, and a loss after the page is up fails the test at once.
export async function openPage(browser, url, options = {}) {
  try {
    return await openPageOnce(browser, url, options);
  } catch (e) {
    if (!e.browserLost) throw e;
    console.log(`[${engine}] the browser lost the page while it loaded; starting it again once:\n${e.message}`);
    return openPageOnce(browser, url, options);
  }
}

async function openPageOnce(browser, url, { width = 320, height = 180, timeout = 60000, probe = false,
  init = null, initArg = undefined, deviceScaleFactor = 1, wait = true, mobile = false } = {}) {
  if (mobile && !driver.caps.mobile) throw new Error(`openPage: the ${engine} driver emulates no phone (caps.mobile)`);
  const u = new URL(url);
  if (!probe && !u.searchParams.has('probe')) u.searchParams.set('probe', 'false');
  url = u.toString();
  const p = await driver.newPage(browser, { url, width, height, deviceScaleFactor, init, initArg, ...(mobile ? { mobile } : {}) });
  try {
    await p.page.goto(url);
    if (wait) {
      await p.page.waitForFunction(() => window.grass && window.grass.ready, null, { timeout });
      await p.page.evaluate(() => window.grass.ready);
      // The first frame is the start's picture: the tests look at the full meadow.
      await p.page.waitForFunction(() => window.grass.timing().meadowMs !== null, null, { timeout });
    }
  } catch (e) {
    await p.close();
    throw e;
  }
  return p;
}

// RGBA capture of the scene (or with the panel) as {width, height, data: Buffer}.
export async function capture(page, { ui = false } = {}) {
  const r = await page.evaluate(async (withUi) => {
    const c = await window.grass.capture({ ui: withUi });
    let s = '';
    for (let i = 0; i < c.data.length; i += 0x8000) s += String.fromCharCode.apply(null, c.data.subarray(i, i + 0x8000));
    return { width: c.width, height: c.height, b64: btoa(s) };
  }, ui);
  return { width: r.width, height: r.height, data: Buffer.from(r.b64, 'base64') };
}
