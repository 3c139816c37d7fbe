// The land on <grass-meadow>: heightmaps fetched from another origin (with CORS) in each encoding, a
// 16-bit ramp's heights read back exactly, Terrain-RGB and Terrarium decoded, an array from code,
// and every bad input (a 404, a file that is not a PNG, an 8-bit map given as gray16, a zero size, a
// NaN in an array) warned about by name with the meadow drawing on the land it had, and no frame
// without ground while the land changes. Where the grass grows: a cleared circle with no blade
// inside and the meadow round it untouched, a path drawn as trodden earth, a painted stroke, a grass
// map from a URL, and grassAt over all of them. In every engine.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import http from 'node:http';
import { useBrowser, openPage } from '../lib/harness.mjs';
import { meanColor, greenFraction, differsFraction, writePng } from '../lib/pixels.mjs';
import { bound } from '../lib/bounds.mjs';
import { encodePng, terrainRgb, terrarium } from '../../scripts/land-png.mjs';

const env = useBrowser();
// |value - want| within tol, logged as a bound.
const near = (label, value, want, tol) => bound(`${label}: off by`, Math.abs(value - want), '<=', tol, `${value} against ${want}`);
const DYNAMIC = 'examples/embed-web/dynamic.html';

// The maps, served from a second origin (another port) that allows any origin, as a CDN would.
const RAMP_W = 64, RAMP_H = 4;
const FILES = {
  // Column c is c * 1000 of 65535: with heightmapRange 0,6553.5 that is 100 c metres.
  '/ramp16.png': encodePng({ width: RAMP_W, height: RAMP_H, depth: 16, channels: 1,
    samples: Array.from({ length: RAMP_W * RAMP_H }, (_, i) => (i % RAMP_W) * 1000) }),
  '/rgb.png': encodePng({ width: 4, height: 4, depth: 8, channels: 3, samples: Array(16).fill(terrainRgb(1234.5)).flat() }),
  '/terrarium.png': encodePng({ width: 4, height: 4, depth: 8, channels: 4,
    samples: Array(16).fill([...terrarium(321.25), 255]).flat() }),
  '/gray8.png': encodePng({ width: 8, height: 8, depth: 8, channels: 1, samples: Array(64).fill(128) }),
  '/notpng.png': Buffer.from('<!doctype html><title>Not found</title>'),
  // A grass map: its two western columns (the image's left, +x) bare.
  '/half.png': encodePng({ width: 4, height: 2, depth: 8, channels: 1, samples: [0, 0, 255, 255, 0, 0, 255, 255] }),
};
let maps;
before(async () => {
  const server = http.createServer((req, res) => {
    const body = FILES[new URL(req.url, 'http://x').pathname];
    res.setHeader('Access-Control-Allow-Origin', '*');
    if (!body) { res.writeHead(404, { 'Content-Type': 'text/plain' }); res.end('no such map'); return; }
    res.writeHead(200, { 'Content-Type': 'image/png', 'Content-Length': body.length });
    res.end(body);
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  maps = { server, url: `http://127.0.0.1:${server.address().port}` };
});
after(() => new Promise((r) => (maps ? maps.server.close(r) : r())));

// The element's next captured picture as {width, height, data}.
async function shot(page) {  // the element #land's
  const r = await page.evaluate(async () => {
    const c = await document.getElementById('land').capture();
    let s = '';
    for (let i = 0; i < c.data.length; i += 0x8000) s += String.fromCharCode.apply(null, c.data.subarray(i, i + 0x8000));
    return { width: c.width, height: c.height, b64: btoa(s) };
  });
  return { width: r.width, height: r.height, data: Buffer.from(r.b64, 'base64') };
}

test('heightmaps from another origin: a 16-bit ramp exact, Terrain-RGB and Terrarium decoded, an array; bad input warned about, the land kept', async () => {
  const p = await openPage(env.browser, env.server.url + DYNAMIC, { width: 480, height: 270, wait: false });
  try {
    const { page, messages } = p;
    await page.waitForFunction(() => customElements.get('grass-meadow') && document.getElementById('grid'), null, { timeout: 60000 });
    // One meadow: a flat edge and no detail, so the heights are the map's alone.
    await page.evaluate((base) => {
      document.getElementById('grid').replaceChildren();
      const m = document.createElement('grass-meadow');
      m.id = 'land';
      m.style.cssText = 'width: 320px; height: 180px';
      for (const [k, v] of Object.entries({ 'heightmap-range': '0,6553.5', 'heightmap-size': '630', 'heightmap-center': '0,0',
        'heightmap-edge': 'flat', 'terrain-detail': '0', 'camera': '150,0,-90,-5', loading: 'eager' })) m.setAttribute(k, v);
      window.__lands = [];
      window.__errors = [];
      m.addEventListener('landload', (e) => window.__lands.push(e.detail));
      m.addEventListener('landerror', (e) => window.__errors.push(e.detail.message));
      // Resolves with the next landload's detail or rejects with the next landerror's message.
      window.__next = () => new Promise((resolve, reject) => {
        const ok = (e) => { done(); resolve(e.detail); };
        const bad = (e) => { done(); reject(new Error(e.detail.message)); };
        const done = () => { m.removeEventListener('landload', ok); m.removeEventListener('landerror', bad); };
        m.addEventListener('landload', ok);
        m.addEventListener('landerror', bad);
      });
      window.__first = window.__next();
      m.setAttribute('heightmap', base + '/ramp16.png');
      document.getElementById('grid').append(m);
    }, maps.url);
    const ramp = await page.evaluate(async () => {
      const m = document.getElementById('land');
      const land = await window.__first;
      await m.frames(2);
      // Column c lies at x = 315 - 10 c (column 0 is the west edge, +X) and stands 100 c metres high.
      const xs = [300, 211.5, 100, -3.25, -150, -290];
      return { land, heights: xs.map((x) => [x, m.heightAt(x, 7), m.heightAt(x, -12.5)]), setting: m.heightmap, camera: m.camera() };
    });
    assert.equal(ramp.land.width, RAMP_W);
    assert.equal(ramp.land.height, RAMP_H);
    near('ramp: metres between samples', ramp.land.spacing, 10, 1e-9);
    for (const [x, a, b] of ramp.heights) {
      const want = (315 - x) * 10;
      near(`ramp at x ${x}`, a, want, 0.01);
      near(`ramp at x ${x}, z -12.5`, b, want, 0.01);
    }
    assert.equal(ramp.setting, maps.url + '/ramp16.png');
    // The walker stands on the new ground (eye height above it).
    bound('camera above the ramp at x 150 (m)', ramp.camera.y - (315 - 150) * 10, '>', 0.5);
    bound('camera above the ramp at x 150 (m)', ramp.camera.y - (315 - 150) * 10, '<', 3);

    // The picture while the land changes: ground in its lower third in every frame (the land it
    // replaces stays drawn until the new one is in use).
    await page.evaluate((base) => {
      window.__switch = window.__next();
      document.getElementById('land').setAttribute('heightmap-format', 'terrain-rgb');
      document.getElementById('land').setAttribute('heightmap', base + '/rgb.png');
    }, maps.url);
    for (let i = 0; i < 4; i++) {
      const img = await shot(page);
      const low = meanColor(img, { y0: 0.7 });
      // The ramp rises 10 m a metre: rock, grey-brown; the sky is blue, a blank frame black.
      bound(`switching, frame ${i}: the lower third's blue over its red (ground, not sky)`, low.b - low.r, '<', 25);
      bound(`switching, frame ${i}: the lower third's luma (not black)`, low.luma, '>', 15);
    }
    const rgb = await page.evaluate(async () => {
      const m = document.getElementById('land');
      await window.__switch;
      return [m.heightAt(0, 0), m.heightAt(400, -800)];
    });
    near('Terrain-RGB 1234.5 m', rgb[0], 1234.5, 0.05);
    near('Terrain-RGB past the flat edge', rgb[1], 1234.5, 0.05);
    const tr = await page.evaluate(async (base) => {
      const m = document.getElementById('land');
      const next = window.__next();
      m.heightmapFormat = 'terrarium';
      m.heightmap = base + '/terrarium.png';
      const land = await next;
      return { h: m.heightAt(5, 5), land };
    }, maps.url);
    near('Terrarium 321.25 m', tr.h, 321.25, 0.01);
    assert.equal(tr.land.source, maps.url + '/terrarium.png');

    // Bad input, one at a time: each warns naming the element, the setting and the value, fires
    // landerror (the map's), and leaves the land as it was.
    const bad = await page.evaluate(async (base) => {
      const m = document.getElementById('land');
      const out = [];
      for (const url of [base + '/missing.png', base + '/notpng.png']) {
        const next = window.__next();
        m.setAttribute('heightmap', url);
        out.push(await next.then(() => 'loaded', (e) => e.message), m.heightAt(5, 5));
        await m.frames(1);
      }
      m.setAttribute('heightmap-size', '0');
      out.push(m.heightmapSize, m.heightAt(5, 5));
      const nan = new Float32Array(9).fill(42);
      nan[5] = NaN;
      out.push(await m.setHeightmap(nan, 3, 3).then(() => 'loaded', (e) => e.message), m.heightAt(5, 5));
      // An 8-bit map given as gray16, over the hills (a format that the map in use cannot take is
      // itself refused, so the hills come first).
      let next = window.__next();
      m.removeAttribute('heightmap');
      await next;
      const hills = m.heightAt(5, 5);
      next = window.__next();
      m.setAttribute('heightmap-format', 'gray16');
      m.setAttribute('heightmap', base + '/gray8.png');
      out.push(await next.then(() => 'loaded', (e) => e.message), m.heightAt(5, 5) - hills);
      await m.frames(2);
      out.push(m.stats().frame);
      return out;
    }, maps.url);
    assert.match(bad[0], /missing\.png.*404/);
    near('after the 404: the height', bad[1], 321.25, 0.01);
    assert.match(bad[2], /notpng\.png.*not a PNG/);
    near('after the file that is not a PNG: the height', bad[3], 321.25, 0.01);
    assert.equal(bad[4], 630, 'heightmapSize 0 is refused: it stays 630');
    near('after the size 0: the height', bad[5], 321.25, 0.01);
    assert.match(bad[6], /row 1, column 2.*NaN/);
    near('after the NaN: the height', bad[7], 321.25, 0.01);
    assert.match(bad[8], /gray8\.png.*gray16.*8 bits/);
    near('after the 8-bit map as gray16: the height against the hills\'', bad[9], 0, 1e-6);
    const warnings = messages.filter((m) => m.startsWith('warning:'));
    for (const [what, re] of [['404', /<grass-meadow id="land">: attribute heightmap=".*missing\.png".*404/],
      ['not a PNG', /<grass-meadow id="land">: attribute heightmap=".*notpng\.png".*not a PNG/],
      ['gray16', /<grass-meadow id="land">: attribute heightmap=".*gray8\.png".*gray16/],
      ['size 0', /<grass-meadow id="land">: attribute heightmap-size="0".*more than 0 metres.*unchanged/],
      ['NaN', /<grass-meadow id="land">: setHeightmap\(\).*NaN/]])
      assert.ok(warnings.some((w) => re.test(w)), `a warning for the ${what}: ${JSON.stringify(warnings)}`);
    assert.equal(warnings.length, 5, `one warning each: ${JSON.stringify(warnings)}`);

    // An array from code, then the hills again.
    const end = await page.evaluate(async () => {
      const m = document.getElementById('land');
      m.heightmapFormat = 'auto';
      const flat = new Float32Array(12).fill(42);
      const land = await m.setHeightmap(flat, 4, 3);
      const h = [m.heightAt(0, 0), m.heightAt(2000, 3000)];
      const next = window.__next();
      m.removeAttribute('heightmap');
      const hills = await next;
      const frame = m.stats().frame;
      await m.frames(2);
      return { land, h, hills, hillsHeight: m.heightAt(0, 0), frames: m.stats().frame - frame };
    });
    assert.equal(end.land.width, 4);
    near('array 42 m', end.h[0], 42, 1e-4);
    near('array past its edge (flat)', end.h[1], 42, 1e-4);
    assert.equal(end.hills.heightmap, false);
    bound('the hills again: |height| (m)', Math.abs(end.hillsHeight), '<=', 9.5);
    bound('frames drawn after it all', end.frames, '>=', 2);
    // Nothing else went wrong (the browser's own line for the 404 aside).
    assert.deepEqual(messages.filter((m) => !m.startsWith('warning:') && !/favicon|404|missing\.png/.test(m)), []);
  } finally {
    await p.close();
  }
});

test('clearings, a path and painting: no blade inside a cleared circle, earth along the path, grassAt over each', async () => {
  const p = await openPage(env.browser, env.server.url + DYNAMIC, { width: 480, height: 270, wait: false });
  try {
    const { page, messages } = p;
    await page.waitForFunction(() => customElements.get('grass-meadow') && document.getElementById('grid'), null, { timeout: 60000 });
    await page.evaluate(() => {
      document.getElementById('grid').replaceChildren();
      const m = document.createElement('grass-meadow');
      m.id = 'land';
      m.style.cssText = 'width: 320px; height: 180px';
      // Looking down at 45 degrees, a dense meadow on level ground; nothing tramples it.
      for (const [k, v] of Object.entries({ 'blade-count': '600000', trampling: 'false', 'heightmap-size': '400',
        'heightmap-edge': 'flat', 'terrain-detail': '0', camera: '0,0,0,-45', 'cloud-cover': '0', loading: 'eager' })) m.setAttribute(k, v);
      document.getElementById('grid').append(m);
    });
    await page.waitForFunction(() => document.getElementById('land').loaded === true, null, { timeout: 120000 });
    const before = await page.evaluate(async () => {
      const m = document.getElementById('land');
      m.freeze(5);
      await m.setHeightmap(new Float32Array(9).fill(0), 3, 3);
      m.camera({ x: 0, z: 0, yaw: 0, pitch: -45 });
      await m.frames(12);  // the blade cache fills the tiles in reach over a few frames
      return m.grassAt(0, -1.65);
    });
    assert.equal(before.density, 1);
    const a = await shot(page);
    // A circle of 1.3 m round where the view's centre meets the ground (1.65 m ahead, towards -z):
    // wide enough that no blade in front of it (1 m tall at most) reaches into the view of its centre.
    const after = await page.evaluate(async () => {
      const m = document.getElementById('land');
      const id = m.addClearing({ shape: 'circle', x: 0, z: -1.65, radius: 1.3 });
      await m.frames(1);
      return { id, inside: m.grassAt(0, -1.65), edge: m.grassAt(1.25, -1.65), outside: m.grassAt(0, -1.65 - 1.5) };
    });
    const b = await shot(page);
    if (process.env.GRASS_DUMP) { writePng('/tmp/clr-a.png', a); writePng('/tmp/clr-b.png', b); }
    assert.ok(after.id > 0);
    assert.equal(after.inside.density, 0);
    assert.equal(after.inside.height, 0);
    assert.equal(after.edge.density, 0);
    assert.equal(after.outside.density, 1);
    const centre = { x0: 0.46, x1: 0.54, y0: 0.44, y1: 0.56 };
    const far = { x0: 0, x1: 1, y0: 0, y1: 0.1 };  // the meadow 5 m and more away
    bound('cleared circle: green pixels inside', greenFraction(b, centre), '<', 0.02);
    bound('before it: green pixels there', greenFraction(a, centre), '>', 0.1);
    bound('cleared circle: the picture changed inside', differsFraction(a, b, centre), '>', 0.3);
    bound('cleared circle: green pixels far off', greenFraction(b, far), '>', 0.1);
    // The drawn ground under the view's centre, read back from the depth buffer (no blade there now):
    // the point 1.65 m ahead at the height heightAt gives.
    const picked = await page.evaluate(() => {
      const m = document.getElementById('land');
      return { centre: m.pick(160, 90), outside: m.pick(-5, 10) };
    });
    assert.ok(picked.centre, 'the ground under the centre');
    near('pick: the drawn ground against heightAt', picked.centre.y, 0, 0.05);
    near('pick: metres ahead', -picked.centre.z, 1.65, 0.1);
    near('pick: metres aside', picked.centre.x, 0, 0.1);
    near('pick: metres from the eye', picked.centre.distance, 1.65 * Math.SQRT2, 0.1);
    assert.equal(picked.outside, null);
    // A clearing out of view changes nothing in it (a clearing is local: only its own texels).
    await page.evaluate(async () => {
      document.getElementById('land').addClearing({ shape: 'rect', x: 60, z: 40, width: 10, depth: 6, angle: 30 });
      await document.getElementById('land').frames(1);
    });
    bound('a clearing out of view: pixels changed', differsFraction(b, await shot(page)), '<', 0.001);

    // A path seen from above (50 m off, looking nearly straight down): trodden earth, no blades.
    await page.evaluate(async () => {
      const m = document.getElementById('land');
      m.camera({ x: 50, z: 0, yaw: 0, pitch: -85 });
      await m.frames(12);
    });
    const d = await shot(page);
    if (process.env.GRASS_DUMP) writePng('/tmp/clr-d.png', d);
    const path = await page.evaluate(async () => {
      const m = document.getElementById('land');
      m.addClearing({ shape: 'path', points: [[40, -0.14], [60, -0.14]], width: 1.2 });
      await m.frames(1);
      return m.grassAt(50.5, -0.3);
    });
    const c = await shot(page);
    if (process.env.GRASS_DUMP) writePng('/tmp/clr-c.png', c);
    const band = { x0: 0.1, x1: 0.9, y0: 0.42, y1: 0.58 };  // the ground within 0.25 m of the path's middle
    assert.equal(path.density, 0);
    // From above the blades are seen end-on, dim: the path shows as the picture changing along it
    // to the earth's flat brown, and not beyond its edges.
    bound('path: pixels changed along it', differsFraction(d, c, band), '>', 0.4);
    bound('path: pixels changed a metre off it', differsFraction(d, c, { x0: 0, x1: 1, y0: 0, y1: 0.08 }), '<', 0.1);
    const earth = meanColor(c, band), soil = meanColor(d, band);
    bound('path: the earth\'s red over its blue', earth.r - earth.b, '>', 10);
    bound('path: the earth\'s red over its green (brown)', earth.r - earth.g, '>', 3);
    void soil;

    // Painting: a mown patch beside the circle, and grown back.
    const painted = await page.evaluate(async () => {
      const m = document.getElementById('land');
      m.paintGrass(2.5, -2, 0.8, 0);
      const mown = m.grassAt(2.5, -2).density, beside = m.grassAt(2.5, -3.5).density;
      m.paintGrass(2.5, -2, 0.8, 1);
      const png = m.grassMapPng();
      return { mown, beside, grown: m.grassAt(2.5, -2).density, png: png ? png.size : 0, type: png ? png.type : '' };
    });
    near('painted: the mown patch', painted.mown, 0, 0.02);
    near('painted: beside it', painted.beside, 1, 0.02);
    near('painted: grown back', painted.grown, 1, 0.02);
    bound('the painted map\'s PNG: bytes', painted.png, '>', 100);
    assert.equal(painted.type, 'image/png');

    // A grass map from a URL: bare in its west half (columns 0 and 1 of 4 are west, +x).
    const mapped = await page.evaluate(async (base) => {
      const m = document.getElementById('land');
      const next = new Promise((resolve, reject) => {
        m.addEventListener('landload', resolve, { once: true });
        m.addEventListener('landerror', (e) => reject(new Error(e.detail.message)), { once: true });
      });
      m.setAttribute('grass-map-size', '100');
      m.setAttribute('grass-map-center', '0,0');
      m.setAttribute('grass-map', base + '/half.png');
      await next;
      return [m.grassAt(30, 0).density, m.grassAt(-30, 0).density, m.grassAt(300, 0).density];
    }, maps.url);
    near('grass map: its bare west', mapped[0], 0, 0.02);
    near('grass map: its grassy east', mapped[1], 1, 0.02);
    near('grass map: past its edge', mapped[2], 1, 0.02);

    // Water: a bowl 10 m deep at its centre (400 m across) with water 2 m over its bottom, seen from
    // just above its shore: the lake where the meadow was, no grass under it, the walker on it.
    const N = 33;
    const bowl = (t) => page.evaluate(async ([n, water]) => {
      const m = document.getElementById('land');
      m.removeAttribute('grass-map');
      const h = new Float32Array(n * n);
      for (let r = 0; r < n; ++r)
        for (let c = 0; c < n; ++c) {
          const x = (c - (n - 1) / 2) / ((n - 1) / 2), z = (r - (n - 1) / 2) / ((n - 1) / 2);
          h[r * n + c] = 10 * (x * x + z * z);
        }
      await m.setHeightmap(h, n, n);
      m.setAttribute('water-level', water);
      m.camera({ x: 0, z: 95, yaw: 0, pitch: -15 });
      await m.frames(12);
      return m.camera();
    }, [N, t]);
    const dryPose = await bowl('off');
    const dry = await shot(page);
    const wetPose = await bowl('2');
    const wet = await shot(page);
    if (process.env.GRASS_DUMP) { writePng('/tmp/water-dry.png', dry); writePng('/tmp/water-wet.png', wet); }
    const lake = { x0: 0.1, x1: 0.9, y0: 0.38, y1: 0.58 };  // 6 to 60 m ahead: inside the shore (89 m from the middle)
    bound('water: green pixels where the lake is', greenFraction(wet, lake), '<', 0.02);
    bound('no water: green pixels there (the meadow on the bowl)', greenFraction(dry, lake), '>', 0.1);
    const water = meanColor(wet, lake);
    bound('water: its blue over its red (the sky in it)', water.b - water.r, '>', 10);
    near('water: the walker\'s eye on the shore, dry or wet', wetPose.y, dryPose.y, 0.01);
    const wading = await page.evaluate(async () => {
      const m = document.getElementById('land');
      const pose = m.camera({ x: 0, z: 0 });
      return { pose, under: m.grassAt(0, 0), shore: m.grassAt(0, 120), bed: m.heightAt(0, 0), wrong: (m.setAttribute('water-level', 'deep'), m.settings().waterLevel) };
    });
    assert.equal(wading.under.density, 0);
    near('water: grass on the dry slope', wading.shore.density, 1, 0.02);
    near('water: heightAt is the bed', wading.bed, 0, 0.05);
    // The walker wades: its eye over the surface as it stands over ground (eye height dryPose.y - ground).
    near('water: the eye over the surface', wading.pose.y - 2, dryPose.y - 10 * (95 / 200) ** 2, 0.05);
    assert.equal(wading.wrong, 2);

    // Bad shapes: a warning each, nothing cleared.
    const bad = await page.evaluate(() => {
      const m = document.getElementById('land');
      return [m.addClearing({ shape: 'circle', x: 0, z: 0, radius: -1 }), m.addClearing({ shape: 'hexagon' }), m.removeClearing(999)];
    });
    assert.deepEqual(bad, [0, 0, false]);
    const warnings = messages.filter((m) => m.startsWith('warning:'));
    assert.ok(warnings.some((w) => /<grass-meadow id="land">: addClearing\(.*radius.*\): .*radius must be more than 0/.test(w)), JSON.stringify(warnings));
    assert.ok(warnings.some((w) => /addClearing\(.*hexagon.*\): expected an object whose shape is/.test(w)), JSON.stringify(warnings));
    assert.ok(warnings.some((w) => /removeClearing\(999\): there is no clearing 999/.test(w)), JSON.stringify(warnings));
    assert.ok(warnings.some((w) => /<grass-meadow id="land">: .*water-level="deep".*expected metres \(a number\) or off/.test(w)), JSON.stringify(warnings));
    assert.equal(warnings.length, 4, JSON.stringify(warnings));
  } finally {
    await p.close();
  }
});

test('the page: heightmap= in its URL loads the land from another origin; a PNG dropped onto it becomes the heightmap', async () => {
  const q = `?probe=false&ui=false&bladeCount=20000&heightmapRange=0,6553.5&heightmapSize=630&heightmapEdge=flat&terrainDetail=0` +
    `&heightmap=${encodeURIComponent(maps.url + '/ramp16.png')}`;
  const p = await openPage(env.browser, env.server.url + q, { width: 320, height: 180 });
  try {
    const { page, messages } = p;
    await page.waitForFunction(() => window.grass.land().heightmap === true, null, { timeout: 60000 });
    const ramp = await page.evaluate(() => ({ h: window.grass.heightAt(100, 0), land: window.grass.land(), setting: window.grass.settings().heightmap }));
    near('page: the ramp at x 100', ramp.h, 2150, 0.01);
    assert.equal(ramp.land.width, RAMP_W);
    assert.equal(ramp.setting, maps.url + '/ramp16.png');
    // A Terrarium PNG dropped onto the page (a local file).
    const dropped = await page.evaluate(async (base) => {
      const bytes = await (await fetch(base + '/terrarium.png')).arrayBuffer();
      const dt = new DataTransfer();
      dt.items.add(new File([bytes], 'dropped.png', { type: 'image/png' }));
      document.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
      const t0 = performance.now();
      while (Math.abs(window.grass.heightAt(5, 5) - 321.25) > 0.01 && performance.now() - t0 < 20000) await new Promise((r) => setTimeout(r, 50));
      await window.grass.frames(2);
      return { h: window.grass.heightAt(5, 5), source: window.grass.land().source, setting: window.grass.settings().heightmap };
    }, maps.url);
    near('page: the dropped Terrarium map', dropped.h, 321.25, 0.01);
    assert.equal(dropped.source, '', 'a dropped file is not kept as a URL to fetch again');
    assert.equal(dropped.setting, '');
    // A clearing through the page's API, and a bad one.
    const cleared = await page.evaluate(() => {
      const id = window.grass.addClearing({ shape: 'circle', x: 2, z: 2, radius: 1 });
      return { id, inside: window.grass.grassAt(2, 2).density, bad: window.grass.addClearing({ shape: 'rect', x: 0, z: 0, width: 0, depth: 1 }) };
    });
    assert.ok(cleared.id > 0);
    assert.equal(cleared.inside, 0);
    assert.equal(cleared.bad, 0);
    const warnings = messages.filter((m) => m.startsWith('warning:'));
    assert.ok(warnings.some((w) => /grass.addClearing: .*width and depth must be more than 0/.test(w)), JSON.stringify(warnings));
    // The dropped colour PNG's encoding was guessed (heightmapFormat is auto): said once.
    assert.ok(warnings.some((w) => /heightmap 'dropped.png': an 8-bit colour PNG, read as Terrarium/.test(w)), JSON.stringify(warnings));
    assert.equal(warnings.length, 2, JSON.stringify(warnings));
    assert.deepEqual(messages.filter((m) => !m.startsWith('warning:') && !/favicon/.test(m)), []);
  } finally {
    await p.close();
  }
});
