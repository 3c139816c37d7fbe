// Shader programs are built when first drawn with: the default frame compiles only the programs it
// draws with, and the picture is the one that compiling every program up front (shaders=eager)
// gives. The status names the start-up stages on the way to the first frame.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, openPage, capture } from '../lib/harness.mjs';
import { compare } from '../lib/pixels.mjs';
import { bound } from '../lib/bounds.mjs';
import { GOLDEN, cameraArg, query } from '../lib/scenes.mjs';

const env = useBrowser();

const url = (extra) => `${env.server.url}?probe=false&${query(GOLDEN.settings)}&camera=${cameraArg(GOLDEN.camera)}` +
  `&time=${GOLDEN.time}${extra}`;

test('lazy shader programs draw the picture eager ones do, and fewer are compiled', async () => {
  const shots = {}, stats = {};
  for (const mode of ['lazy', 'eager']) {
    const p = await openPage(env.browser, url(mode === 'eager' ? '&shaders=eager' : ''), { width: GOLDEN.width, height: GOLDEN.height });
    try {
      shots[mode] = await capture(p.page);
      stats[mode] = await p.page.evaluate(() => window.grass.stats());
      const stages = await p.page.evaluate(() => window.grass.timing().stages);
      for (const s of ['download', 'compile', 'prepare', 'shaders'])
        assert.ok(Number.isFinite(stages[s]), `stage ${s} recorded (${JSON.stringify(stages)})`);
      assert.deepEqual(p.messages, []);
    } finally {
      await p.close();
    }
  }
  assert.equal(stats.lazy.shaders, 'lazy');
  assert.equal(stats.eager.shaders, 'eager');
  assert.equal(stats.lazy.error, null);
  assert.equal(stats.eager.error, null);
  // The default frame: the atmosphere's four LUTs, trail, the blade cache's build, shadow terrain
  // + grass, G-buffer grass + terrain, lighting, the sky, FXAA, present, and the start picture's
  // two; eager builds every variant (reference mode, point light, TAA, ...).
  bound('lazy: programs compiled for the default frame (low)', stats.lazy.programsCompiled, '>=', 8);
  bound('lazy: programs compiled for the default frame (high)', stats.lazy.programsCompiled, '<=', 18);
  // Eager builds every variant the frame does not draw with (measured natively: 31 against 16).
  bound('eager: programs compiled against lazy + 10', stats.eager.programsCompiled, '>=', stats.lazy.programsCompiled + 10,
    `eager ${stats.eager.programsCompiled} vs lazy ${stats.lazy.programsCompiled}`);
  // The same programs draw the same frame: any difference is a bug, not noise (same seed, camera,
  // frozen time, size); a few pixels' rounding at most.
  const d = compare(shots.lazy, shots.eager, 8);
  bound('lazy against eager, mean difference', d.meanAbs, '<', 0.5, JSON.stringify(d));
  bound('lazy against eager, share of pixels over 8', d.fractionOver, '<', 0.002, JSON.stringify(d));
});

test('a program first drawn with later is built then: switching to the point light and TAA', async () => {
  const p = await openPage(env.browser, url(''), { width: GOLDEN.width, height: GOLDEN.height });
  try {
    const before = (await p.page.evaluate(() => window.grass.stats())).programsCompiled;
    await p.page.evaluate(() => window.grass.set({ lightType: 'point', antiAliasing: 'taa' }));
    await p.page.evaluate(() => window.grass.frames(2));
    const s = await p.page.evaluate(() => window.grass.stats());
    bound('point light and TAA: programs compiled against before', s.programsCompiled, '>', before);
    assert.equal(s.error, null);
    assert.deepEqual(await p.page.evaluate(() => window.grass.glErrors()), []);
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});

test('a shaders value that does not parse is ignored with one warning', async () => {
  const p = await openPage(env.browser, url('&shaders=sometimes'), { width: GOLDEN.width, height: GOLDEN.height });
  try {
    assert.equal((await p.page.evaluate(() => window.grass.stats())).shaders, 'lazy');
    bound('unparsed shaders value: console messages', p.messages.length, '==', 1, p.messages.join('\n'));
    assert.match(p.messages[0], /ignored shaders 'sometimes'/);
  } finally {
    await p.close();
  }
});
