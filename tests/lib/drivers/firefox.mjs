// Firefox through puppeteer-core over WebDriver BiDi: Debian's firefox-esr, no browser download.
// It runs with a window (headless: false) because headless Firefox offers no WebGL2 here; under
// Xvfb (scripts/browser-tests.sh runs it under xvfb-run) it gets WebGL2 on Mesa llvmpipe.
// Each page gets its own BiDi user context (fresh storage and cookies), like a playwright context.
// The page object offers the portable subset listed in tests/lib/driver.mjs, in playwright's
// signatures, mapped onto puppeteer's; init scripts are BiDi preload scripts (run before the
// page's own, whatever its Content-Security-Policy says), console messages come from BiDi's log.
// BiDi's log leaves out the warnings Firefox's WebGL itself writes to the console ("WebGL warning:
// ... illegal feedback"), which Chromium's console events include: Firefox prints its content
// console on stdout (devtools.console.stdout.content), and those lines go to the pages open then.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import puppeteer from 'puppeteer-core';
import { waitForDownload } from './common.mjs';

export const caps = {
  background: true,    // another tab in front hides the page (document.hidden)
  cpuThrottle: false,  // no such command in WebDriver BiDi
  // Firefox's WebGL warnings are read from its stdout where it writes them (the banner), but not
  // every one is written: in the CI run a bad bindBuffer target on a fresh context wrote none, so
  // the driver test does not count on them here (grass.glErrors() reports GL errors everywhere).
  webglWarnings: false,
  touch: true,         // touch pointers through WebDriver BiDi's input actions, several at once
  mobile: false,       // no phone emulation: no coarse pointer, the page learns of touch at the first finger
};

// Firefox's WebGL notices that are not faults of the page. The shadow maps are sampled with
// LINEAR filtering and depth comparison: 2x2 percentage-closer filtering where the GPU offers it,
// which OpenGL ES 3.0 leaves to the implementation (NEAREST elsewhere), as Firefox says once.
const IGNORED_WEBGL_WARNINGS = [/Depth texture comparison requests \(e\.g\. `LINEAR`\) Filtering/];

export async function launch() {
  const downloads = fs.mkdtempSync(path.join(os.tmpdir(), 'grass-firefox-downloads-'));
  const browser = await puppeteer.launch({
    browser: 'firefox',
    executablePath: process.env.FIREFOX_PATH || '/usr/bin/firefox-esr',
    headless: false,
    timeout: 120000,
    protocolTimeout: 30 * 60000,  // a test's evaluate may run for minutes on a software GPU
    extraPrefsFirefox: {
      'webgl.force-enabled': true,               // llvmpipe is on Firefox's blocklist
      'devtools.console.stdout.content': true,   // the content console on stdout (WebGL warnings)
      'dom.events.testing.asyncClipboard': true, // clipboard.readText without the paste pop-up
      // Downloads go to a folder of their own, without asking.
      'browser.download.dir': downloads,
      'browser.download.folderList': 2,
      'browser.download.useDownloadDir': true,
      'browser.download.always_ask_before_handling_new_types': false,
      'browser.download.start_downloads_in_tmp_dir': false,
    },
  });
  const pages = new Set();
  let pending = '';
  browser.process().stdout.on('data', (chunk) => {
    const lines = (pending + chunk).split('\n');
    pending = lines.pop();
    for (const line of lines) {
      const m = /^JavaScript (warning|error): [^\n]*?, line \d+: (WebGL warning: .*)$/.exec(line);
      if (!m || IGNORED_WEBGL_WARNINGS.some((re) => re.test(m[2]))) continue;
      for (const p of pages) p.messages.push(`warning: ${m[2]}`);
    }
  });
  return {
    engine: 'firefox',
    puppeteer: browser,
    pages,
    downloads,
    async close() {
      await browser.close();
      fs.rmSync(downloads, { recursive: true, force: true, maxRetries: 10, retryDelay: 200 });
    },
  };
}

