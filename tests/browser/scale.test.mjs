// Scale in the browser: a blade-count change takes effect on the next frame with nothing rebuilt,
// and moving slowly does not make blades pop (level of detail and thinning fade).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launchBrowser, startServer, openPage, capture } from '../lib/harness.mjs';
import { compare, differsFraction } from '../lib/pixels.mjs';
import { bound } from '../lib/bounds.mjs';

let browser, server, p;
before(async () => {
  browser = await launchBrowser();
  server = await startServer('/');
  // No trampling: its trail springs back on the wall clock, so frames a moment apart would differ
  // where the camera walked; these tests compare draw paths and levels of detail only.
  p = await openPage(browser, `${server.url}?probe=false&ui=false&time=1&windSpeed=0&bladeCount=300000&trampling=false`, { width: 320, height: 180 });
});
after(async () => {
  await p?.close();
  await browser?.close();
  await server?.close();
});

test('a blade-count change takes effect on the next frame', async () => {
  const r = await p.page.evaluate(async () => {
    const g = window.grass;
    await g.frames(2);
    const before = g.stats();
    g.set({ bladeCount: 600000 });
    await g.frames(1);
    return { before, after: g.stats() };
  });
  assert.equal(r.before.bladeCount, 300000);
  assert.equal(r.after.bladeCount, 600000);
  bound('bladeCount 600000: bytes per blade', r.after.bytesPerBlade, '==', 0);
  bound('blades drawn the frame after 300000 -> 600000, against before', r.after.bladesDrawn, '>', r.before.bladesDrawn * 1.5,
    `${r.before.bladesDrawn} -> ${r.after.bladesDrawn} blades drawn`);
  assert.deepEqual(p.messages, []);
});

// Fraction of pixels that change a lot between consecutive frames of a slow walk (3 cm a frame, no
// wind): blades popping in or out show up as such pixels.
async function flicker(reference) {
  await p.page.evaluate((r) => window.grass.set({ reference: r, bladeCount: 300000 }), reference);
  let prev = null, sum = 0, n = 0;
  for (let i = 0; i < 8; ++i) {
    await p.page.evaluate((z) => window.grass.camera({ x: -6, z, yaw: 10, pitch: -4 }), 20 - i * 0.03);
    const img = await capture(p.page);
    if (prev) { sum += compare(prev, img, 80).fractionOver; ++n; }
    prev = img;
  }
  return sum / n;
}

test('a slow camera move does not make blades pop', async (t) => {
  const optimized = await flicker(false);
  const reference = await flicker(true);  // no LOD and no thinning: only real parallax changes
  t.diagnostic(`optimized ${(optimized * 100).toFixed(3)} %, reference ${(reference * 100).toFixed(3)} % of pixels jump per frame`);
  bound('slow walk: share of pixels that jump a frame, optimized against reference', optimized, '<=', reference * 1.5 + 0.002,
    `optimized ${(optimized * 100).toFixed(3)} % vs reference ${(reference * 100).toFixed(3)} % of pixels jump per frame`);
  await p.page.evaluate(() => window.grass.set({ reference: false }));
});

test('WEBGL_multi_draw batches the tile draws and draws the same picture; without it the page draws tile by tile', async (t) => {
  // Chromium (ANGLE) and WebKit offer the extension; Firefox on llvmpipe does not.
  const offered = await p.page.evaluate(() => !!document.createElement('canvas').getContext('webgl2').getExtension('WEBGL_multi_draw'));
  t.diagnostic(offered ? 'WEBGL_multi_draw offered: batched draws' : 'no WEBGL_multi_draw: the per-tile fallback');
  await p.page.evaluate(() => window.grass.camera({ x: -8, z: 22, yaw: 20, pitch: -6 }));
  await p.page.evaluate(() => window.grass.set({ multiDraw: false }));
  const single = await capture(p.page);
  const singleStats = await p.page.evaluate(() => window.grass.stats());
  await p.page.evaluate(() => window.grass.set({ multiDraw: true }));
  const multi = await capture(p.page);
  const multiStats = await p.page.evaluate(() => window.grass.stats());
  assert.equal(singleStats.multiDraw, false);
  assert.equal(multiStats.multiDraw, offered, 'multiDraw is used exactly where the browser offers the extension');
  bound('multiDraw: instances drawn, against per-tile draws', multiStats.instancesDrawn, '==', singleStats.instancesDrawn);
  if (offered) bound('multiDraw offered: draw calls x 4, against per-tile draws', multiStats.drawCalls * 4, '<', singleStats.drawCalls,
    `${singleStats.drawCalls} draws -> ${multiStats.drawCalls}`);
  else bound('multiDraw not offered: draw calls, against per-tile draws', multiStats.drawCalls, '==', singleStats.drawCalls,
    'without the extension: the same per-tile draws');
  bound('multiDraw: mean difference from per-tile draws', compare(single, multi).meanAbs, '<', 0.05);
  assert.deepEqual(p.messages, []);
});

