// WebKit through classic WebDriver: Debian's WebKitWebDriver (webkit2gtk-driver) drives WebKitGTK's
// MiniBrowser (libwebkit2gtk-4.1-0) under Xvfb, with selenium-webdriver as the client. Three
// things classic WebDriver does not do, and how this driver does them:
//
// - The viewport size. MiniBrowser's window has a toolbar and is at least 447 px wide, so a window
//   cannot give a 320x180 (let alone 1x1) page. Each page runs instead in a same-origin <iframe>
//   of exactly the asked size, in a bare host page (/__grass-test/host.html) that the tests' own
//   server answers; the window is made large enough to show the whole frame. The page itself is
//   unchanged: same origin, same URL, its own CSP; only window.top is the host.
// - Init scripts (run before the page's own). There are none in classic WebDriver, and the page's
//   CSP (script-src 'self') forbids inline ones, so the tests' server adds a same-origin
//   <script src="/__grass-test/preload/ID.js"> right after <head> of every HTML page requested
//   with the cookie grass-test-page=ID, which the host page sets before the frame loads. The
//   script holds the console collector (below) and the test's init function with its argument.
//   Reloads and later navigations of the frame keep it, as addInitScript does.
// - Console messages. No console events either: the preload wraps console.warn/console.error and
//   listens for uncaught errors, unhandled rejections and CSP violations, and keeps the messages
//   in the host page, where they survive the frame's navigations; every driver call takes the new
//   ones into `messages`. Messages that WebKit itself writes to its console (a WebGL warning that
//   no script logs) are not seen; grass.glErrors() still reports GL errors.
//
// Each page gets its own WebKitWebDriver and MiniBrowser process (one session per driver) with a
// fresh HOME: ephemeral storage and cookies, like a playwright context, and a download folder.
// deviceScaleFactor is GDK_SCALE of that process (whole numbers only).
import { spawn } from 'node:child_process';
import crypto from 'node:crypto';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import selenium from 'selenium-webdriver';
import seleniumHttp from 'selenium-webdriver/http/index.js';
import seleniumInput from 'selenium-webdriver/lib/input.js';
import seleniumCommand from 'selenium-webdriver/lib/command.js';
import { waitForDownload } from './common.mjs';

const { WebDriver, By, Key, Button, Origin } = selenium;

const WEBDRIVER = process.env.WEBKIT_WEBDRIVER_PATH || '/usr/bin/WebKitWebDriver';
const MINIBROWSER = process.env.WEBKIT_MINIBROWSER_PATH || '/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser';
const CAPABILITIES = {
  browserName: 'MiniBrowser',
  'webkitgtk:browserOptions': {
    binary: MINIBROWSER,
    // The clipboard as the other engines allow it under automation (Copy link, then readText).
    args: ['--automation', '--javascript-can-access-clipboard=true'],
  },
};
const SCRIPT_TIMEOUT_MS = 30 * 60000;  // a test's evaluate may run for minutes on a software GPU

export const caps = {
  background: false,   // no command hides or freezes a page (minimising needs a window manager)
  cpuThrottle: false,  // no such command in classic WebDriver
  webglWarnings: false,     // only what scripts log is collected (the banner)
};

// --- the tests' server: host page, preload scripts, injection ------------------------------------

const HOST_PATH = '/__grass-test/host.html';
const PRELOAD_PATH = '/__grass-test/preload/';
const COOKIE = 'grass-test-page';
const preloads = new Map();  // page id -> preload script source

const HOST_HTML = `<!doctype html>
<html><head><meta charset="utf-8"><title>grass test host</title>
<style>html, body { margin: 0; padding: 0; overflow: hidden; background: #000; }
iframe { border: 0; display: block; }</style></head>
<body><iframe id="page"></iframe><script>window.__grassTestSink = [];</script></body></html>`;

// Runs in the page before its own scripts: collects what the other engines' console events give.
function collector() {
  let sink;
  try { sink = window.parent !== window && window.parent.__grassTestSink; } catch (e) { sink = null; }
  if (!sink) sink = window.__grassTestSink = window.__grassTestSink || [];
  const text = (v) => (v instanceof Error ? v.message : typeof v === 'object' && v !== null ? safeJson(v) : String(v));
  function safeJson(v) { try { return JSON.stringify(v); } catch (e) { return String(v); } }
  for (const [method, type] of [['warn', 'warning'], ['error', 'error']]) {
    const original = console[method];
    console[method] = function (...args) {
      sink.push(type + ': ' + args.map(text).join(' '));
      return original.apply(this, args);
    };
  }
  window.addEventListener('error', (e) => sink.push('pageerror: ' + (e.error instanceof Error ? e.error.message : e.message)));
  window.addEventListener('unhandledrejection', (e) => sink.push('pageerror: ' + text(e.reason)));
  document.addEventListener('securitypolicyviolation', (e) =>
    sink.push('error: Content-Security-Policy: ' + e.violatedDirective + ' blocked ' + e.blockedURI));
}

