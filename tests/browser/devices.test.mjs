// Devices besides the keyboard and mouse, in every engine: a gamepad (a stand-in for
// navigator.getGamepads in the standard mapping, injected before the page loads: no engine's
// driver has a real one) walks, looks, runs with a shoulder button and can be plugged in and out at
// any time; the controls card then names it. The Fullscreen button shows where the Fullscreen API
// exists and is hidden where it does not (iPhone Safari).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, openPage } from '../lib/harness.mjs';
import { bound, steppedSeconds } from '../lib/bounds.mjs';

const env = useBrowser();

const QUERY = '?time=1&ui=false&bladeCount=5000&shadows=false&renderScale=0.5';

// window.__pad: the pad's state, changed by the test between frames; __pad.present false unplugs
// it. A standard-mapped pad: 4 axes, 17 buttons of {pressed, value}.
function standInGamepad() {
  const buttons = Array.from({ length: 17 }, () => ({ pressed: false, touched: false, value: 0 }));
  const pad = { id: 'Test pad (standard)', index: 0, connected: true, mapping: 'standard', timestamp: 0,
    axes: [0, 0, 0, 0], buttons };
  window.__pad = { present: true, pad };
  navigator.getGamepads = () => (window.__pad.present ? [window.__pad.pad, null, null, null] : [null, null, null, null]);
}

// The documented speeds: Walker::kWalkSpeed (src/app/Walker.h); the right stick at the rim,
// kPadLookRate and kPadPitchRate (src/app/Controls.h).
const kWalkSpeed = 4, kPadLookRate = 150, kPadPitchRate = 100;

const camera = (page) => page.evaluate(() => window.grass.camera());
const frames = (page, n) => page.evaluate((k) => window.grass.frames(k), n);
const setPad = (page, patch) => page.evaluate((pt) => {
  const pad = window.__pad.pad;
  if (pt.axes) pad.axes = pt.axes;
  for (const [i, on] of Object.entries(pt.buttons || {})) pad.buttons[i] = { pressed: on, touched: on, value: on ? 1 : 0 };
  if ('present' in pt) window.__pad.present = pt.present;
  pad.timestamp += 1;
}, patch);

// Metres walked over `n` frames with the pad as set, the camera before and after, and the seconds
// those frames moved by (each frame's step, as the app limits it). All in one call in the page, so
// no frame runs between the readings and the frames counted. `pose` (optional) is set just before
// the first reading (a yaw and pitch from which the turn neither wraps nor meets the +-89 limit).
async function over(page, n, pose) {
  const r = await page.evaluate(async ({ k, pose }) => {
    if (pose) window.grass.camera(pose);
    window.grass.frameTimes();
    const a = window.grass.camera();
    await window.grass.frames(k);
    const b = window.grass.camera();
    return { a, b, times: window.grass.frameTimes() };
  }, { k: n, pose });
  const seconds = steppedSeconds(r.times);
  return { a: r.a, b: r.b, seconds, frames: r.times.length, walked: Math.hypot(r.b.x - r.a.x, r.b.z - r.a.z) };
}

