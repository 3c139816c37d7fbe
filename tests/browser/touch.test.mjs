// A visitor with a phone: an emulated 390x844 phone at device pixel ratio 3 with a touch screen
// (Chromium: fingers through the DevTools protocol, one id each), or a 390x844 window with fingers
// through WebDriver BiDi (Firefox: no phone emulation, so the page learns of touch at the first
// finger; tests/browser/engines.txt says which tests need the emulated phone). A swipe looks around as far
// as the mouse turns for the same distance, a thumb on the floating stick walks at the documented
// speed and runs at the rim, both at once; the panel starts folded, opens and closes by a tap and
// its sliders drag; a changed setting is stored at once; the page neither scrolls nor zooms; the
// canvas follows rotation; folded, the overlays cover at most a sixth of the screen.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, openPage, caps } from '../lib/harness.mjs';
import { bound, steppedSeconds } from '../lib/bounds.mjs';

const env = useBrowser();

// Firefox grants pointer lock to the driven mouse here, and its moves under the lock arrive as
// motion far larger than the moves sent (97 degrees of turn for 100 px): there the mouse's turn is
// measured by a drag without the lock (the path a browser that refuses the lock takes), which
// Chromium measures under its lock.
const noPointerLock = () => { HTMLCanvasElement.prototype.requestPointerLock = function () {}; };
const OPEN = { ...(caps.mobile ? {} : { init: noPointerLock }) };

// Cheap frames (few blades, half resolution, no shadows): the walk is timed against the clock, and
// the camera moves at most 0.25 s a frame (App::frame), so frames must stay under that.
const QUERY = '?time=1&bladeCount=20000&renderScale=0.5&shadows=false&contactShadows=false';
const PHONE = caps.mobile ? { width: 390, height: 844, deviceScaleFactor: 3, mobile: true, timeout: 90000 }
  : { width: 390, height: 844, timeout: 90000 };
const PIXEL_RATIO = Math.min(PHONE.deviceScaleFactor || 1, 2);  // the canvas's (capped at 2)

// The touch stick (src/scene/Controls.h): dead zone 0.12 of the radius, walking speed growing to
// 4 m/s at 0.9 of it, running (12 m/s) at the rim; the radius is 60 CSS px (web/input.js).
const RADIUS = 60;
const stickSpeed = (push) => (push >= 0.9 ? 12 : 4 * Math.max(0, push - 0.12) / (0.9 - 0.12));

const camera = (page) => page.evaluate(() => window.grass.camera());
const frames = (page, n) => page.evaluate((k) => window.grass.frames(k), n);

// A finger dragged from (x, y) by (dx, dy) in `steps` moves, a frame apart.
async function swipe(p, id, x, y, dx, dy, steps = 8) {
  await p.touch('touchStart', [{ x, y, id }]);
  for (let i = 1; i <= steps; ++i) {
    await p.touch('touchMove', [{ x: x + (dx * i) / steps, y: y + (dy * i) / steps, id }]);
    await frames(p.page, 1);
  }
  await p.touch('touchEnd', []);
  await frames(p.page, 2);
}

// Holds a thumb on the stick, pushed `push` of the radius straight up, for `ms`; returns the metres
// walked and those the documented speed gives for the frames' clamped time (frameTimes()).
async function holdStick(p, push, ms) {
  const x = 90, y = 640;
  await p.touch('touchStart', [{ x, y, id: 7 }]);
  await p.touch('touchMove', [{ x, y: y - push * RADIUS, id: 7 }]);
  await frames(p.page, 1);
  // The camera and the frames' times read in one call each, so that no frame walks uncounted
  // between them; the first call forgets the earlier frames.
  const before = await p.page.evaluate(() => { window.grass.frameTimes(); return window.grass.camera(); });
  await new Promise((r) => setTimeout(r, ms));
  const { times, after } = await p.page.evaluate(() => ({ times: window.grass.frameTimes(), after: window.grass.camera() }));
  await p.touch('touchEnd', []);
  await frames(p.page, 2);
  const simSeconds = steppedSeconds(times);
  const wallSeconds = times.reduce((s, t) => s + t, 0) / 1000;
  return { walked: Math.hypot(after.x - before.x, after.z - before.z), expected: stickSpeed(push) * simSeconds,
    wallSeconds, yaw: [before.yaw, after.yaw], dir: Math.atan2(after.x - before.x, -(after.z - before.z)) * 180 / Math.PI };
}