// puppeteer's Page behind playwright's signatures.
// Lets stdout lines the browser wrote before a call returned reach `messages` (they travel on
// another pipe than the call's answer).
const settle = () => new Promise((r) => setImmediate(r));
const settled = async (promise) => { const v = await promise; await settle(); return v; };

function wrapPage(p, state) {
  return {
    evaluate: (fn, arg) => settled(p.evaluate(fn, arg)),
    async waitForFunction(fn, arg, { timeout = 30000 } = {}) {
      const handle = await p.waitForFunction(fn, { timeout, polling: 20 }, arg);
      await handle.dispose();
      return true;
    },
    click: (selector) => settled(p.click(selector)),
    textContent: (selector) => p.$eval(selector, (e) => e.textContent),
    async reload() { await p.reload(); },
    async goto(url) { await p.goto(url); },
    async setViewportSize({ width, height }) {
      await p.setViewport({ width, height, deviceScaleFactor: state.deviceScaleFactor });
    },
    keyboard: {
      down: (key) => p.keyboard.down(key),
      up: (key) => p.keyboard.up(key),
      press: (key) => p.keyboard.press(key),
      type: (text) => p.keyboard.type(text),
    },
    mouse: {
      move: (x, y, opts) => p.mouse.move(x, y, opts),
      down: (opts) => p.mouse.down(opts),
      up: (opts) => p.mouse.up(opts),
      click: (x, y, opts) => p.mouse.click(x, y, opts),
      wheel: (deltaX, deltaY) => p.mouse.wheel({ deltaX, deltaY }),
    },
  };
}

// Fingers as puppeteer's touch handles (BiDi input actions of pointer type touch), keyed by the
// caller's ids: the same calls as the Chromium driver's DevTools touch events.
function touchscreen(p) {
  const fingers = new Map();  // id -> {handle, x, y}
  return async (type, points) => {
    if (type === 'touchEnd') {
      const down = new Set(points.map((q) => q.id));
      for (const [id, f] of [...fingers]) if (!down.has(id)) { await f.handle.end(); fingers.delete(id); }
      return;
    }
    for (const q of points) {
      const f = fingers.get(q.id);
      if (!f) fingers.set(q.id, { handle: await p.touchscreen.touchStart(q.x, q.y), x: q.x, y: q.y });
      else if (f.x !== q.x || f.y !== q.y) {
        await f.handle.move(q.x, q.y);
        f.x = q.x;
        f.y = q.y;
      }
    }
  };
}

export async function newPage(browser, { width, height, deviceScaleFactor, init, initArg }) {
  const context = await browser.puppeteer.createBrowserContext();
  const p = await context.newPage();
  await p.setViewport({ width, height, deviceScaleFactor });
  if (init) await p.evaluateOnNewDocument(init, initArg);
  const messages = [];
  const handle = { messages };
  browser.pages.add(handle);
  p.on('console', (m) => {
    // BiDi names console.warn 'warn'; the tests use playwright's names.
    const type = { warn: 'warning', warning: 'warning', error: 'error' }[m.type()];
    if (type) messages.push(`${type}: ${m.text()}`);
  });
  // BiDi gives the error's text with its name ('Error: boom'); playwright gives the message alone.
  p.on('pageerror', (e) => messages.push(`pageerror: ${String(e.message).replace(/^\w*Error: /, '')}`));
  return {
    page: wrapPage(p, { deviceScaleFactor }),
    messages,
    async close() {
      await settle();
      browser.pages.delete(handle);
      await context.close();
    },
    async background(ms) {
      const other = await context.newPage();
      await other.bringToFront();
      await new Promise((r) => setTimeout(r, ms));
      await other.close();
      await p.bringToFront();
    },
    async cpuThrottle() { throw new Error('firefox driver: no CPU throttling (caps.cpuThrottle is false)'); },
    touch: touchscreen(p),
    async download(trigger) {
      return waitForDownload(browser.downloads, trigger);
    },
  };
}
