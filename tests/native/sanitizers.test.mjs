// The desktop program built with AddressSanitizer + UndefinedBehaviorSanitizer (preset native-asan,
// build/native-asan/grass) renders frames with no sanitizer report: no memory error, no undefined
// behaviour, no leak. Sanitizer options come from tests/sanitizers/run.sh (every report is fatal;
// leak suppressions only for the system's GL stack). The unit tests under the same build run from
// scripts/test.sh (ctest over build/cmake-native-asan).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { ROOT } from '../lib/harness.mjs';
import { runNative } from '../lib/native.mjs';
import { lumaStdDev } from '../lib/pixels.mjs';
import { bound } from '../lib/bounds.mjs';

const ASAN_BIN = path.join(ROOT, 'build/native-asan/grass');
const LAUNCHER = ['bash', path.join(ROOT, 'tests/sanitizers/run.sh')];
const REPORT = /ERROR: AddressSanitizer|runtime error:|ERROR: LeakSanitizer|SUMMARY: \w*Sanitizer/;

function runSanitized(args, opts = {}) {
  assert.ok(fs.existsSync(ASAN_BIN), `${ASAN_BIN} is missing: build it with bash scripts/build.sh native-asan`);
  return runNative(args, { bin: ASAN_BIN, launcher: LAUNCHER, timeout: 240000, ...opts });
}

// A report fails with the report itself in the message.
function assertNoReport(r) {
  const m = r.stderr.match(REPORT);
  if (m) assert.fail(`sanitizer report (exit code ${r.code}):\n${r.stderr.slice(Math.max(0, m.index - 200), m.index + 8000)}`);
  assert.equal(r.code, 0, `exit code ${r.code}, stderr:\n${r.stderr.slice(0, 8000)}`);
}

test('the sanitizer build renders the default scene with no report', async () => {
  const r = await runSanitized(['--set', 'bladeCount=20000'], { frames: 2 });
  assertNoReport(r);
  assert.ok(r.image, 'a PNG was written');
  // The frame has structure.
  bound('default scene: luma standard deviation', lumaStdDev(r.image), '>', 10);
  // Grass was drawn.
  bound('default scene: instances drawn', r.stats.instancesDrawn, '>', 0);
  assert.equal(r.stderr.trim(), '', 'nothing on stderr');
});

test('hostile --set values are rejected or clamped with no report, in point light mode', async () => {
  const overlong = '9'.repeat(5000);
  const sets = [
    'bladeCount=1e12', 'terrainSize=NaN', 'seed=-5', 'lightColor=zzz', 'shadowMapSize=99999999',
    `windSpeed=${overlong}`, 'lightPitch=-inf', 'skyColor=#', 'pointLightPosition=1e30,-1e30,nan',
    'lightType=point',
    // Last: no blades at all (empty instance buffers), and keeps the frame cheap: 1e12 clamps to
    // the 16M maximum, which takes about a minute under the sanitizers.
    'bladeCount=-3',
  ];
  const r = await runSanitized(sets.flatMap((s) => ['--set', s]), { frames: 2, width: 160, height: 90 });
  assertNoReport(r);
  for (const name of ['terrainSize', 'seed', 'lightColor', 'shadowMapSize', 'windSpeed', 'lightPitch', 'skyColor',
    'pointLightPosition']) {
    const lines = r.stderr.split('\n').filter((l) => l.startsWith(`[settings] setting '${name}'`));
    assert.equal(lines.length, 1, `one warning for ${name}:\n${r.stderr.slice(0, 4000)}`);
  }
  assert.match(r.stderr, /setting 'bladeCount': '1e12': out of range .*clamped to 16777216/);
  assert.match(r.stderr, /setting 'bladeCount': '-3': out of range .*clamped to 0/);
  assert.match(r.stderr, /setting 'windSpeed': ignored '9{10,200}\.\.\.': value is too long/);
  // The overlong value is not echoed in full.
  bound('hostile values: characters on stderr', r.stderr.length, '<', 8000);
  assert.ok(r.image, 'a PNG was written');
  assert.equal(r.stats.bladeCount, 0);
  bound('hostile values: instances drawn with no blades', r.stats.instancesDrawn, '==', 0);
  // Terrain and sky are drawn.
  bound('hostile values: luma standard deviation', lumaStdDev(r.image), '>', 2);
});

test('the sanitizer build renders grass under a point light (cube shadows) with no report', async () => {
  const r = await runSanitized(['--set', 'lightType=point', '--set', 'bladeCount=5000', '--set', 'ui=false'],
    { frames: 1, width: 160, height: 90 });
  assertNoReport(r);
  assert.ok(r.image, 'a PNG was written');
  // The frame has structure.
  bound('point light: luma standard deviation', lumaStdDev(r.image), '>', 5);
  // Grass was drawn.
  bound('point light: instances drawn', r.stats.instancesDrawn, '>', 0);
});
