// Shared by the browser tests: one static server on a free loopback port, one headless Chromium,
// pages that record console messages, and pixel helpers.
import { chromium } from 'playwright-core';
import { createServer } from '../../scripts/serve.mjs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const WEB_DIR = path.join(ROOT, 'build/web');

// gl-egl: ANGLE on Mesa llvmpipe (fast here). GRASS_BROWSER_GL=swiftshader selects SwiftShader.
export function chromiumArgs(extra = []) {
  const gl = process.env.GRASS_BROWSER_GL === 'swiftshader'
    ? ['--use-angle=swiftshader', '--enable-unsafe-swiftshader']
    : ['--use-angle=gl-egl', '--ignore-gpu-blocklist'];
  return ['--no-sandbox', '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--no-first-run', '--disable-dev-shm-usage', ...gl, ...extra];
}

export async function startServer(prefix = '/') {
  const server = createServer(WEB_DIR, { prefix });
  await new Promise((res, rej) => server.listen(0, '127.0.0.1', res).on('error', rej));
  const { port } = server.address();
  return { server, url: `http://127.0.0.1:${port}${prefix}`, close: () => new Promise((r) => server.close(r)) };
}

export async function launchBrowser(extraArgs = []) {
  return chromium.launch({
    executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium',
    headless: true,
    args: chromiumArgs(extraArgs),
  });
}

// Opens the page and waits for window.grass.ready. `messages` collects console warnings/errors and
// page errors, so each test can assert there were none. The start-up probe is off (probe=false)
// unless `probe` is true; `init` is a script run in the page before its own (addInitScript).
export async function openPage(browser, url, { width = 320, height = 180, timeout = 60000, probe = false,
  init = null, initArg = undefined, deviceScaleFactor = 1, wait = true } = {}) {
  const u = new URL(url);
  if (!probe && !u.searchParams.has('probe')) u.searchParams.set('probe', 'false');
  url = u.toString();
  const context = await browser.newContext({ viewport: { width, height }, deviceScaleFactor });
  const page = await context.newPage();
  if (init) await page.addInitScript(init, initArg);
  const messages = [];
  page.on('console', (m) => {
    if (m.type() === 'warning' || m.type() === 'error') messages.push(`${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => messages.push(`pageerror: ${e.message}`));
  await page.goto(url);
  if (wait) {
    await page.waitForFunction(() => window.grass && window.grass.ready, null, { timeout });
    await page.evaluate(() => window.grass.ready);
  }
  return { page, context, messages, close: () => context.close() };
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