test('a gamepad walks with the left stick, looks with the right, runs with a shoulder, and comes and goes', async () => {
  const p = await openPage(env.browser, env.server.url + QUERY, { width: 480, height: 270, init: standInGamepad });
  try {
    const { page } = p;
    await frames(page, 2);
    assert.equal((await page.evaluate(() => window.grass.input())).gamepad, true, 'the pad is seen');
    const card = await page.textContent('#controls');
    assert.ok(card.includes('gamepad') && card.includes('left stick') && card.includes('right stick'), card);

    // At rest: nothing moves.
    let r = await over(page, 4);
    bound('pad at rest, metres walked', r.walked, '<', 1e-6, JSON.stringify(r));
    bound('pad at rest, yaw after against before', r.b.yaw, '==', r.a.yaw, JSON.stringify(r));
    // A stick resting a little off centre (inside the dead zone) does not drift.
    await setPad(page, { axes: [0.08, -0.1, 0.1, 0.05] });
    r = await over(page, 4);
    bound('sticks in the dead zone, metres walked', r.walked, '<', 1e-6, JSON.stringify(r));
    bound('sticks in the dead zone, yaw after against before', r.b.yaw, '==', r.a.yaw, JSON.stringify(r));
    bound('sticks in the dead zone, pitch after against before', r.b.pitch, '==', r.a.pitch, JSON.stringify(r));

    // Left stick up: walks forward, along the view.
    await setPad(page, { axes: [0, -1, 0, 0] });
    await frames(page, 1);
    r = await over(page, 8);
    // The frames walked are the frames timed.
    bound('left stick up, frames timed over 8 drawn', r.frames, '==', 8);
    const walkSeconds = r.seconds;
    // Rates over the seconds the frames stepped, not distances: a distance grows with the frames'
    // wall time, which a loaded machine moves most (the metres walked were 1.1 to 4.2 here). The
    // walk is the documented speed (Walker::kWalkSpeed, 4 m/s) times each frame's step, so the
    // ratio is 1 but for rounding; a stick that does not walk gives 0, one at a wrong speed (a
    // run, 3x) lands outside 0.9 to 1.1.
    bound('left stick up, walking speed over the documented (low)', r.walked / walkSeconds / kWalkSpeed, '>', 0.9,
      `${r.walked} m in ${walkSeconds} s`);
    bound('left stick up, walking speed over the documented (high)', r.walked / walkSeconds / kWalkSpeed, '<', 1.1,
      `${r.walked} m in ${walkSeconds} s`);
    const dir = Math.atan2(r.b.x - r.a.x, -(r.b.z - r.a.z)) * 180 / Math.PI;
    bound('left stick up, direction off the view (deg)', Math.abs(((dir - r.a.yaw + 540) % 360) - 180), '<', 5,
      `walked ${dir} deg facing ${r.a.yaw} deg`);
    const walkSpeed = r.walked / walkSeconds;
    // A shoulder button runs: about three times as fast.
    await setPad(page, { buttons: { 5: true } });
    await frames(page, 1);
    r = await over(page, 8);
    const runSeconds = r.seconds;
    const ratio = (r.walked / runSeconds) / walkSpeed;
    bound('shoulder button, run speed over walk speed (low)', ratio, '>', 2.4);
    bound('shoulder button, run speed over walk speed (high)', ratio, '<', 3.6);
    await setPad(page, { axes: [0, 0, 0, 0], buttons: { 5: false } });

    // Right stick to the right: turns right; down: looks down. Rates over the frames' seconds, as
    // the walk: the rim turns kPadLookRate (150 deg/s) in yaw and two thirds of it in pitch, times
    // each frame's step. From yaw 0 the turn of 4 frames (at most 1 s, 150 deg) does not wrap;
    // from pitch 60 the look down (at most 100 deg) does not meet the -89 limit.
    await setPad(page, { axes: [0, 0, 1, 0] });
    await frames(page, 1);
    r = await over(page, 4, { yaw: 0, pitch: 0 });
    const yawRate = (r.b.yaw - r.a.yaw) / r.seconds;
    bound('right stick right, yaw rate over the documented (low)', yawRate / kPadLookRate, '>', 0.9,
      `turned ${r.a.yaw} -> ${r.b.yaw} deg in ${r.seconds} s`);
    bound('right stick right, yaw rate over the documented (high)', yawRate / kPadLookRate, '<', 1.1,
      `turned ${r.a.yaw} -> ${r.b.yaw} deg in ${r.seconds} s`);
    bound('right stick right, metres walked', r.walked, '<', 1e-6);
    await setPad(page, { axes: [0, 0, 0, 1] });
    await frames(page, 1);
    r = await over(page, 4, { pitch: 60 });
    const pitchRate = (r.a.pitch - r.b.pitch) / r.seconds;  // positive: looking down
    bound('right stick down, pitch rate down over the documented (low)', pitchRate / kPadPitchRate, '>', 0.9,
      `looked down ${r.a.pitch} -> ${r.b.pitch} deg in ${r.seconds} s`);
    bound('right stick down, pitch rate down over the documented (high)', pitchRate / kPadPitchRate, '<', 1.1,
      `looked down ${r.a.pitch} -> ${r.b.pitch} deg in ${r.seconds} s`);

    // Unplugged while pushed: the walker stops, the card forgets the pad; plugged back in: it walks.
    await setPad(page, { axes: [0, -1, 0, 0], present: false });
    await frames(page, 2);
    r = await over(page, 4);
    bound('unplugged pad pushed, metres walked', r.walked, '<', 1e-6);
    assert.equal((await page.evaluate(() => window.grass.input())).gamepad, false);
    assert.ok(!(await page.textContent('#controls')).includes('gamepad'));
    await setPad(page, { present: true });
    await frames(page, 2);
    r = await over(page, 4);
    // Its speed, as the first walk's (0.32 to 0.84 m here as a distance): a replugged pad that
    // does not walk gives 0.
    bound('pad plugged back in, walking speed over the documented (low)', r.walked / r.seconds / kWalkSpeed, '>', 0.9,
      `${r.walked} m in ${r.seconds} s`);
    bound('pad plugged back in, walking speed over the documented (high)', r.walked / r.seconds / kWalkSpeed, '<', 1.1,
      `${r.walked} m in ${r.seconds} s`);
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});

test('the Fullscreen button shows where the Fullscreen API exists, and not where it is missing', async () => {
  let p = await openPage(env.browser, env.server.url + QUERY, { width: 480, height: 270 });
  try {
    const api = await p.page.evaluate(() => typeof document.documentElement.requestFullscreen === 'function' && document.fullscreenEnabled === true);
    const shown = await p.page.evaluate(() => !document.getElementById('fullscreen').hidden);
    assert.equal(shown, api, `the API ${api ? 'exists' : 'is missing'} here; the button ${shown ? 'shows' : 'is hidden'}`);
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
  // As on iPhone Safari: no Fullscreen API at all.
  p = await openPage(env.browser, env.server.url + QUERY, {
    width: 480, height: 270,
    init: () => {
      delete Element.prototype.requestFullscreen;
      delete Element.prototype.webkitRequestFullscreen;
      Object.defineProperty(Document.prototype, 'fullscreenEnabled', { get: () => undefined, configurable: true });
    },
  });
  try {
    assert.equal(await p.page.evaluate(() => document.getElementById('fullscreen').hidden), true);
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});
