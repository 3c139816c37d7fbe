// The tests' browser seam itself (tests/lib/driver.mjs), in whichever engine this runs: each call
// the other browser tests rely on behaves the same in every engine. One page, small and quick.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launchBrowser, startServer, openPage, caps } from '../lib/harness.mjs';
import { bound } from '../lib/bounds.mjs';

let browser, server, p;
before(async () => {
  browser = await launchBrowser();
  server = await startServer('/');
  // Few blades, no shadows: quick frames, so the page answers at once.
  p = await openPage(browser, server.url + '?time=1&ui=false&bladeCount=2000&shadows=false', {
    width: 240, height: 136,
    // Runs before the page's scripts, on every load, with its argument.
    init: (arg) => {
      window.__init = { arg, grassBefore: typeof window.grass, loads: Number(sessionStorage.getItem('loads') || 0) + 1 };
      sessionStorage.setItem('loads', String(window.__init.loads));
      window.__events = [];
      for (const type of ['keydown', 'keyup'])
        window.addEventListener(type, (e) => window.__events.push(`${type} ${e.code}`), { capture: true });
      for (const type of ['mousedown', 'mouseup', 'click'])
        window.addEventListener(type, (e) => window.__events.push(`${type} ${e.clientX},${e.clientY}`), { capture: true });
      // A click on the scene asks for pointer lock: not here, where it would hold the mouse.
      Element.prototype.requestPointerLock = function () {};
    },
    initArg: { n: 7, s: 'x' },
  });
});
after(async () => {
  await p?.close();
  await browser?.close();
  await server?.close();
});

test('init runs before the page, with its argument, again on reload', async () => {
  const first = await p.page.evaluate(() => window.__init);
  assert.deepEqual(first, { arg: { n: 7, s: 'x' }, grassBefore: 'undefined', loads: 1 });
  await p.page.reload();
  await p.page.waitForFunction(() => window.grass && window.grass.ready);
  assert.equal((await p.page.evaluate(() => window.__init)).loads, 2);
});

test('evaluate: arguments and results through JSON, promises awaited, errors thrown', async () => {
  assert.equal(await p.page.evaluate((x) => x.a + x.b.length, { a: 1, b: [1, 2] }), 3);
  assert.deepEqual(await p.page.evaluate(async () => { await new Promise((r) => setTimeout(r, 10)); return { ok: [true, null, 'é'] }; }),
    { ok: [true, null, 'é'] });
  assert.equal(await p.page.evaluate(() => undefined) ?? null, null);
  await assert.rejects(p.page.evaluate(() => { throw new Error('thrown in the page'); }), /thrown in the page/);
});

test('waitForFunction waits for a truthy value and times out otherwise', async () => {
  await p.page.evaluate(() => setTimeout(() => { window.__later = 1; }, 200));
  await p.page.waitForFunction(() => window.__later === 1, null, { timeout: 10000 });
  await p.page.waitForFunction((n) => window.grass.stats().frame >= n, 2, { timeout: 30000 });
  await assert.rejects(p.page.waitForFunction(() => false, null, { timeout: 300 }));
});

test('messages: console warnings and errors, uncaught errors; not console.log', async () => {
  const before = p.messages.length;
  await p.page.evaluate(() => {
    console.log('not collected');
    console.warn('a warning', 1);
    console.error('an error');
    setTimeout(() => { throw new Error('uncaught'); }, 0);
  });
  await p.page.evaluate(() => new Promise((r) => setTimeout(r, 200)));
  assert.deepEqual(p.messages.slice(before), ['warning: a warning 1', 'error: an error', 'pageerror: uncaught']);
  p.messages.length = before;
});

test('messages: the browser\'s own WebGL warnings', { skip: !caps.webglWarnings && 'this engine\'s driver does not see all of the browser\'s own WebGL warnings' }, async () => {
  const before = p.messages.length;
  await p.page.evaluate(() => document.createElement('canvas').getContext('webgl2').bindBuffer(0x1234, null));
  await p.page.waitForFunction(() => new Promise((r) => setTimeout(() => r(true), 200)));
  const added = p.messages.slice(before);
  assert.ok(added.length >= 1 && added.every((m) => /^warning: .*bindBuffer/.test(m)), added.join('\n'));
  p.messages.length = before;
});

test('the viewport is the size asked for, and follows setViewportSize', async () => {
  const size = () => p.page.evaluate(() => [innerWidth, innerHeight, document.getElementById('canvas').width]);
  assert.deepEqual(await size(), [240, 136, 240]);
  await p.page.setViewportSize({ width: 300, height: 100 });
  await p.page.evaluate(() => window.grass.frames(1));
  assert.deepEqual(await size(), [300, 100, 300]);
  await p.page.setViewportSize({ width: 240, height: 136 });
});

test('keyboard sends physical key codes; mouse clicks land at page coordinates; click and textContent by selector', async () => {
  await p.page.evaluate(() => { window.__events.length = 0; });
  await p.page.keyboard.down('KeyW');
  await p.page.keyboard.up('KeyW');
  await p.page.keyboard.press('ArrowUp');
  await p.page.mouse.click(40, 30);
  const events = await p.page.evaluate(() => window.__events);
  assert.deepEqual(events, ['keydown KeyW', 'keyup KeyW', 'keydown ArrowUp', 'keyup ArrowUp', 'mousedown 40,30', 'mouseup 40,30', 'click 40,30']);
  assert.match(await p.page.textContent('#copy-link'), /Copy link/);
  // A hidden element is not clicked: the call waits for it, then fails.
  await assert.rejects(p.page.click('#link-close', { timeout: 1000 }));
});

test('download saves the file the page downloads', async () => {
  const d = await p.download(() => p.page.evaluate(() => {
    const a = document.createElement('a');
    a.href = URL.createObjectURL(new Blob(['grass'], { type: 'text/plain' }));
    a.download = 'driver-test.txt';
    document.body.appendChild(a);
    a.click();
    a.remove();
  }));
  assert.equal(d.name, 'driver-test.txt');
  assert.equal(d.data.toString(), 'grass');
});

test('background hides the page and brings it back', { skip: !caps.background && 'this engine\'s driver cannot hide a page' }, async () => {
  await p.background(300);
  assert.equal(await p.page.evaluate(() => document.visibilityState), 'visible');
  await p.page.evaluate(() => window.grass.frames(1));
});

test('cpuThrottle slows the page down', { skip: !caps.cpuThrottle && 'this engine\'s driver cannot throttle the CPU' }, async () => {
  // About 100 ms of script: Chromium throttles by pausing the page's thread in slices.
  const spin = () => p.page.evaluate(() => { const t = performance.now(); let x = 0; for (let i = 0; i < 3e7; ++i) x += Math.sqrt(i); return performance.now() - t + x * 0; });
  // The quickest of three: other work on the machine only ever adds time.
  const quickest = async () => Math.min(await spin(), await spin(), await spin());
  const fast = await quickest();
  await p.cpuThrottle(10);
  const slow = await quickest();
  await p.cpuThrottle(1);
  bound('cpuThrottle(10): quickest spin, throttled (ms)', slow, '>', fast * 2, `${fast.toFixed(1)} ms -> ${slow.toFixed(1)} ms`);
});
