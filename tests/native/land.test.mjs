// The land in the native program (heightmap=FILE): a 16-bit ramp stood on at its exact height, a
// mountain 20 km away on the horizon (and none the other way), and a file that cannot be used
// (missing, not a PNG) warned about by name with the hills drawn on. On a real land made by no one
// here (the USGS elevation model of the Jacksboro fault, 30 km across; scripts/real-land.mjs):
// heightAt against the ground as drawn (the depth buffer read back under chosen pixels), the
// clouds' shadows as shadowed and lit slopes side by side in one view, and a lake in its valleys.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { runNative } from '../lib/native.mjs';
import { meanColor, lumaStdDev, writePng } from '../lib/pixels.mjs';
import { bound } from '../lib/bounds.mjs';
import { setArgs } from '../lib/scenes.mjs';
import { encodePng } from '../../scripts/land-png.mjs';
import { jacksboro, JACKSBORO } from '../../scripts/real-land.mjs';

let dir, real;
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
  assert.ok(fs.existsSync(JACKSBORO), `${JACKSBORO} is missing: scripts/bootstrap.sh installs Debian's python-matplotlib-data`);
  real = jacksboro();
  fs.writeFileSync(file('jacksboro.png'), real.png);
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
  if (process.env.GRASS_DUMP) { writePng('/tmp/mountain-toward.png', toward.image); writePng('/tmp/mountain-away.png', away.image); }
  assert.equal(toward.code, 0, toward.stderr);
  assert.equal(away.code, 0, away.stderr);
  bound('the map: metres it reaches north of the walker', toward.stats.land.north + 10000, '>=', 30000);
  // The summit stands 2.9 km over the plain at 20 km: 8.2 degrees, some 50 rows over the horizon
  // (row 195 of 360 at pitch 3). Just over the horizon in the middle: the mountain's ground there
  // (olive, hazed), the sky's blue the other way.
  const region = { x0: 0.47, x1: 0.53, y0: 0.47, y1: 0.52 };
  const m = meanColor(toward.image, region), s = meanColor(away.image, region);
  // (Hazed blue by 20 km of air, darker than the sky by some 37 levels of luma.)
  bound('over the horizon: the sky\'s luma less the mountain\'s', s.luma - m.luma, '>', 20, `${JSON.stringify(m)} against ${JSON.stringify(s)}`);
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

// The real land, where it lies: its centre at the world's origin.
const realArgs = (extra) => setArgs({ heightmap: file('jacksboro.png'), heightmapRange: real.range.join(','),
  heightmapSize: real.size, ui: false, ...extra });

test('a real land: heightAt is the ground as drawn, read back from the depth under pixels near and far', async () => {
  // No blades, so every pixel below the horizon is the ground; looking down a slope at 20 degrees.
  const picks = [];
  for (const y of [200, 240, 290, 340]) for (const x of [60, 320, 580]) picks.push(x, y);
  const r = await runNative(['--camera', '2500,0,-4000,40,-20', ...picks.flatMap((_, i) => (i % 2 ? [] : ['--pick', `${picks[i]},${picks[i + 1]}`])),
    ...realArgs({ bladeCount: 0 })], { width: 640, height: 360, frames: 3 });
  assert.equal(r.code, 0, r.stderr);
  assert.equal(r.stats.land.width, real.width);
  const hits = r.stats.picks.filter(Boolean);
  assert.equal(hits.length, picks.length / 2, JSON.stringify(r.stats.picks));
  for (const p of hits) {
    const at = `${p.x.toFixed(1)},${p.z.toFixed(1)} (${p.distance.toFixed(1)} m off)`;
    if (p.distance < 60) bound(`drawn ground against heightAt at ${at}: off by`, Math.abs(p.y - p.heightAt), '<=', 0.05);
    else bound(`drawn ground against heightAt at ${at} (a coarser level): off by`, Math.abs(p.y - p.heightAt), '<=', 2);
  }
  bound('picks within 60 m', hits.filter((p) => p.distance < 60).length, '>=', 6);
});

test('a real land: the clouds\' shadows lie on its slopes as shadowed and lit patches side by side', async () => {
  const view = ['--camera', '0,0,0,180,-3', '--time', '5'];
  const clear = await runNative([...view, ...realArgs({ bladeCount: 20000, cloudCover: 0 })], { width: 480, height: 270, frames: 3 });
  const cloudy = await runNative([...view, ...realArgs({ bladeCount: 20000, cloudCover: 0.45 })], { width: 480, height: 270, frames: 3 });
  assert.equal(clear.code, 0, clear.stderr);
  assert.equal(cloudy.code, 0, cloudy.stderr);
  // The ridges 1 to 6 km north: each pixel against the same one under a clear sky.
  let dark = 0, lit = 0, n = 0;
  const w = clear.image.width, h = clear.image.height;
  const luma = (d, i) => d[i] * 0.3 + d[i + 1] * 0.6 + d[i + 2] * 0.1;
  for (let y = Math.floor(h * 0.42); y < Math.floor(h * 0.65); y++)
    for (let x = 0; x < w; x++) {
      const i = (y * w + x) * 4;
      const ratio = luma(cloudy.image.data, i) / Math.max(luma(clear.image.data, i), 1);
      if (ratio < 0.7) dark++;
      else if (ratio > 0.9) lit++;
      n++;
    }
  bound('the slopes in a cloud\'s shadow (share of the view)', dark / n, '>', 0.1);
  bound('the slopes in the sun (share of the view)', lit / n, '>', 0.1);
});

test('a real land with water: a lake fills its valleys, the walker wades on it, the drawn surface at its level', async () => {
  // Water at 420 m: a valley floor 280 m deep here (8.9 km east, 10 km south of the land's middle)
  // under 140 m of it, the ridges out of it. Looking along the valley, 10 degrees down.
  const view = ['--camera', '-8864,0,-10020,0,-10', '--time', '5'];
  const r = await runNative([...view, '--pick', '240,230', ...realArgs({ bladeCount: 20000, cloudCover: 0, waterLevel: 420 })],
    { width: 480, height: 270, frames: 3 });
  assert.equal(r.code, 0, r.stderr);
  const dry = await runNative([...view, ...realArgs({ bladeCount: 20000, cloudCover: 0 })], { width: 480, height: 270, frames: 3 });
  assert.equal(dry.code, 0, dry.stderr);
  if (process.env.GRASS_DUMP) { writePng('/tmp/real-lake.png', r.image); writePng('/tmp/real-dry.png', dry.image); }
  const lower = { x0: 0, x1: 1, y0: 0.6, y1: 1 };
  const wet = meanColor(r.image, lower), plain = meanColor(dry.image, lower);
  bound('a lake where the valley was: its blue over its green', wet.b - wet.g, '>', 0, JSON.stringify(wet));
  bound('the lake against the valley\'s meadow: (green less blue) apart', (plain.g - plain.b) - (wet.g - wet.b), '>', 15,
    `${JSON.stringify(wet)} against ${JSON.stringify(plain)}`);
  bound('the walker wades: its eye over the surface, off 1.65 m by', Math.abs(r.stats.camera.y - 420 - 1.65), '<=', 0.01);
  bound('without water it stands on the valley floor: metres below the surface', 420 - dry.stats.camera.y, '>', 100);
  const pick = r.stats.picks[0];
  assert.ok(pick, 'the lake under the view\'s lower middle');
  bound('the drawn surface against the water level: off by', Math.abs(pick.y - 420), '<=', 0.05);
  bound('the lake\'s bed under it: metres below the surface', 420 - pick.heightAt, '>', 50);
});
