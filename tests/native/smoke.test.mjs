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

test('the start natively: the start\'s picture first, then the meadow; --start full draws the meadow from the first frame', async () => {
  const progressive = await runNative(['--start-log']);
  assert.equal(progressive.code, 0, progressive.stderr);
  const log = progressive.stats.startLog;
  assert.equal(log[0].kind, 'start');
  bound('native start: the start\'s sky, blue over red', log[0].top[2] - log[0].top[0], '>', 25);
  bound('native start: the start\'s ground, green over blue', log[0].bottom[1] - log[0].bottom[2], '>', 25);
  for (const f of log) bound(`native start: frame ${f.frame} (${f.kind}), black share`, f.black, '<', 0.01);
  assert.ok(log.some((f) => f.kind === 'meadow'), log.map((f) => f.kind).join(', '));
  assert.equal(progressive.stats.meadowReady, true);
  bound('native start: frames of the start\'s picture', progressive.stats.startFrames, '>=', 1);
  // --frames counts the meadow's frames: the screenshot is of the meadow, grass and all.
  bound('native start: grass-green share of the lower right', greenFraction(progressive.image, { x0: 0.5, y0: 0.7 }), '>', 0.15);
  const full = await runNative(['--start-log', '--start', 'full']);
  assert.equal(full.code, 0, full.stderr);
  assert.equal(full.stats.startFrames, 0);
  assert.equal(full.stats.startLog[0].kind, 'meadow');
  assert.equal(full.stats.startLog[0].grow, 1);
  const bad = await runNative(['--start', 'soon']);
  assert.equal(bad.code, 2);
  assert.match(bad.stderr, /--start expects progressive or full/);
});

test('a bad argument stops with a message naming it', async () => {
  const r = await runNative(['--camera', '1,2']);
  assert.equal(r.code, 2);
  assert.match(r.stderr, /--camera expects x,y,z,yaw,pitch/);
});
