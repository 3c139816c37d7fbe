// The blade cache natively (render/BladeCache.h): the picture it draws is the one placement per
// vertex draws, standing and walking; its pool stays within its budget at the most blades.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { runNative } from '../lib/native.mjs';
import { compare, greenFraction, lumaStdDev } from '../lib/pixels.mjs';
import { GOLDEN, cameraArg, setArgs } from '../lib/scenes.mjs';
import { bound } from '../lib/bounds.mjs';

const base = ['--camera', cameraArg(GOLDEN.camera), '--time', String(GOLDEN.time), ...setArgs(GOLDEN.settings)];
const size = { width: GOLDEN.width, height: GOLDEN.height };
// 8 frames: the cache builds at most 64 tiles a frame, and the 296 within reach need five.
const pair = async (args, opts = { ...size, frames: 8 }) => {
  const on = await runNative([...base, ...args, '--set', 'bladeCache=true'], opts);
  const off = await runNative([...base, ...args, '--set', 'bladeCache=false'], opts);
  for (const r of [on, off]) {
    assert.equal(r.code, 0, r.stderr);
    assert.equal(r.stats.error, null);
  }
  return { on, off };
};

test('the cache draws the picture placement draws, at the default count and at 1,000,000 blades', async (t) => {
  for (const count of [null, 1000000]) {
    const { on, off } = await pair(count ? ['--set', `bladeCount=${count}`] : []);
    const c = on.stats.bladeCache;
    const cs = count ? `${count} blades` : 'default count';
    t.diagnostic(`${count ?? 'default'}: ${JSON.stringify(c)}`);
    assert.equal(c.on, true);
    // Every draw from the cache.
    bound(`${cs}: draws from the cache`, c.cachedDraws, '>', 0, JSON.stringify(c));
    bound(`${cs}: draws by placement with the cache on`, c.directDraws, '==', 0, JSON.stringify(c));
    assert.equal(off.stats.bladeCache.on, false);
    bound(`${cs}: draws from the cache with the cache off`, off.stats.bladeCache.cachedDraws, '==', 0);
    // The same blades drawn.
    bound(`${cs}: instances drawn with the cache, against without`, on.stats.instancesDrawn, '==', off.stats.instancesDrawn);
    const d = compare(on.image, off.image, 8);
    t.diagnostic(`${count ?? 'default'}: mean |diff| ${d.meanAbs.toFixed(4)}, over 8: ${(d.fractionOver * 100).toFixed(3)} %`);
    // The same blades from the same numbers: measured 0.0002 mean and 0.001 % over 8 at 640x360.
    bound(`${cs}: cache against placement, mean difference`, d.meanAbs, '<', 0.1, JSON.stringify(d));
    bound(`${cs}: cache against placement, share of pixels over 8`, d.fractionOver, '<', 0.001, JSON.stringify(d));
    bound(`${cs}: luma standard deviation with the cache (not blank)`, lumaStdDev(on.image), '>', 10);
    // The near ground's coverage by blades (the lower third) is the same.
    const near = { y0: 0.67, y1: 1.0 };
    const g = [greenFraction(on.image, near), greenFraction(off.image, near)];
    const gd = `near-ground coverage ${g[0]} with the cache, ${g[1]} without`;
    bound(`${cs}: near-ground coverage without the cache`, g[1], '>', 0.1, gd);
    bound(`${cs}: near-ground coverage, cache against placement`, Math.abs(g[0] - g[1]), '<=', 0.05 * g[1], gd);
  }
});

test('walking 60 m east, tiles entering and leaving the cache leave no hole: the same frames as placement', async (t) => {
  // trampling off: its spring back follows the wall clock, which differs between two runs.
  const { on, off } = await pair(['--walk-path', '--set', 'trampling=false'], { ...size, frames: 300 });
  const c = on.stats.bladeCache;
  t.diagnostic(JSON.stringify(c));
  // Tiles were built as they came into reach.
  bound('walk: tile builds, against tiles held', c.builds, '>', c.tiles, JSON.stringify(c));
  bound('walk: metres walked east', on.stats.camera.x - GOLDEN.camera.x, '>', 50);
  const d = compare(on.image, off.image, 8);
  t.diagnostic(`after 300 frames: mean |diff| ${d.meanAbs.toFixed(4)}, over 8: ${(d.fractionOver * 100).toFixed(3)} %`);
  bound('walk: cache against placement, mean difference', d.meanAbs, '<', 0.1, JSON.stringify(d));
  bound('walk: cache against placement, share of pixels over 8', d.fractionOver, '<', 0.001, JSON.stringify(d));
});

test('at 16,777,216 blades the pool stays within its budget and every tile within reach is held', async (t) => {
  const r = await runNative([...base, '--set', 'bladeCount=16777216'], { ...size, frames: 6 });
  assert.equal(r.code, 0, r.stderr);
  assert.equal(r.stats.error, null);
  const c = r.stats.bladeCache;
  t.diagnostic(JSON.stringify(c));
  assert.equal(c.budgetBytes, 64 * 1024 * 1024);
  bound('16,777,216 blades: pool bytes used (low)', c.bytesUsed, '>', 0, `${c.bytesUsed} bytes of ${c.budgetBytes}`);
  bound('16,777,216 blades: pool bytes used (high)', c.bytesUsed, '<=', c.budgetBytes, `${c.bytesUsed} bytes of ${c.budgetBytes}`);
  // Every draw from the cache after 6 frames.
  bound('16,777,216 blades: draws by placement', c.directDraws, '==', 0, JSON.stringify(c));
  bound('16,777,216 blades: draws from the cache', c.cachedDraws, '>', 0, JSON.stringify(c));
  // Every tile within reach has a run.
  bound('16,777,216 blades: tiles within reach', c.tilesWanted, '>', 0, JSON.stringify(c));
  bound('16,777,216 blades: tiles held, against tiles within reach', c.tilesHeld, '==', c.tilesWanted, JSON.stringify(c));
  bound('16,777,216 blades: luma standard deviation (not blank)', lumaStdDev(r.image), '>', 10);
});
