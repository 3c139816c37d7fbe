// The panel's paint tool on the page: with "Grass out" on, a mouse drag over the scene paints the
// ground bare under the pointer (grassAt there drops to about 0, a point well away keeps its grass)
// instead of turning the view, asks for no pointer lock, draws the brush ring, lets the keyboard
// walk meanwhile; "Download grass map" then saves the map as grass-map.png, the same PNG that
// grass.grassMapPng() gives. One page load.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { PNG } from 'pngjs';
import { useBrowser, openPage, capture } from '../lib/harness.mjs';
import { greenFraction } from '../lib/pixels.mjs';
import { bound } from '../lib/bounds.mjs';
import { query } from '../lib/scenes.mjs';

const env = useBrowser();

const W = 640, H = 400;
// Still air and a clear sky: nothing moves in the pictures compared but the paint. Fewer blades
// than the default keep each frame cheap on a software GPU; the density is what is measured.
const SETTINGS = { seed: 1337, windSpeed: 0, gustiness: 0, cloudCover: 0, rain: 0, bladeCount: 60000, shadowCascades: 1 };
// On the meadow's first slope, looking 25 degrees down: the ground fills most of the picture.
const VIEW = { x: -8, z: 22, yaw: 20, pitch: -25 };
// The drag, CSS pixels: across the right half of the ground, clear of the panel (left) and above
// the controls card (bottom right).
const FROM = { x: 420, y: 150 }, TO = { x: 620, y: 150 };

// The test's own ray onto the ground (not the program's): the walker's camera is a 60-degree
// perspective from its pose; march along the ray with heightAt in 2 cm steps, then bisect.
function groundUnder(page, px, py) {
  return page.evaluate(({ px, py, W, H }) => {
    const c = window.grass.camera();
    const rad = Math.PI / 180, yaw = c.yaw * rad, pitch = c.pitch * rad;
    const f = [Math.cos(pitch) * Math.sin(yaw), Math.sin(pitch), -Math.cos(pitch) * Math.cos(yaw)];
    const r = [Math.cos(yaw), 0, Math.sin(yaw)];  // f x up, normalised
    const u = [r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2], r[0] * f[1] - r[1] * f[0]];
    const t = Math.tan(30 * rad), nx = (2 * px) / W - 1, ny = 1 - (2 * py) / H;
    const d = [0, 1, 2].map((i) => f[i] + r[i] * nx * t * (W / H) + u[i] * ny * t);
    const len = Math.hypot(...d);
    const at = (s) => [c.x + (d[0] / len) * s, c.y + (d[1] / len) * s, c.z + (d[2] / len) * s];
    const above = (s) => { const p = at(s); return p[1] - window.grass.heightAt(p[0], p[2]); };
    let lo = 0, hi = 0;
    for (let s = 0.02; s < 100; s += 0.02) if (above(s) <= 0) { lo = s - 0.02; hi = s; break; }
    if (!hi) return null;
    for (let i = 0; i < 30; ++i) { const m = (lo + hi) / 2; if (above(m) > 0) lo = m; else hi = m; }
    const p = at((lo + hi) / 2);
    return { x: p[0], z: p[2] };
  }, { px, py, W, H });
}
const density = (page, p) => page.evaluate(({ x, z }) => window.grass.grassAt(x, z).density, p);
const frames = (page, n) => page.evaluate((k) => window.grass.frames(k), n);
// Pixels of the brush ring's colours (green for Grass in, amber for Grass out, drawn at 92 %
// over the scene) in a capture with the panel.
function ringPixels(img) {
  let n = 0;
  for (let i = 0; i < img.data.length; i += 4) {
    const [r, g, b] = [img.data[i], img.data[i + 1], img.data[i + 2]];
    if (r > 215 && g > 140 && g < 205 && b < 110) ++n;
  }
  return n;
}
// Counts the page's requests for pointer lock (headless Chromium refuses them, but a request
// while painting would be the bug).
function countPointerLock() {
  window.__lockRequests = 0;
  const own = HTMLCanvasElement.prototype.requestPointerLock;
  HTMLCanvasElement.prototype.requestPointerLock = function (...a) {
    window.__lockRequests += 1;
    return own ? own.apply(this, a) : undefined;
  };
}

