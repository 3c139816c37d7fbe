// The blade cache in the browser (render/BladeCache.h), in every engine: the picture it draws is the
// one placement per vertex draws, and every draw of the default view comes from it once built.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, openPage, capture } from '../lib/harness.mjs';
import { compare, lumaStdDev } from '../lib/pixels.mjs';
import { bound } from '../lib/bounds.mjs';
import { GOLDEN, query } from '../lib/scenes.mjs';

const env = useBrowser();

async function shot(p, settings) {
  await p.page.evaluate(async ({ settings, camera }) => {
    window.grass.set(settings);
    window.grass.camera(camera);
    await window.grass.frames(3);
  }, { settings, camera: GOLDEN.camera });
  return { image: await capture(p.page), stats: await p.page.evaluate(() => window.grass.stats()) };
}

test('the cache draws the picture placement draws', async (t) => {
  const p = await openPage(env.browser, `${env.server.url}?time=${GOLDEN.time}&${query(GOLDEN.settings)}`,
    { width: GOLDEN.width, height: GOLDEN.height });
  try {
    // Settled first: the page's size (and with it the screen's caps on the drawn density) can still
    // change in its first frames in some engines.
    await p.page.evaluate(() => window.grass.frames(5));
    for (const bladeCount of [250000, 1000000]) {
      const off = await shot(p, { bladeCount, bladeCache: false });
      const on = await shot(p, { bladeCount, bladeCache: true });
      const c = on.stats.bladeCache;
      t.diagnostic(`${bladeCount}: multiDraw ${on.stats.multiDraw}, ${JSON.stringify(c)}`);
      assert.equal(on.stats.error, null);
      assert.equal(c.on, true);
      // Every draw from the cache.
      bound(`${bladeCount}: cache on, draws from the cache`, c.cachedDraws, '>', 0, JSON.stringify(c));
      bound(`${bladeCount}: cache on, draws not from the cache`, c.directDraws, '==', 0, JSON.stringify(c));
      bound(`${bladeCount}: cache off, draws from the cache`, off.stats.bladeCache.cachedDraws, '==', 0);
      // The same blades drawn.
      bound(`${bladeCount}: blades drawn with the cache against without`, on.stats.instancesDrawn, '==', off.stats.instancesDrawn);
      // Not blank.
      bound(`${bladeCount}: luma standard deviation with the cache`, lumaStdDev(on.image), '>', 10);
      const d = compare(on.image, off.image, 8);
      t.diagnostic(`${bladeCount}: mean |diff| ${d.meanAbs.toFixed(4)}, over 8: ${(d.fractionOver * 100).toFixed(3)} %`);
      bound(`${bladeCount}: cache against placement, mean difference`, d.meanAbs, '<', 0.1, JSON.stringify(d));
      bound(`${bladeCount}: cache against placement, share of pixels over 8`, d.fractionOver, '<', 0.001, JSON.stringify(d));
    }
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});
