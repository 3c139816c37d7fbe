// Behaviour of the scene in the browser, checked on pixels: each setting changes the picture the
// way it should. One page, 320x180, animation clock frozen.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launchBrowser, startServer, openPage, capture } from '../lib/harness.mjs';
import { meanColor, greenFraction, compare } from '../lib/pixels.mjs';
import { bound, steppedSeconds } from '../lib/bounds.mjs';
import { GOLDEN, HILL_SHADOW, cameraArg, query } from '../lib/scenes.mjs';

let browser, server, p;
const set = (s) => p.page.evaluate((x) => window.grass.set(x), s);
const camera = (c) => p.page.evaluate((x) => window.grass.camera(x), c);
const shot = () => capture(p.page);

before(async () => {
  browser = await launchBrowser();
  server = await startServer('/');
  const url = `${server.url}?probe=false&${query(GOLDEN.settings)}&camera=${cameraArg(GOLDEN.camera)}&time=${GOLDEN.time}`;
  p = await openPage(browser, url, { width: 320, height: 180 });
});
after(async () => {
  await p?.close();
  await browser?.close();
  await server?.close();
});

test('bladeCount 0 shows bare ground where 200,000 blades cover it', async () => {
  const near = { y0: 0.7, y1: 1.0 };
  await set({ bladeCount: 0 });
  const bare = greenFraction(await shot(), near);
  await set({ bladeCount: 200000 });
  const covered = greenFraction(await shot(), near);
  bound('bladeCount 0: near ground green share', bare, '<', 0.03);
  // Measured 0.20 (0.31 with the meadow's clumps, patches and contact shadows off: straw-coloured
  // blades of dry patches and shaded blades are not green-dominant pixels).
  bound('bladeCount 200000: near ground green share', covered, '>', 0.15);
  const stats = await p.page.evaluate(() => window.grass.stats());
  assert.equal(stats.bladeCount, 200000);
});

test('shadows darken the slope behind the hill that shadows-off leaves lit', async () => {
  await set({ ...HILL_SHADOW.settings, bladeCount: 50000 });
  await camera(HILL_SHADOW.camera);
  await set({ shadows: false });
  const lit = meanColor(await shot(), HILL_SHADOW.region).luma;
  await set({ shadows: true });
  const shadowed = meanColor(await shot(), HILL_SHADOW.region).luma;
  // At a 7 degree sun the sky's indirect light is about as strong as the direct light on this
  // slope, so losing the direct part takes off 10-20 %.
  bound('hill shadow: slope luma shadowed, against lit', shadowed, '<', lit * 0.92, `lit ${lit.toFixed(1)}`);
  bound('hill shadow: slope luma lit minus shadowed', lit - shadowed, '>', 4, `shadowed ${shadowed.toFixed(1)} vs lit ${lit.toFixed(1)}`);
});

test('ambientOcclusion 0 darkens the shaded areas', async () => {
  // Same hill shadow: there only indirect light reaches the ground.
  await set({ shadows: true, ambientOcclusion: 0.75 });
  const withAo = meanColor(await shot(), HILL_SHADOW.region).luma;
  await set({ ambientOcclusion: 0 });
  const noAo = meanColor(await shot(), HILL_SHADOW.region).luma;
  bound('hill shadow: luma with AO 0, against AO 0.75', noAo, '<', withAo * 0.8, `AO 0.75: ${withAo.toFixed(1)}`);
  await p.page.evaluate(() => window.grass.reset());
});

test('lightColor tints the lit ground', async () => {
  await set({ ...GOLDEN.settings, bladeCount: 0 });
  await camera(GOLDEN.camera);
  const ground = { y0: 0.6, y1: 1.0 };
  const white = meanColor(await shot(), ground);
  await set({ lightColor: '#ff3020' });
  const red = meanColor(await shot(), ground);
  // The sky's bluish indirect light stays, so the tint is partial.
  bound('red light: ground r/b, against white light', red.r / red.b, '>', (white.r / white.b) * 1.15, `white ${(white.r / white.b).toFixed(2)}`);
  bound('red light: ground r/g, against white light', red.r / red.g, '>', (white.r / white.g) * 1.15, `white ${(white.r / white.g).toFixed(2)}`);
  bound('red light: ground green, against white light', red.g, '<', white.g);
  // The sun above the air lights the sky too: back to white for the tests after this one.
  await set({ lightColor: '#ffffff' });
});

test('skyColor changes the sky', async () => {
  const skyRegion = { y0: 0.0, y1: 0.2 };
  await set({ lightColor: '#ffffff' });
  const before = meanColor(await shot(), skyRegion);
  await set({ skyColor: '#ff8800' });
  const after = meanColor(await shot(), skyRegion);
  bound('default sky: blue, against red', before.b, '>', before.r);
  bound('orange sky: red, against blue', after.r, '>', after.b + 40, `b=${after.b.toFixed(0)}`);
});

