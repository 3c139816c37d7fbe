// The land on <grass-meadow>: heightmaps fetched from another origin (with CORS) in each encoding, a
// 16-bit ramp's heights read back exactly, Terrain-RGB and Terrarium decoded, an array from code,
// and every bad input (a 404, a file that is not a PNG, an 8-bit map given as gray16, a zero size, a
// NaN in an array) warned about by name with the meadow drawing on the land it had, and no frame
// without ground while the land changes. In every engine.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import http from 'node:http';
import { useBrowser, openPage } from '../lib/harness.mjs';
import { meanColor } from '../lib/pixels.mjs';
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
async function shot(page) {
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
      bound(`switching, frame ${i}: the lower third's green against its blue (ground, not sky or black)`, low.g - low.b, '>', 5);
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
