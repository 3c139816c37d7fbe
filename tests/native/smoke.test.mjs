// The desktop build under xvfb-run: renders a few frames with OpenGL ES 3.0 and writes a PNG that
// is not blank, with statistics; bad arguments fail with a message.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { runNative } from '../lib/native.mjs';
import { lumaStdDev, greenFraction } from '../lib/pixels.mjs';
import { bound } from '../lib/bounds.mjs';

test('grass --frames 3 --screenshot writes a PNG that is not blank', async () => {
  const r = await runNative([]);
  assert.equal(r.code, 0, r.stderr);
  assert.ok(r.image, 'a PNG was written');
  assert.equal(r.image.width, 320);
  assert.equal(r.image.height, 180);
  // The frame has structure.
  bound('default frame: luma standard deviation', lumaStdDev(r.image), '>', 10);
  // Right of the panel, near the camera: grass.
  bound('default frame: grass-green share of the lower right', greenFraction(r.image, { x0: 0.5, y0: 0.7 }), '>', 0.15);
  bound('default frame: instances drawn', r.stats.instancesDrawn, '>', 0);
  assert.match(r.stats.renderer, /\S/);
  assert.equal(r.stderr.trim(), '', 'nothing on stderr');
});

test('a bad argument stops with a message naming it', async () => {
  const r = await runNative(['--camera', '1,2']);
  assert.equal(r.code, 2);
  assert.match(r.stderr, /--camera expects x,y,z,yaw,pitch/);
});
