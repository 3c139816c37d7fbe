// The page loads in headless Chromium (WebGL2 through ANGLE on Mesa), draws a frame that is not
// blank with instanced grass, shows the ImGui panel, logs no warning or error, serves the wasm as
// application/wasm, and works from a sub-folder URL.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launchBrowser, startServer, openPage, capture } from '../lib/harness.mjs';
import { lumaStdDev, meanColor } from '../lib/pixels.mjs';
import { bound } from '../lib/bounds.mjs';

let browser, server, sub;
before(async () => {
  browser = await launchBrowser();
  server = await startServer('/');
  sub = await startServer('/some/sub/folder/');
});
after(async () => {
  await browser?.close();
  await server?.close();
  await sub?.close();
});

test('page loads, gets WebGL2 and draws instanced grass with the panel', async () => {
  const p = await openPage(browser, server.url + '?probe=false', { width: 800, height: 450 });
  try {
    const hasGl2 = await p.page.evaluate(() => !!document.createElement('canvas').getContext('webgl2'));
    assert.ok(hasGl2, 'WebGL2 context');
    await p.page.evaluate(() => window.grass.frames(2));
    const stats = await p.page.evaluate(() => window.grass.stats());
    assert.ok(stats.instancesDrawn > 0, `instancesDrawn = ${stats.instancesDrawn}`);
    assert.ok(stats.frame >= 2);
    assert.match(stats.renderer, /\S/);

    const scene = await capture(p.page, { ui: false });
    assert.equal(scene.width, 800);
    bound('frame luma standard deviation (not blank)', lumaStdDev(scene), '>', 10);
    const withUi = await capture(p.page, { ui: true });
    // The panel sits in the top-left corner: dark, semi-opaque, so that corner changes.
    const a = meanColor(scene, { x0: 0.03, y0: 0.05, x1: 0.3, y1: 0.3 });
    const b = meanColor(withUi, { x0: 0.03, y0: 0.05, x1: 0.3, y1: 0.3 });
    bound('panel visible: corner luma change', Math.abs(a.luma - b.luma), '>', 20,
          `corner luma ${a.luma.toFixed(1)} -> ${b.luma.toFixed(1)}`);
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});

test('wasm is served as application/wasm', async () => {
  const res = await fetch(server.url + 'grass.wasm');
  assert.equal(res.status, 200);
  assert.equal(res.headers.get('content-type'), 'application/wasm');
});

test('the page works from a sub-folder', async () => {
  const p = await openPage(browser, sub.url + '?probe=false');
  try {
    const stats = await p.page.evaluate(() => window.grass.stats());
    assert.ok(stats.instancesDrawn > 0);
    const img = await capture(p.page);
    bound('sub-folder: frame luma standard deviation (not blank)', lumaStdDev(img), '>', 10);
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});