function cookieOf(req) {
  for (const part of String(req.headers.cookie || '').split(';')) {
    const [k, v] = part.trim().split('=');
    if (k === COOKIE) return v;
  }
  return null;
}

export const serverHooks = {
  // Answers the test paths; false for everything else.
  route(req, res) {
    const { pathname } = new URL(req.url, 'http://localhost');
    if (pathname === HOST_PATH) {
      res.writeHead(200, { 'Content-Type': 'text/html; charset=utf-8', 'Cache-Control': 'no-store' }).end(HOST_HTML);
      return true;
    }
    if (pathname.startsWith(PRELOAD_PATH)) {
      const src = preloads.get(pathname.slice(PRELOAD_PATH.length).replace(/\.js$/, ''));
      if (src === undefined) res.writeHead(404).end('no such preload');
      else res.writeHead(200, { 'Content-Type': 'text/javascript; charset=utf-8', 'Cache-Control': 'no-store' }).end(src);
      return true;
    }
    return false;
  },
  inject(req) {
    const id = cookieOf(req);
    return id && preloads.has(id) ? `<script src="${PRELOAD_PATH}${id}.js"></script>` : '';
  },
};

// --- processes ---------------------------------------------------------------------------------------

function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer();
    s.listen(0, '127.0.0.1', () => { const { port } = s.address(); s.close(() => resolve(port)); }).on('error', reject);
  });
}

async function startDriver(env) {
  const port = await freePort();
  // In a process group of its own, with the MiniBrowser it starts: close() ends the whole group, so
  // a browser the driver could not quit (a broken session) does not outlive its page and keep the
  // test process waiting on the pipe it inherited.
  const proc = spawn(WEBDRIVER, [`--port=${port}`], { env, stdio: ['ignore', 'ignore', 'pipe'], detached: true });
  let stderr = '';
  proc.stderr.on('data', (d) => { stderr = (stderr + d).slice(-4000); });
  const exited = new Promise((r) => proc.once('exit', r));
  const t0 = Date.now();
  for (;;) {
    if (proc.exitCode !== null) throw new Error(`WebKitWebDriver exited (${proc.exitCode}): ${stderr}`);
    try {
      const r = await fetch(`http://127.0.0.1:${port}/status`);
      if (r.ok) break;
    } catch { /* not listening yet */ }
    if (Date.now() - t0 > 20000) { proc.kill(); throw new Error(`WebKitWebDriver did not start: ${stderr}`); }
    await new Promise((r) => setTimeout(r, 50));
  }
  return { port, proc, exited, stderr: () => stderr };
}

export async function launch() {
  if (!process.env.DISPLAY) throw new Error('WebKit needs an X display: run the tests under xvfb-run (scripts/browser-tests.sh does)');
  const pages = new Set();
  return {
    engine: 'webkit',
    pages,
    async close() { await Promise.all([...pages].map((p) => p.close())); },
  };
}

// --- the page ----------------------------------------------------------------------------------------

// playwright key names (KeyboardEvent.code or key values) -> WebDriver key values.
const KEYS = {
  ArrowUp: Key.ARROW_UP, ArrowDown: Key.ARROW_DOWN, ArrowLeft: Key.ARROW_LEFT, ArrowRight: Key.ARROW_RIGHT,
  Shift: Key.SHIFT, ShiftLeft: Key.SHIFT, ShiftRight: Key.SHIFT, Control: Key.CONTROL, ControlLeft: Key.CONTROL,
  ControlRight: Key.CONTROL, Alt: Key.ALT, AltLeft: Key.ALT, AltRight: Key.ALT, Meta: Key.META, MetaLeft: Key.META,
  Escape: Key.ESCAPE, Enter: Key.ENTER, Tab: Key.TAB, Backspace: Key.BACK_SPACE, Delete: Key.DELETE, Space: ' ',
  Home: Key.HOME, End: Key.END, PageUp: Key.PAGE_UP, PageDown: Key.PAGE_DOWN, Insert: Key.INSERT,
  ...Object.fromEntries(Array.from({ length: 12 }, (_, i) => [`F${i + 1}`, Key[`F${i + 1}`]])),
};
function keyValue(key) {
  if (/^Key[A-Z]$/.test(key)) return key[3].toLowerCase();
  if (/^Digit[0-9]$/.test(key)) return key[5];
  if (key in KEYS) return KEYS[key];
  if ([...key].length === 1) return key;
  throw new Error(`webkit driver: no WebDriver key for '${key}'`);
}
const BUTTONS = { left: Button.LEFT, middle: Button.MIDDLE, right: Button.RIGHT };