// Bounded cost (scene/ScreenDensity.h): past what the screen can show, more blades draw no more
// instances, and the picture keeps its cover. The URL's absurd count (clamped to 16,777,216 in the
// 100 m field, 1,700 blades a square metre) must leave the page answering.
test('past the screen\'s cap more blades cost no more and cover as much', async (t) => {
  const view = async (bladeCount) => {
    const started = Date.now();  // from the set on: work the count asks for at once counts too
    await p.page.evaluate((n) => { window.grass.set({ bladeCount: n }); window.grass.camera({ x: 0, z: 0, yaw: 0, pitch: -8 }); }, bladeCount);
    const img = await capture(p.page);
    const ms = Date.now() - started;
    return { img, ms, stats: await p.page.evaluate(() => window.grass.stats()) };
  };
  const bare = await view(0);
  const m1 = await view(1000000);
  const m4 = await view(4000000);
  const huge = await view('1e12');
  const lower = { y0: 0.5, y1: 1 };
  const cover = (v) => differsFraction(v.img, bare.img, lower);
  const row = (name, v) => `${name}: ${v.stats.instancesDrawn} instances, cover ${cover(v).toFixed(3)}, capture ${v.ms} ms`;
  t.diagnostic([row('1M', m1), row('4M', m4), row('16.7M', huge)].join('; '));
  assert.equal(huge.stats.bladeCount, 16777216);
  bound('16.7 M blades: instances drawn, against 1 M', huge.stats.instancesDrawn, '<', m1.stats.instancesDrawn * 2,
    `16.7 M blades draw ${huge.stats.instancesDrawn} instances, 1 M ${m1.stats.instancesDrawn}`);
  bound('16.7 M blades: instances drawn, against 4 M', huge.stats.instancesDrawn, '<', m4.stats.instancesDrawn * 1.3,
    `4 M ${m4.stats.instancesDrawn}`);
  // Measured at 320x180: 0.628 of the lower frame covered with 1 M, 0.601 with 4 M and 16.7 M (the
  // denser canopy hides more of the bright flowers and ground texture between the blades).
  bound('16.7 M blades: lower frame cover, against 1 M', cover(huge), '>=', cover(m1) * 0.9, `1 M ${cover(m1).toFixed(3)}`);
  bound('1 M blades: lower frame cover', cover(m1), '>', 0.5);
  // The page answers at the absurd count as at 4 M: each count set and its picture taken once
  // more, in turns, and the quicker of each count's two held against the other. A wall time alone
  // moved with the machine (2.3 to 11.5 s over five runs beside other work, against a bound of
  // 15 s); the two counts of the same minute move together. Catches work that grows with the
  // count (placing or storing 16.7 M blades, 4.2x the 4 M's), which the instances drawn above do
  // not see.
  const m4b = await view(4000000);
  const hugeB = await view(16777216);  // the clamped count itself: the clamp is reported once
  const ratio = Math.min(huge.ms, hugeB.ms) / Math.min(m4.ms, m4b.ms);
  bound('16.7 M blades: capture time, against 4 M in turns', ratio, '<', 3,
    `16.7 M ${huge.ms} and ${hugeB.ms} ms, 4 M ${m4.ms} and ${m4b.ms} ms`);
  await p.page.evaluate(() => window.grass.set({ bladeCount: 300000 }));
  // The one message expected: the clamp of the absurd count.
  assert.deepEqual(p.messages.filter((m) => !/'bladeCount': '1e12': out of range \[0, 16777216\], clamped to 16777216/.test(m)), []);
  bound('absurd bladeCount: messages (the clamp, reported once)', p.messages.length, '==', 1);
});