test('reset restores the defaults', async () => {
  await set({ lightPitch: 60, skyColor: '#000000', shadows: false, windSpeed: 11 });
  const changed = await p.page.evaluate(() => window.grass.settings());
  assert.equal(changed.lightPitch, 60);
  const after = await p.page.evaluate(() => window.grass.reset());
  const defaults = await p.page.evaluate(() => window.grass.defaults());
  assert.deepEqual(after, defaults);
  assert.deepEqual(await p.page.evaluate(() => window.grass.settings()), defaults);
  await set({ ui: false });
});

test('set clamps, ignores what does not parse, and reports it', async () => {
  const before = p.messages.length;
  const s = await set({ ambientOcclusion: 5, lightIntensity: 'bright', bladeCount: 1e12 });
  assert.equal(s.ambientOcclusion, 1);
  assert.equal(s.lightIntensity, (await p.page.evaluate(() => window.grass.defaults())).lightIntensity);
  assert.equal(s.bladeCount, 16777216);
  await set({ bladeCount: 20000 });
  const warnings = p.messages.slice(before);
  bound('set with bad values: warnings', warnings.length, '==', 3, warnings.join('\n'));
  assert.ok(warnings.some((w) => /lightIntensity/.test(w)));
  p.messages.length = before;
  await set({ bladeCount: 20000 });
});

test('W walks the camera forward and its height follows the terrain', async () => {
  await camera({ x: 0, z: 0, yaw: 90, pitch: 0 });  // looking towards +X
  const start = await camera();
  await p.page.keyboard.down('KeyW');
  // The key is down from the frame before the timed ones on: the camera and the frames' times are
  // read in one call at each end, so the metres walked belong to exactly the frames timed.
  await p.page.evaluate(() => window.grass.frames(1));
  const r = await p.page.evaluate(async () => {
    window.grass.frameTimes();
    const a = window.grass.camera();
    await window.grass.frames(20);
    return { a, b: window.grass.camera(), times: window.grass.frameTimes() };
  });
  await p.page.keyboard.up('KeyW');
  const end = await camera();
  // A rate over the seconds the frames stepped (each clamped to 0.25 s, as the app clamps them),
  // not a distance: the metres grow with the frames' wall time (7.2 to 11.8 m in two runs, one of
  // them on a busy machine). The walk is Walker::kWalkSpeed (4 m/s) times each frame's step, so the
  // ratio is 1 but for rounding; W that does not walk gives 0, a run (3x) lands outside.
  const seconds = steppedSeconds(r.times);
  const walkSpeed = (r.b.x - r.a.x) / seconds / 4;
  const detail = `${(r.b.x - r.a.x).toFixed(3)} m along +X in ${seconds.toFixed(3)} s over ${r.times.length} frames`;
  bound('W for 20 frames: frames timed', r.times.length, '==', 20, detail);
  bound('W: walking speed along +X over the documented (low)', walkSpeed, '>', 0.9, detail);
  bound('W: walking speed along +X over the documented (high)', walkSpeed, '<', 1.1, detail);
  bound('W for 20 frames: sideways drift (m)', Math.abs(end.z - start.z), '<', 0.01);
  const ground = await p.page.evaluate(([x, z]) => window.grass.heightAt(x, z), [end.x, end.z]);
  bound('after walking: eye height error (m)', Math.abs(end.y - (ground + 1.65)), '<', 1e-3, `eye height ${end.y} over ground ${ground}`);
  assert.notEqual(start.y, end.y, 'the height changed with the ground');
});

test('wind changes the picture over time and freeze stops it', async () => {
  await set({ ...GOLDEN.settings, bladeCount: 100000, windSpeed: 6 });
  await camera(GOLDEN.camera);
  await p.page.evaluate(() => window.grass.freeze(1.0));
  const a = await shot();
  await p.page.evaluate(() => window.grass.freeze(2.0));
  const b = await shot();
  const c = await shot();
  bound('wind, clock 1 s to 2 s: mean difference', compare(a, b).meanAbs, '>', 2);
  bound('frozen clock: mean difference between frames', compare(b, c).meanAbs, '==', 0);
  // Without wind, time changes nothing.
  await set({ windSpeed: 0 });
  const d = await shot();
  await p.page.evaluate(() => window.grass.freeze(5.0));
  const e = await shot();
  bound('no wind, clock moved: mean difference', compare(d, e).meanAbs, '<', 0.01);
  assert.deepEqual(p.messages, []);
});
