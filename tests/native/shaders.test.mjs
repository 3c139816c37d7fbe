// Natively, too: lazily built shader programs draw the picture eager ones (--shaders eager) do,
// and the default frame compiles fewer of them.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { runNative } from '../lib/native.mjs';
import { compare } from '../lib/pixels.mjs';
import { GOLDEN, cameraArg, setArgs } from '../lib/scenes.mjs';
import { bound } from '../lib/bounds.mjs';

const base = ['--camera', cameraArg(GOLDEN.camera), '--time', String(GOLDEN.time), ...setArgs(GOLDEN.settings)];
const size = { width: GOLDEN.width, height: GOLDEN.height };

test('lazy shader programs draw the picture eager ones do, and fewer are compiled', async () => {
  const lazy = await runNative(base, size);
  const eager = await runNative([...base, '--shaders', 'eager'], size);
  assert.equal(lazy.code, 0, lazy.stderr);
  assert.equal(eager.code, 0, eager.stderr);
  assert.equal(lazy.stats.shaders, 'lazy');
  assert.equal(eager.stats.shaders, 'eager');
  assert.equal(lazy.stats.error, null);
  // (Two of them the start's picture's: render/PreviewPass.h.)
  bound('lazy: programs compiled (low)', lazy.stats.programsCompiled, '>=', 8);
  bound('lazy: programs compiled (high)', lazy.stats.programsCompiled, '<=', 18);
  // Eager builds every variant the frame does not draw with (measured: 31 against 16).
  bound('eager: programs compiled, against lazy', eager.stats.programsCompiled, '>=', lazy.stats.programsCompiled + 10,
    `eager ${eager.stats.programsCompiled} vs lazy ${lazy.stats.programsCompiled}`);
  const d = compare(lazy.image, eager.image, 8);
  bound('lazy against eager: mean difference', d.meanAbs, '<', 0.5, JSON.stringify(d));
  bound('lazy against eager: share of pixels over 8', d.fractionOver, '<', 0.002, JSON.stringify(d));
});

test('--shaders takes lazy or eager only', async () => {
  const r = await runNative(['--shaders', 'sometimes'], size);
  assert.equal(r.code, 2);
  assert.match(r.stderr, /--shaders expects lazy or eager, got 'sometimes'/);
});