// The function's source, called with the argument, awaited; then the new console messages.
const callScript = (fn) => `return (async () => {
  const sink = window.parent.__grassTestSink || window.__grassTestSink || [];
  let value, error = null;
  try {
    value = await (${typeof fn === 'function' ? fn.toString() : `() => (${fn})`})(arguments[0]);
    // What JSON keeps, as the other engines return it (functions and promises dropped).
    if (value !== undefined) value = JSON.parse(JSON.stringify(value) ?? 'null');
  } catch (e) { error = (e && e.message) || String(e); }
  return { value: value === undefined ? null : value, error, messages: sink.splice(0) };
})()`;

const waitScript = (fn) => `return (async () => {
  const sink = window.parent.__grassTestSink || window.__grassTestSink || [];
  const [arg, timeout] = [arguments[0], arguments[1]];
  const t0 = Date.now();
  let error = null, ok = false;
  for (;;) {
    try { if (await (${typeof fn === 'function' ? fn.toString() : `() => (${fn})`})(arg)) { ok = true; break; } }
    catch (e) { error = (e && e.message) || String(e); break; }
    if (Date.now() - t0 > timeout) break;
    await new Promise((r) => setTimeout(r, 20));
  }
  return { ok, error, messages: sink.splice(0) };
})()`;

