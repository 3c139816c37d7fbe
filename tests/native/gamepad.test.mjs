// The desktop's path from a gamepad to the camera: a stand-in pad (--gamepad, in place of the one
// GLFW would find) held for the whole run walks forward along the view, runs with RB and turns
// with the right stick, through the same mapping as every other device (src/scene/Controls.h).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { runNative } from '../lib/native.mjs';
import { bound, steppedSeconds } from '../lib/bounds.mjs';

const START = ['--camera', '-8,0,22,20,-6', '--set', 'bladeCount=2000', '--set', 'shadows=false', '--benchmark'];

// Metres walked and seconds of walking (each frame counts at most 0.25 s) in `frames` frames.
async function hold(pad, frames = 20) {
  const r = await runNative([...START, '--gamepad', pad], { frames });
  assert.equal(r.code, 0, r.stderr);
  const c = r.stats.camera;
  // frameTimes[i]: the time between frame starts i and i+1; the first frame walks for none.
  const seconds = steppedSeconds(r.stats.frameTimes);
  return { c, walked: Math.hypot(c.x + 8, c.z - 22), seconds, stderr: r.stderr };
}

test('a gamepad walks the desktop camera forward, runs with RB and turns with the right stick', async () => {
  const still = await hold('0.1,-0.1,0.05,0');  // inside the dead zone
  bound('dead zone: metres walked', still.walked, '<', 1e-6, JSON.stringify(still.c));
  bound('dead zone: yaw, degrees', still.c.yaw, '==', 20, JSON.stringify(still.c));

  const walk = await hold('0,-1,0,0');
  bound('walk: metres walked', walk.walked, '>', 0.2, `in ${walk.seconds} s`);
  const dir = Math.atan2(walk.c.x + 8, -(walk.c.z - 22)) * 180 / Math.PI;
  // Forward along the view (yaw 20).
  bound('walk: direction off the view, degrees', Math.abs(dir - 20), '<', 3, `walked towards ${dir} deg`);
  // 4 m/s.
  bound('walk: speed, distance from 4 m/s', Math.abs(walk.walked / walk.seconds - 4), '<', 0.8,
    `${(walk.walked / walk.seconds).toFixed(2)} m/s`);

  const run = await hold('0,-1,0,0,1');
  const ratio = (run.walked / run.seconds) / (walk.walked / walk.seconds);
  bound('RB: run over walk speed (low)', ratio, '>', 2.5);
  bound('RB: run over walk speed (high)', ratio, '<', 3.5);

  // Half a push on the right stick: past the 0.15 dead zone, squared, of 150 degrees a second.
  const turn = await hold('0,0,0.5,0');
  const rate = 150 * ((0.5 - 0.15) / 0.85) ** 2;
  const turned = turn.c.yaw - 20;
  // Looking does not walk.
  bound('turn: metres walked', turn.walked, '<', 1e-6);
  bound('turn: degrees turned, off the expected', Math.abs(turned - rate * turn.seconds), '<', 0.1 * rate * turn.seconds,
    `the right stick turned ${turned.toFixed(2)} deg; ${rate.toFixed(1)} deg/s for ${turn.seconds.toFixed(2)} s`);
  assert.equal(turn.stderr.trim(), '', 'nothing on stderr');
});

test('a bad --gamepad stops with a message naming it', async () => {
  const r = await runNative(['--gamepad', '0,0,3,0']);
  assert.equal(r.code, 2);
  assert.match(r.stderr, /--gamepad expects lx,ly,rx,ry/);
});
