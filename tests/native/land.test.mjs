// The land in the native program (heightmap=FILE): a 16-bit ramp stood on at its exact height, a
// mountain 20 km away on the horizon (and none the other way), and a file that cannot be used
// (missing, not a PNG) warned about by name with the hills drawn on.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { runNative } from '../lib/native.mjs';
import { meanColor, lumaStdDev } from '../lib/pixels.mjs';
import { bound } from '../lib/bounds.mjs';
import { setArgs } from '../lib/scenes.mjs';
import { encodePng } from '../../scripts/land-png.mjs';

let dir;
const file = (name) => path.join(dir, name);
before(() => {
  dir = fs.mkdtempSync(path.join(os.tmpdir(), 'grass-land-'));
  // 64 x 4 samples, column c at 1000 c of 65535 (100 c metres with heightmapRange 0,6553.5).
  const w = 64, h = 4;
  fs.writeFileSync(file('ramp.png'), encodePng({ width: w, height: h, depth: 16, channels: 1,
    samples: Array.from({ length: w * h }, (_, i) => (i % w) * 1000) }));
  // A plain at 100 m, 51.1 km a side (100 m a sample), with a cone 3,000 m high and 3.5 km round
  // 10 km north of its centre (north: +Z, the image's top).
  const n = 512, side = 51100, cone = [];
  for (let y = 0; y < n; y++)
    for (let x = 0; x < n; x++) {
      const wx = side / 2 - x * 100, wz = side / 2 - y * 100;  // column 0 the west edge (+X), row 0 the north (+Z)
      const r = Math.hypot(wx, wz - 10000);
      cone.push((100 + 2900 * Math.max(0, 1 - r / 3500) ** 1.3) / 4000 * 65535);
    }
  fs.writeFileSync(file('mountain.png'), encodePng({ width: n, height: n, depth: 16, channels: 1, samples: cone }));
  fs.writeFileSync(file('notpng.png'), 'GIF89a not a heightmap');
});
after(() => { if (dir) fs.rmSync(dir, { recursive: true, force: true }); });

const RAMP = { heightmap: '', heightmapRange: '0,6553.5', heightmapSize: 630, heightmapCenter: '0,0', heightmapEdge: 'flat',
  terrainDetail: 0 };

test('heightmap=FILE: the walker stands on a 16-bit ramp at its exact height, the land as the stats say', async () => {
  for (const x of [250, -137.5]) {
    const r = await runNative(['--camera', `${x},0,3,90,-5`, ...setArgs({ ...RAMP, heightmap: file('ramp.png'), bladeCount: 20000 })],
      { frames: 2 });
    assert.equal(r.code, 0, r.stderr);
    assert.equal(r.stats.land.heightmap, true);
    assert.equal(r.stats.land.width, 64);
    assert.equal(r.stats.land.height, 4);
    bound('ramp: metres between samples, off by', Math.abs(r.stats.land.spacing - 10), '<=', 1e-9);
    // Column 0 is the west edge (+X, x = 315), each column 10 m east and 100 m higher.
    const ground = (315 - x) * 10;
    bound(`ramp at x ${x}: the eye above the ground, off 1.65 m by`, Math.abs(r.stats.camera.y - ground - 1.65), '<=', 1e-3);
    bound(`ramp at x ${x}: the picture's detail (not blank)`, lumaStdDev(r.image), '>', 8);
  }
});

test('a mountain 20 km away stands on the horizon; the other way the plain meets the sky', async () => {
  const args = (yaw) => ['--camera', `0,0,-10000,${yaw},3`, ...setArgs({ heightmap: file('mountain.png'), heightmapRange: '0,4000',
    heightmapSize: 51100, cloudCover: 0, bladeCount: 20000, ui: false })];
  const toward = await runNative(args(180), { width: 640, height: 360, frames: 3 });  // yaw 180: north
  const away = await runNative(args(0), { width: 640, height: 360, frames: 3 });
  assert.equal(toward.code, 0, toward.stderr);
  assert.equal(away.code, 0, away.stderr);
  bound('the map: metres it reaches north of the walker', toward.stats.land.north + 10000, '>=', 30000);
  // The summit stands 2.9 km over the plain at 20 km: 8.2 degrees, some 50 rows over the horizon
  // (row 195 of 360 at pitch 3). Just over the horizon in the middle: the mountain's ground there
  // (olive, hazed), the sky's blue the other way.
  const region = { x0: 0.47, x1: 0.53, y0: 0.47, y1: 0.52 };
  const m = meanColor(toward.image, region), s = meanColor(away.image, region);
  bound('over the horizon: the sky\'s blue less the mountain\'s', s.b - m.b, '>', 60, `${JSON.stringify(m)} against ${JSON.stringify(s)}`);
  // Beside the mountain the sky is the same both ways.
  const side = { x0: 0.05, x1: 0.2, y0: 0.47, y1: 0.52 };
  bound('beside it: the two skies\' blue apart', Math.abs(meanColor(toward.image, side).b - meanColor(away.image, side).b), '<', 25);
});

test('a heightmap that cannot be used is named in a warning, and the hills are drawn on', async () => {
  for (const [name, why] of [['missing.png', /the file could not be opened/], ['notpng.png', /not a PNG/]]) {
    const r = await runNative(setArgs({ heightmap: file(name), bladeCount: 20000 }), { frames: 2 });
    assert.equal(r.code, 0, r.stderr);
    assert.match(r.stderr, new RegExp(`heightmap '${file(name).replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}'`));
    assert.match(r.stderr, why);
    assert.match(r.stderr, /the land stays as it was/);
    assert.equal(r.stats.land.heightmap, false);
    bound(`${name}: the hills' height under the walker (|m|)`, Math.abs(r.stats.camera.y - 1.65), '<=', 9.5);
    bound(`${name}: the picture's detail (not blank)`, lumaStdDev(r.image), '>', 8);
  }
});