test('a swipe turns the view as far as the mouse does; a thumb on the stick walks at the documented speed, runs at the rim, and both work at once', async () => {
  const p = await openPage(env.browser, env.server.url + QUERY, { ...PHONE, ...OPEN });
  try {
    const { page } = p;
    // An emulated phone has a coarse pointer from the start; elsewhere the first finger tells.
    assert.deepEqual(await page.evaluate(() => window.grass.input()), { touch: !!caps.mobile, gamepad: false });
    const sensitivity = (await page.evaluate(() => window.grass.settings())).mouseSensitivity;

    // Swipe 100 CSS px to the right on the right half: the view turns right.
    let c0 = await camera(page);
    await swipe(p, 1, 240, 420, 100, 0);
    let c1 = await camera(page);
    const touchTurn = c1.yaw - c0.yaw;
    assert.equal((await page.evaluate(() => window.grass.input())).touch, true, 'a finger makes the interface touch-sized');
    // The mouse dragging the same 100 px (headless Chromium refuses pointer lock: the drag looks).
    c0 = c1;
    await page.mouse.move(240, 420);
    await page.mouse.down();
    for (let i = 1; i <= 8; ++i) {
      await page.mouse.move(240 + (100 * i) / 8, 420);
      await frames(page, 1);
    }
    await page.mouse.up();
    await frames(page, 2);
    c1 = await camera(page);
    const mouseTurn = c1.yaw - c0.yaw;
    // Where the browser granted the lock, the first touch ends it (and counts for nothing: under
    // the lock every pointer reports the locked position).
    if (await page.evaluate(() => !!document.pointerLockElement)) {
      await p.touch('touchStart', [{ x: 300, y: 300, id: 2 }]);
      await p.touch('touchEnd', []);
      await page.waitForFunction(() => !document.pointerLockElement, null, { timeout: 5000 });
      await frames(page, 1);
      bound('yaw after the touch that ended the lock, against before', (await camera(page)).yaw, '==', c1.yaw);
    }
    bound('mouse drag of 100 px, turn off the sensitivity (deg)', Math.abs(mouseTurn - 100 * sensitivity), '<', 0.5,
      `the mouse turned ${mouseTurn} deg for 100 px`);
    bound('swipe to the right, turn (deg)', touchTurn, '>', 0);
    bound('swipe turn off the mouse turn (deg)', Math.abs(touchTurn - mouseTurn), '<=', 0.15 * mouseTurn,
      `swipe ${touchTurn} deg, mouse ${mouseTurn} deg`);
    bound('level swipe, pitch change (deg)', Math.abs(c1.pitch - c0.pitch), '<', 0.01);

    // A thumb at half the radius walks at the documented speed, in the view's direction.
    const walk = await holdStick(p, 0.5, 2000);
    bound('stick at half the radius, seconds of frames', walk.wallSeconds, '>', 1.5);
    bound('stick at half the radius, metres off the documented speed', Math.abs(walk.walked - walk.expected), '<=', 0.3 * walk.expected,
      `walked ${walk.walked.toFixed(2)} m; the documented ${stickSpeed(0.5).toFixed(2)} m/s gives ${walk.expected.toFixed(2)} m`);
    const off = Math.abs(((walk.dir - walk.yaw[0] + 540) % 360) - 180);
    bound('stick at half the radius, direction off the view (deg)', off, '<', 5,
      `walked ${walk.dir.toFixed(1)} deg, facing ${walk.yaw[0].toFixed(1)} deg`);
    // Pushed to the rim (and past it): a run.
    const run = await holdStick(p, 1.3, 1500);
    bound('stick at the rim, metres off the documented speed', Math.abs(run.walked - run.expected), '<=', 0.3 * run.expected,
      `ran ${run.walked.toFixed(2)} m, expected ${run.expected.toFixed(2)} m`);
    // The rim runs.
    bound('stick at the rim, metres run against the documented', run.walked / run.expected, '>', 0.7,
      `${run.walked} m in 1.5 s, expected ${run.expected} m`);
    bound('stick at the rim, metres run against the walk', run.walked, '>', 2 * walk.walked * (1.5 / 2),
      `${run.walked} m in 1.5 s against ${walk.walked} m in 2 s`);
    // The stick shows where the thumb is while held, and goes when it lifts.
    assert.equal(await page.evaluate(() => document.getElementById('stick').hidden), true);

    // Two thumbs: the stick walks while the other finger looks. The walk is read from the frame
    // after the stick is pushed (40 px up: 2/3 of the radius) to the frame after the last look, the
    // camera and the frames' times in one call each, so every frame counted walked.
    await p.touch('touchStart', [{ x: 90, y: 640, id: 3 }]);
    await p.touch('touchMove', [{ x: 90, y: 600, id: 3 }]);
    await frames(page, 1);
    assert.equal(await page.evaluate(() => document.getElementById('stick').hidden), false, 'the stick is drawn');
    c0 = await page.evaluate(() => { window.grass.frameTimes(); return window.grass.camera(); });
    await p.touch('touchMove', [{ x: 90, y: 600, id: 3 }, { x: 300, y: 400, id: 4 }]);
    for (let i = 1; i <= 6; ++i) {
      await p.touch('touchMove', [{ x: 90, y: 600, id: 3 }, { x: 300 - 10 * i, y: 400, id: 4 }]);
      await frames(page, 1);
    }
    const both = await page.evaluate(() => ({ times: window.grass.frameTimes(), c: window.grass.camera() }));
    c1 = both.c;
    await p.touch('touchEnd', []);
    await frames(page, 2);
    // A speed over the frames' seconds, not metres (0.7 to 12 m here as a distance, with the
    // frames' wall time): against the documented speed for the push, 1 but for rounding. Thumbs
    // that do not walk give 0; a walk at a wrong speed (a run, 4.3x) lands outside 0.9 to 1.1.
    const seconds = steppedSeconds(both.times);
    const speed = Math.hypot(c1.x - c0.x, c1.z - c0.z) / seconds;
    bound('two thumbs, walking speed while looking over the documented (low)', speed / stickSpeed(40 / RADIUS), '>', 0.9,
      `${speed.toFixed(3)} m/s over ${seconds.toFixed(3)} s; documented ${stickSpeed(40 / RADIUS).toFixed(3)} m/s`);
    bound('two thumbs, walking speed while looking over the documented (high)', speed / stickSpeed(40 / RADIUS), '<', 1.1,
      `${speed.toFixed(3)} m/s over ${seconds.toFixed(3)} s; documented ${stickSpeed(40 / RADIUS).toFixed(3)} m/s`);
    // The look finger's 60 px to the left turn as far as 60 px of the mouse (mouseSensitivity
    // degrees a pixel, kTouchLookScale 1), whatever the frames' times: off by at most 15 %, as the
    // swipe. No turn, or one to the right, is off by 100 % or more.
    bound("two thumbs, yaw turning left off the drag's turn (deg)", Math.abs(c1.yaw - c0.yaw - -60 * sensitivity), '<=', 0.15 * 60 * sensitivity,
      `${c0.yaw} -> ${c1.yaw}; 60 px at ${sensitivity} deg/px`);
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});

// The panel's layout in CSS px (window.grass.uiLayout) and a tap on a point.
const layout = (page) => page.evaluate(() => window.grass.uiLayout());
// The page's overlays (shown ones) whose box meets the rectangle `r` (CSS px), by id.
function overPanel(r) {
  return ['toolbar', 'controls', 'notice', 'link-box'].filter((id) => {
    const e = document.getElementById(id);
    if (!e || e.hidden || getComputedStyle(e).display === 'none') return false;
    const b = e.getBoundingClientRect();
    return b.width > 0 && b.x < r.x + r.w && b.x + b.width > r.x && b.y < r.y + r.h && b.y + b.height > r.y;
  });
}
const item = (l, label) => l.items.find((i) => i.label === label);
async function tap(p, x, y) {
  await p.touch('touchStart', [{ x, y, id: 11 }]);
  await p.touch('touchEnd', []);
  await frames(p.page, 3);
}

test('the panel starts folded; a tap opens it, a slider drags by touch and is stored at once, a tap folds it', async (t) => {
  const p = await openPage(env.browser, env.server.url + QUERY, { ...PHONE, ...OPEN });
  try {
    const { page } = p;
    if (!caps.mobile) await swipe(p, 1, 300, 600, 10, 0, 2);  // the first finger: touch-sized interface
    let l = await layout(page);
    assert.equal(l.folded, true, 'folded on a phone');
    const button = item(l, 'Settings');
    assert.ok(button, `a finger-sized button: ${JSON.stringify(button)}`);
    bound('Settings button width (CSS px)', button.w, '>=', 44, JSON.stringify(button));
    bound('Settings button height (CSS px)', button.h, '>=', 40, JSON.stringify(button));
    await tap(p, button.x + button.w / 2, button.y + button.h / 2);
    // The panel shows a frame after the tap that unfolds it (a new window is hidden for its first
    // frame), and a loaded engine may draw those frames late: wait for it, not for a frame count.
    await page.waitForFunction(() => window.grass.uiLayout().windows.some((w) => w.name === 'Grass settings'), null, { timeout: 20000 })
      .catch(() => {});
    l = await layout(page);
    assert.equal(l.folded, false, 'one tap opens it');
    const panel = l.windows.find((w) => w.name === 'Grass settings');
    assert.ok(panel, JSON.stringify(l.windows));
    bound('open panel width (CSS px)', panel.w, '<=', 390, JSON.stringify(l.windows));
    // Text and targets for fingers: a slider at least 30 CSS px tall.
    const pitch = item(l, 'Pitch');
    assert.ok(pitch, JSON.stringify(pitch));
    bound('pitch slider height (CSS px)', pitch.h, '>=', 30, JSON.stringify(pitch));
    t.diagnostic(`pitch slider at ${JSON.stringify(pitch)}, viewport ${JSON.stringify(await page.evaluate(() => [innerWidth, innerHeight]))}`);
    // The toolbar gives way to the open panel on a phone held upright, and nothing of the page's
    // overlays lies over it (the controls card, not yet dismissed on the emulated phone, included).
    assert.equal(await page.evaluate(() => getComputedStyle(document.getElementById('toolbar')).display), 'none');
    assert.deepEqual(await page.evaluate(overPanel, panel), [], 'overlays over the open panel');

    // Drag the pitch slider from its left quarter to its right end: the value follows the finger.
    const y = pitch.y + pitch.h / 2;
    await p.touch('touchStart', [{ x: pitch.x + pitch.w * 0.25, y, id: 12 }]);
    await frames(page, 2);
    const low = (await page.evaluate(() => window.grass.settings())).lightPitch;
    for (let i = 1; i <= 6; ++i) {
      await p.touch('touchMove', [{ x: pitch.x + pitch.w * (0.25 + 0.12 * i), y, id: 12 }]);
      await frames(page, 1);
    }
    await p.touch('touchEnd', []);
    await frames(page, 2);
    const high = (await page.evaluate(() => window.grass.settings())).lightPitch;
    // The slider spans -90..90 degrees: a quarter in is about -45 (less the grab's half width at
    // each end, within 8 % of the span), the right end 90.
    bound('pitch slider, first touch off -45 deg (deg)', Math.abs(low - -45), '<', 0.08 * 180, `the first touch set ${low} deg`);
    bound('pitch slider dragged right, pitch (deg)', high, '>', 80);
    // Stored at once: within a second, with no reload or page hide.
    await new Promise((r) => setTimeout(r, 1000));
    const stored = JSON.parse(await page.evaluate(() => localStorage.getItem('grass-renderer.settings')));
    assert.equal(Number(stored.settings.lightPitch), high, JSON.stringify(stored));

    // The title bar's close button folds it again.
    l = await layout(page);
    const close = item(l, 'Close');
    await tap(p, close.x + close.w / 2, close.y + close.h / 2);
    l = await layout(page);
    assert.equal(l.folded, true, 'a tap on the close button folds it');
    assert.equal(await page.evaluate(() => getComputedStyle(document.getElementById('toolbar')).display), 'flex');
    // The card comes back with the panel folded where no touch on the scene dismissed it yet (the
    // emulated phone's taps here were all on the panel).
    if (caps.mobile)
      assert.notEqual(await page.evaluate(() => getComputedStyle(document.getElementById('controls')).display), 'none');
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});

// Every pixel of the viewport covered by one of the overlays: the interface's windows and the
// page's visible overlay elements, as a fraction of the screen.
function coveredFraction() {
  const W = window.innerWidth, H = window.innerHeight;
  const cells = new Uint8Array(W * H);
  const fill = (x, y, w, h) => {
    for (let j = Math.max(0, Math.floor(y)); j < Math.min(H, Math.ceil(y + h)); ++j)
      for (let i = Math.max(0, Math.floor(x)); i < Math.min(W, Math.ceil(x + w)); ++i) cells[j * W + i] = 1;
  };
  for (const w of window.grass.uiLayout().windows) fill(w.x, w.y, w.w, w.h);
  for (const id of ['toolbar', 'controls', 'notice', 'status', 'link-box', 'stick']) {
    const e = document.getElementById(id);
    if (!e || e.hidden || getComputedStyle(e).display === 'none') continue;
    const r = e.getBoundingClientRect();
    fill(r.x, r.y, r.width, r.height);
  }
  let n = 0;
  for (const c of cells) n += c;
  return n / (W * H);
}

test('folded, the overlays cover at most a sixth of the phone; the card names the touch controls', async () => {
  const p = await openPage(env.browser, env.server.url + QUERY, { ...PHONE, ...OPEN });
  try {
    const { page } = p;
    const text = await page.textContent('#controls');
    for (const word of ['left thumb', 'walk', 'rim', 'run', 'drag', 'look'])
      assert.ok(text.includes(word), `the touch card mentions '${word}': ${text}`);
    assert.ok(!text.includes('Click to walk') && !text.includes('WASD'), text);
    assert.equal(await page.evaluate(() => document.getElementById('controls').hidden), false);
    const first = await page.evaluate(coveredFraction);
    bound('upright: share of the screen under the overlays', first, '<=', 1 / 6);
    // Landscape too.
    await page.setViewportSize({ width: 844, height: 390 });
    await frames(page, 3);
    const wide = await page.evaluate(coveredFraction);
    bound('landscape: share of the screen under the overlays', wide, '<=', 1 / 6);
    // The first touch on the scene dismisses the card.
    await swipe(p, 1, 600, 200, 20, 0, 2);
    assert.equal(await page.evaluate(() => document.getElementById('controls').hidden), true);
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});

test('swipes, a pinch and a double tap neither scroll nor zoom the page; rotation keeps the canvas the viewport\'s size', async () => {
  const p = await openPage(env.browser, env.server.url + QUERY, { ...PHONE, ...OPEN });
  try {
    const { page } = p;
    await swipe(p, 1, 200, 700, 0, -300);   // a swipe up (would scroll a document)
    await swipe(p, 2, 200, 150, 0, 400);    // a swipe down from the top (pull to refresh)
    // A pinch: two fingers moving apart, and the browser's own pinch gesture.
    await p.touch('touchStart', [{ x: 180, y: 400, id: 5 }, { x: 210, y: 420, id: 6 }]);
    for (let i = 1; i <= 6; ++i)
      await p.touch('touchMove', [{ x: 180 - 20 * i, y: 400 - 20 * i, id: 5 }, { x: 210 + 20 * i, y: 420 + 20 * i, id: 6 }]);
    await p.touch('touchEnd', []);
    if (p.cdp) await p.cdp('Input.synthesizePinchGesture', { x: 195, y: 420, scaleFactor: 2.5, relativeSpeed: 800 });
    // A double tap.
    for (let i = 0; i < 2; ++i) {
      await p.touch('touchStart', [{ x: 300, y: 500, id: 8 }]);
      await p.touch('touchEnd', []);
      await new Promise((r) => setTimeout(r, 80));
    }
    await frames(page, 3);
    const view = await page.evaluate(() => ({ scale: window.visualViewport.scale, scrollX: window.scrollX, scrollY: window.scrollY,
      top: window.visualViewport.offsetTop, selection: String(window.getSelection()) }));
    bound('after the gestures, page zoom', view.scale, '==', 1);
    bound('after the gestures, page scrolled across (px)', view.scrollX, '==', 0);
    bound('after the gestures, page scrolled down (px)', view.scrollY, '==', 0);
    bound('after the gestures, visual viewport offset (px)', view.top, '==', 0);
    assert.equal(view.selection, '');

    // Upright, then turned to landscape: the canvas is the viewport's size and its pixels the
    // size times the device pixel ratio (capped at 2), never stretched.
    const size = () => page.evaluate(() => {
      const c = document.getElementById('canvas');
      return { css: [c.clientWidth, c.clientHeight], px: [c.width, c.height], view: [window.innerWidth, window.innerHeight] };
    });
    const k = PIXEL_RATIO;
    assert.deepEqual(await size(), { css: [390, 844], px: [390 * k, 844 * k], view: [390, 844] });
    await page.setViewportSize({ width: 844, height: 390 });
    await frames(page, 3);
    assert.deepEqual(await size(), { css: [844, 390], px: [844 * k, 390 * k], view: [844, 390] });
    const stats = await page.evaluate(() => window.grass.stats());
    assert.deepEqual([stats.width, stats.height], [844 * k, 390 * k], 'the frame is drawn at the new size');
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});
