// Native golden images: the same two scenes as the browser's, against tests/goldens/native-*.png.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { runNative } from '../lib/native.mjs';
import { checkGolden } from '../lib/golden.mjs';
import { GOLDEN, cameraArg, setArgs } from '../lib/scenes.mjs';

const base = ['--camera', cameraArg(GOLDEN.camera), '--time', String(GOLDEN.time), ...setArgs(GOLDEN.settings)];
const size = { width: GOLDEN.width, height: GOLDEN.height };

test('default scene matches its golden', async () => {
  const r = await runNative(base, size);
  assert.equal(r.code, 0, r.stderr);
  checkGolden('native-default', r.image);
});

test('shadows-off scene matches its golden', async () => {
  const r = await runNative([...base, '--set', 'shadows=false'], size);
  assert.equal(r.code, 0, r.stderr);
  checkGolden('native-noshadows', r.image);
});