export async function newPage(browser, { url, width, height, deviceScaleFactor, init, initArg }) {
  if (!Number.isInteger(deviceScaleFactor) || deviceScaleFactor < 1)
    throw new Error(`webkit driver: deviceScaleFactor ${deviceScaleFactor}: WebKitGTK scales by whole numbers (GDK_SCALE)`);
  const home = fs.mkdtempSync(path.join(os.tmpdir(), 'grass-webkit-'));
  // Mesa's shader cache stays the user's, as for the other engines (llvmpipe compiles are slow).
  const mesaCache = process.env.MESA_SHADER_CACHE_DIR ||
    path.join(process.env.XDG_CACHE_HOME || path.join(os.homedir(), '.cache'), 'mesa_shader_cache');
  const env = { ...process.env, HOME: home, XDG_CONFIG_HOME: path.join(home, '.config'),
    XDG_CACHE_HOME: path.join(home, '.cache'), XDG_DATA_HOME: path.join(home, '.local/share'),
    MESA_SHADER_CACHE_DIR: mesaCache, GDK_SCALE: String(deviceScaleFactor) };
  const server = await startDriver(env);
  let driver;
  try {
    driver = WebDriver.createSession(new seleniumHttp.Executor(new seleniumHttp.HttpClient(`http://127.0.0.1:${server.port}`)), CAPABILITIES);
    await driver.getSession();
    await driver.manage().setTimeouts({ script: SCRIPT_TIMEOUT_MS, pageLoad: 120000 });
  } catch (e) {
    try { process.kill(-server.proc.pid, 'SIGKILL'); } catch { /* ended already */ }
    throw new Error(`webkit driver: no session: ${e.message}\n${server.stderr()}`);
  }
  // A session that ends under a command (the browser process is gone, or WebKit ended a page that
  // stopped answering) says so with what the driver and the browser last printed, and is marked
  // for openPage (tests/lib/harness.mjs). The command in flight when it ends may fail with a bare
  // WebDriverError; the next one gets "session deleted because of page crash or hang", so any other
  // failure is followed by a title request that tells the two apart.
  const execute = driver.execute.bind(driver);
  const gone = (e) => e.name === 'NoSuchSessionError' || /page crash or hang|invalid session id/i.test(e.message);
  driver.execute = async (command) => {
    try {
      return await execute(command);
    } catch (e) {
      let lost = gone(e);
      if (!lost && e.name === 'WebDriverError') {
        try { await execute(new seleniumCommand.Command(seleniumCommand.Name.GET_TITLE)); } catch (probe) { lost = gone(probe); }
      }
      if (lost) {
        e.browserLost = true;
        e.message = `${e.message || e.name}: the browser lost the page (session ended)\n` +
          `[webkit] what WebKitWebDriver and MiniBrowser last printed:\n${server.stderr().trim() || '(nothing)'}`;
      }
      throw e;
    }
  };

  const id = crypto.randomUUID();
  preloads.set(id, `(${collector.toString()})();\n` + (init ? `(${init.toString()})(${JSON.stringify(initArg)});\n` : ''));
  let closed = false;
  let handle = null;
  async function close() {
    if (closed) return;
    closed = true;
    browser.pages.delete(handle);
    preloads.delete(id);
    // quit() of a broken session may never answer: at most 20 s.
    await Promise.race([driver.quit().catch(() => {}), new Promise((r) => setTimeout(r, 20000).unref())]);
    try { process.kill(-server.proc.pid, 'SIGKILL'); } catch { /* the group has ended already */ }
    try { server.proc.kill('SIGKILL'); } catch { /* it has ended already */ }
    // A driver that outlives its kill (seen once: WebKitWebDriver still up after its group's
    // SIGKILL) must not hold the test: at most 10 s, then on with a warning.
    const gone = await Promise.race([server.exited.then(() => true), new Promise((r) => setTimeout(() => r(false), 10000).unref())]);
    if (!gone) process.emitWarning(`webkit driver: WebKitWebDriver (pid ${server.proc.pid}) did not end after SIGKILL`);
    // The browser's helper processes may still be writing there for a moment.
    try { fs.rmSync(home, { recursive: true, force: true, maxRetries: 10, retryDelay: 200 }); } catch (e) {
      process.emitWarning(`webkit driver: could not remove ${home}: ${e.message}`);
    }
  }
  let chrome;
  try {
    const origin = new URL(url).origin;
    await driver.get(origin + HOST_PATH);
    await driver.executeScript('document.cookie = arguments[0];', `${COOKIE}=${id}; path=/`);
    // The window's toolbar and frame: measured once, so that the window can hold the frame.
    await driver.manage().window().setRect({ x: 0, y: 0, width: 1024, height: 768 });
    const inner = await driver.executeScript('return [window.innerWidth, window.innerHeight];');
    const rect = await driver.manage().window().getRect();
    chrome = { w: rect.width - inner[0], h: rect.height - inner[1] };
  } catch (e) {
    await close();
    throw e;
  }

  const messages = [];
  let inFrame = false;
  const take = (r) => { if (r && r.messages) messages.push(...r.messages); return r; };
  const toHost = async () => { if (inFrame) { await driver.switchTo().defaultContent(); inFrame = false; } };
  const toFrame = async () => { if (!inFrame) { await driver.switchTo().frame(0); inFrame = true; } };

  async function resize(w, h) {
    await toHost();
    await driver.executeScript('const f = document.getElementById("page"); f.width = arguments[0]; f.height = arguments[1];', w, h);
    // Only grow the window (it cannot be smaller than its toolbar anyway).
    const r = await driver.manage().window().getRect();
    if (r.width < w + chrome.w || r.height < h + chrome.h)
      await driver.manage().window().setRect({ width: Math.max(r.width, w + chrome.w), height: Math.max(r.height, h + chrome.h) });
  }

  // Navigates the frame (goto or reload) from the host, waiting for its load event.
  async function navigate(how, target) {
    if (inFrame) take(await driver.executeScript('return { messages: (window.parent.__grassTestSink || []).splice(0) };'));
    await toHost();
    const ok = await driver.executeAsyncScript(`const [how, target, done] = arguments;
      const f = document.getElementById('page');
      const timer = setTimeout(() => done(false), 120000);
      f.addEventListener('load', () => { clearTimeout(timer); done(true); }, { once: true });
      if (how === 'reload') f.contentWindow.location.reload(); else f.src = target;`, how, target ?? null);
    if (!ok) throw new Error(`webkit driver: ${how} ${target ?? ''} did not load within 120 s`);
    take(await driver.executeScript('return { messages: window.__grassTestSink.splice(0) };'));
    await toFrame();
    await driver.executeScript('window.focus();');  // keyboard input goes to the frame
  }

  async function evaluate(fn, arg) {
    await toFrame();
    const r = take(await driver.executeScript(callScript(fn), arg === undefined ? null : arg));
    if (r.error !== null) throw new Error(`page.evaluate: ${r.error}`);
    return r.value;
  }

  const actions = () => driver.actions({ async: true });
  const fingers = new Map();  // id -> {device, x, y}: touch pointers down
  const page = {
    evaluate,
    async waitForFunction(fn, arg, { timeout = 30000 } = {}) {
      await toFrame();
      // WebKitWebDriver now and then answers a waiting script with "Could not parse script result"
      // (seen once in a CI run, on a page that was still starting; the same test passed alone):
      // waiting is idempotent, so it is asked again, within the same time limit.
      const end = Date.now() + timeout;
      let r;
      for (;;) {
        try {
          r = take(await driver.executeScript(waitScript(fn), arg === undefined ? null : arg, Math.max(end - Date.now(), 1)));
          break;
        } catch (e) {
          if (!/Could not parse script result/.test(e.message) || Date.now() >= end) throw e;
          await toFrame();
        }
      }
      if (r.error !== null) throw new Error(`page.waitForFunction: ${r.error}`);
      if (!r.ok) throw new Error(`page.waitForFunction: timed out after ${timeout} ms`);
      return true;
    },
    async click(selector, { timeout = 30000 } = {}) {
      await toFrame();
      const t0 = Date.now();
      for (;;) {
        try {
          await driver.findElement(By.css(selector)).click();
          break;
        } catch (e) {
          // Like playwright, wait for the element to be there and clickable.
          if (Date.now() - t0 > timeout || !/NoSuchElement|NotInteractable|ClickIntercepted/.test(e.name)) throw e;
          await new Promise((r) => setTimeout(r, 100));
        }
      }
      await evaluate(() => 0);  // collect what the click logged
    },
    textContent: (selector) => evaluate((s) => { const e = document.querySelector(s); return e ? e.textContent : null; }, selector),
    reload: () => navigate('reload'),
    goto: (target) => navigate('goto', target),
    async setViewportSize({ width: w, height: h }) { await resize(w, h); await toFrame(); },
  };
  // Fingers as WebDriver pointer input sources of type touch, one per id.
  async function touch(type, points) {
      await toFrame();
      const a = actions();
      const down = new Set(points.map((q) => q.id));
      if (type === 'touchEnd') {
        for (const [id, f] of [...fingers]) if (!down.has(id)) { a.insert(f.device, f.device.release()); fingers.delete(id); }
      } else {
        for (const q of points) {
          let f = fingers.get(q.id);
          const move = (dev) => dev.move({ x: Math.round(q.x), y: Math.round(q.y), origin: Origin.VIEWPORT, duration: 0 });
          if (!f) {
            f = { device: new seleniumInput.Pointer('finger' + q.id, seleniumInput.Pointer.Type.TOUCH), x: q.x, y: q.y };
            fingers.set(q.id, f);
            a.insert(f.device, move(f.device), f.device.press());
          } else if (f.x !== q.x || f.y !== q.y) {
            a.insert(f.device, move(f.device));
            f.x = q.x;
            f.y = q.y;
          }
        }
      }
      await a.perform();
  }
  Object.assign(page, {
    keyboard: {
      async down(key) { await toFrame(); await actions().keyDown(keyValue(key)).perform(); },
      async up(key) { await toFrame(); await actions().keyUp(keyValue(key)).perform(); },
      async press(key) { await toFrame(); await actions().keyDown(keyValue(key)).keyUp(keyValue(key)).perform(); },
      async type(text) { await toFrame(); await actions().sendKeys(text).perform(); },
    },
    // Coordinates are the page's CSS pixels: the frame sits at the host's top-left corner.
    mouse: {
      async move(x, y) { await toFrame(); await actions().move({ x: Math.round(x), y: Math.round(y), origin: Origin.VIEWPORT, duration: 0 }).perform(); },
      async down({ button = 'left' } = {}) { await toFrame(); await actions().press(BUTTONS[button]).perform(); },
      async up({ button = 'left' } = {}) { await toFrame(); await actions().release(BUTTONS[button]).perform(); },
      async click(x, y, { button = 'left' } = {}) {
        await toFrame();
        await actions().move({ x: Math.round(x), y: Math.round(y), origin: Origin.VIEWPORT, duration: 0 })
          .press(BUTTONS[button]).release(BUTTONS[button]).perform();
      },
      async wheel(deltaX, deltaY) { await toFrame(); await actions().scroll(0, 0, Math.round(deltaX), Math.round(deltaY), Origin.VIEWPORT).perform(); },
    },
  });

  handle = {
    page,
    messages,
    touch,
    close,
    async background() { throw new Error('webkit driver: cannot hide a page (caps.background is false)'); },
    async cpuThrottle() { throw new Error('webkit driver: no CPU throttling (caps.cpuThrottle is false)'); },
    // MiniBrowser saves downloads into HOME without asking.
    download: (trigger) => waitForDownload(home, trigger),
  };
  browser.pages.add(handle);
  try {
    await resize(width, height);
  } catch (e) {
    await close();
    throw e;
  }
  return handle;
}
