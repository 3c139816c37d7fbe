// Browser golden images: the default scene and the shadows-off scene, at a fixed seed, camera,
// time and size, against tests/goldens/web-*.png.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launchBrowser, startServer, openPage, capture } from '../lib/harness.mjs';
import { checkGolden } from '../lib/golden.mjs';
import { GOLDEN, cameraArg, query } from '../lib/scenes.mjs';

let browser, server, p;
before(async () => {
  browser = await launchBrowser();
  server = await startServer('/');
  const url = `${server.url}?probe=false&${query(GOLDEN.settings)}&camera=${cameraArg(GOLDEN.camera)}&time=${GOLDEN.time}`;
  p = await openPage(browser, url, { width: GOLDEN.width, height: GOLDEN.height });
});
after(async () => {
  await p?.close();
  await browser?.close();
  await server?.close();
});

test('default scene matches its golden', async () => {
  const img = await capture(p.page);
  assert.equal(img.width, GOLDEN.width);
  checkGolden('web-default', img);
  assert.deepEqual(p.messages, []);
});

test('shadows-off scene matches its golden', async () => {
  await p.page.evaluate(() => window.grass.set({ shadows: false }));
  const img = await capture(p.page);
  checkGolden('web-noshadows', img);
  assert.deepEqual(p.messages, []);
});