test('Grass out: a drag paints the ground bare under the pointer without turning the view, and the map downloads as a PNG', async (t) => {
  const p = await openPage(env.browser, `${env.server.url}?time=1&${query(SETTINGS)}`, { width: W, height: H, init: countPointerLock });
  try {
    const { page } = p;
    const started = Date.now();
    await page.evaluate((v) => window.grass.camera(v), VIEW);
    await frames(page, 2);
    const item = async (label) => {
      const l = await page.evaluate(() => window.grass.uiLayout());
      const it = l.items.find((i) => i.label === label);
      assert.ok(it, `panel item '${label}': ${JSON.stringify(l.items.map((i) => i.label))}`);
      return { x: it.x + it.w / 2, y: it.y + it.h / 2 };
    };
    const click = async (label) => {
      const c = await item(label);
      await page.mouse.click(c.x, c.y);
      await frames(page, 3);
    };

    // Where the stroke will run, and a point 12 m behind the walker: both grassy now.
    const mid = await groundUnder(page, (FROM.x + TO.x) / 2, FROM.y);
    const start = await groundUnder(page, FROM.x, FROM.y), end = await groundUnder(page, TO.x, TO.y);
    assert.ok(mid && start && end, 'the drag runs over the ground');
    const cam = await page.evaluate(() => window.grass.camera());
    const away = { x: cam.x - 12 * Math.sin(VIEW.yaw * Math.PI / 180), z: cam.z + 12 * Math.cos(VIEW.yaw * Math.PI / 180) };
    bound('before painting: density under the stroke', await density(page, mid), '>', 0.9);
    bound('before painting: density 12 m behind', await density(page, away), '>', 0.9);
    t.diagnostic(`stroke on the ground from (${start.x.toFixed(2)}, ${start.z.toFixed(2)}) to (${end.x.toFixed(2)}, ${end.z.toFixed(2)})`);
    const before = await capture(page);
    // The pointer reaches the canvas all along the drag (no overlay of the page over it).
    const onCanvas = await page.evaluate(({ a, b }) => [a, b, { x: a.x, y: a.y + 40 }].every((q) =>
      document.elementFromPoint(q.x, q.y) === document.getElementById('canvas')), { a: FROM, b: TO });
    assert.ok(onCanvas, 'the drag runs over the canvas, not over an overlay');
    const panel = (await page.evaluate(() => window.grass.uiLayout())).windows;
    assert.ok(panel.every((w) => FROM.x > w.x + w.w), `the drag starts right of the panel: ${JSON.stringify(panel)}`);

    // Hovering the scene with the tool off: no ring. Then Paint grass > Grass out: the ring shows.
    await page.mouse.move(TO.x, TO.y);
    await frames(page, 2);
    const noRing = ringPixels(await capture(page, { ui: true }));
    await click('Paint grass');
    await click('Grass out');
    await page.mouse.move(TO.x, TO.y);
    await frames(page, 2);
    const ring = ringPixels(await capture(page, { ui: true }));
    bound('brush ring pixels, tool off', noRing, '<', 20);
    bound('brush ring pixels, Grass out hovering', ring, '>', noRing + 300);

    // The drag, in 8 moves of 25 px (about 0.4 m on the ground each), a frame after each.
    await page.mouse.move(FROM.x, FROM.y);
    await page.mouse.down();
    for (let i = 1; i <= 8; ++i) {
      await page.mouse.move(FROM.x + ((TO.x - FROM.x) * i) / 8, FROM.y);
      await frames(page, 1);
    }
    await page.mouse.up();
    await frames(page, 3);
    const after = await page.evaluate(() => window.grass.camera());
    bound('the drag turned the view (yaw, deg)', Math.abs(after.yaw - VIEW.yaw), '<', 0.01);
    bound('the drag turned the view (pitch, deg)', Math.abs(after.pitch - VIEW.pitch), '<', 0.01);
    bound('pointer lock requests while painting', await page.evaluate(() => window.__lockRequests), '==', 0);
    for (const [name, q] of [['start', start], ['middle', mid], ['end', end]])
      bound(`after Grass out: density at the stroke's ${name}`, await density(page, q), '<', 0.05, JSON.stringify(q));
    bound('after Grass out: density 12 m behind', await density(page, away), '>', 0.9, JSON.stringify(away));
    // The picture: the stroke's band of the ground lost its green.
    const shot = await capture(page);
    const band = { x0: (FROM.x + 20) / W, x1: (TO.x - 20) / W, y0: (FROM.y - 15) / H, y1: (FROM.y + 15) / H };
    const g0 = greenFraction(before, band), g1 = greenFraction(shot, band);
    bound('green share of the stroke band, after over before', g1 / Math.max(g0, 1e-6), '<', 0.3, `${g0.toFixed(3)} -> ${g1.toFixed(3)}`);

    // The keyboard walks while the button paints.
    await page.mouse.move(FROM.x, FROM.y + 40);
    await page.mouse.down();
    await page.keyboard.down('KeyW');
    await frames(page, 4);
    await page.keyboard.up('KeyW');
    await page.mouse.up();
    await frames(page, 2);
    const walked = await page.evaluate(() => window.grass.camera());
    bound('walked with W while painting (m)', Math.hypot(walked.x - after.x, walked.z - after.z), '>', 0.05);

    // Download grass map: grass-map.png, a PNG of the 512 m map round the first stroke, byte for
    // byte what grass.grassMapPng() gives, with bare samples in it and grass round them.
    const button = await item('Download grass map');
    const file = await p.download(() => page.mouse.click(button.x, button.y));
    assert.equal(file.name, 'grass-map.png');
    assert.deepEqual([...file.data.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a], 'the PNG signature');
    const fromApi = Buffer.from(await page.evaluate(async () => [...new Uint8Array(await window.grass.grassMapPng().arrayBuffer())]));
    assert.ok(fromApi.equals(file.data), `the download is grass.grassMapPng()'s bytes (${file.data.length} and ${fromApi.length})`);
    const png = PNG.sync.read(file.data);
    const s = await page.evaluate(() => window.grass.settings());
    assert.equal(s.grassMapSize, 512);
    assert.deepEqual([png.width, png.height], [2049, 2049], 'a sample every 0.25 m over 512 m');
    let bare = 0;
    for (let i = 0; i < png.data.length; i += 4) if (png.data[i] < 13) ++bare;
    const share = bare / (png.width * png.height);
    // The stroke and the walk: a band a few metres wide and a few long, of 512 x 512 m.
    bound('bare share of the downloaded map', share, '>', 2e-5);
    bound('bare share of the downloaded map', share, '<', 1e-3);
    t.diagnostic(`grass-map.png: ${file.data.length} bytes, ${bare} bare samples; the test took ${Date.now() - started} ms after the page was up`);
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});
