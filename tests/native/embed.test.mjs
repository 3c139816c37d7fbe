// The library as another program takes it: `cmake --install` the grass package into a prefix, move
// the prefix, build examples/embed-native against it with find_package(grass), and run it under
// Xvfb. Its picture holds its own object (a red post) standing in the meadow (hidden, the picture
// loses it and its shadow) and the grass; the post tramples the grass on its way (trampling=false
// leaves it standing); the installed headers are include/grass/ alone, with no GL, ImGui, GLFW or
// GLM in them. The program's own GL drawn after the meadow (a yellow marker, its foot in the
// ground) is depth-tested against the meadow's depth (grass::Target::depth): the grass hides its foot.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFile } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { ROOT } from '../lib/harness.mjs';
import { readPng, compare, greenFraction, lumaStdDev } from '../lib/pixels.mjs';
import { bound } from '../lib/bounds.mjs';
import { encodePng } from '../../scripts/land-png.mjs';

const BUILD = path.join(ROOT, 'build/cmake-native');
let dir, moved, exe;

const run = (cmd, args, opts = {}) => new Promise((resolve) => {
  execFile(cmd, args, { timeout: 300000, maxBuffer: 32 << 20, ...opts }, (err, stdout, stderr) =>
    resolve({ code: err ? (err.code ?? 1) : 0, stdout, stderr }));
});
const ok = (r, what) => assert.equal(r.code, 0, `${what} failed:\n${r.stdout}\n${r.stderr}`);

before(async () => {
  dir = fs.mkdtempSync(path.join(os.tmpdir(), 'grass-embed-'));
  const prefix = path.join(dir, 'prefix');
  ok(await run('cmake', ['--install', BUILD, '--prefix', prefix]), 'cmake --install');
  // Moved after installing: every path in the package must be relative to where it lies.
  moved = path.join(dir, 'elsewhere', 'grass');
  fs.mkdirSync(path.dirname(moved), { recursive: true });
  fs.renameSync(prefix, moved);
  const build = path.join(dir, 'build');
  ok(await run('cmake', ['-S', path.join(ROOT, 'examples/embed-native'), '-B', build, '-G', 'Ninja',
    '-DCMAKE_BUILD_TYPE=Release', `-DCMAKE_PREFIX_PATH=${moved}`]), 'configuring the example');
  ok(await run('cmake', ['--build', build]), 'building the example');
  exe = path.join(build, 'embed-native');
});
after(() => { if (dir) fs.rmSync(dir, { recursive: true, force: true }); });

async function shot(extra = []) {
  const png = path.join(dir, `shot-${(extra.join('-') || 'default').replace(/[^A-Za-z0-9=,.-]/g, '_')}.png`);
  const r = await run('xvfb-run', ['-a', '-s', '-screen 0 1280x720x24', exe, '--frames', '45', '--width', '320',
    '--height', '180', '--screenshot', png, ...extra], { timeout: 180000 });
  ok(r, `embed-native ${extra.join(' ')}`);
  return { image: readPng(png), stats: JSON.parse(r.stdout.trim().split('\n').at(-1)) };
}

const band = (img, y0, y1) => ({ width: img.width, height: Math.round((y1 - y0) * img.height),
  data: img.data.subarray(Math.round(y0 * img.height) * img.width * 4, Math.round(y1 * img.height) * img.width * 4) });

test('the installed package holds include/grass/ and nothing of ImGui, GLFW or GLM', () => {
  const headers = fs.readdirSync(path.join(moved, 'include'), { recursive: true }).filter((f) => f.endsWith('.h'));
  assert.deepEqual(headers.sort(), ['grass/Meadow.h', 'grass/Settings.h']);
  for (const h of headers) {
    const text = fs.readFileSync(path.join(moved, 'include', h), 'utf8');
    assert.doesNotMatch(text, /#include\s*[<"](imgui|GLFW|glm|GLES)/, `${h} includes a third-party header`);
  }
  assert.ok(fs.existsSync(path.join(moved, 'lib/cmake/grass/grassConfig.cmake')));
});

// The example steps its clock by 1/30 s a frame, so each run draws the same 45 frames: the values
// below were the same in every run here (320x180, llvmpipe).
test('a program of its own draws the meadow with its object in it, and the object tramples the grass', async () => {
  const on = await shot();
  const hidden = await shot(['--hide-post']);
  const flat = await shot(['trampling=false']);
  // The post and its shadow: measured 2.00 % of the pixels changed.
  const post = compare(on.image, hidden.image);
  bound('embed: share of pixels the post changes', post.fractionOver, '>', 0.005);
  // Measured 15.1 % of the lower half grass-green (the 9:00 sun, low behind the grass).
  bound('embed: grass-green share of the lower half', greenFraction(band(on.image, 0.5, 1)), '>', 0.1);
  bound('embed: meshes the meadow holds', on.stats.meshes, '==', 1);
  bound('embed: blades drawn', on.stats.bladesDrawn, '>', 10000);
  // The post's trail (trampling=false keeps the post and drops the trail): measured 0.63 % of the
  // pixels, mean 0.34; a trampler that bent nothing reads 0.
  const trail = compare(on.image, flat.image);
  bound('embed: share of pixels the trail changes', trail.fractionOver, '>', 0.002);
  bound('embed: mean difference the trail makes', trail.meanAbs, '>', 0.1);
  assert.equal(on.stats.error, null);
});

test('--heightmap FILE stands the meadow and its object on a land of its own; a file that is no PNG stops it with why', async () => {
  // A plain at 250 m with a hill 40 m high 30 m to the north-west (9 x 9 samples over 160 m).
  const file = path.join(dir, 'land.png'), bad = path.join(dir, 'bad.png');
  const samples = [];
  for (let y = 0; y < 9; y++) for (let x = 0; x < 9; x++) samples.push((250 + 40 * Math.exp(-((x - 2) ** 2 + (y - 2) ** 2) / 2)) / 500 * 65535);
  fs.writeFileSync(file, encodePng({ width: 9, height: 9, depth: 16, channels: 1, samples }));
  fs.writeFileSync(bad, 'not a png');
  const land = await shot(['--heightmap', file, 'heightmapRange=0,500', 'heightmapSize=160', 'heightmapEdge=flat']);
  const hills = await shot();
  // The same frames over another ground: most of the picture changes, the post and the grass stay.
  bound('embed on a land: share of pixels unlike the hills\' picture', compare(land.image, hills.image).fractionOver, '>', 0.2);
  // The low morning sun behind the land's hill leaves its grass in shade (little of it bright green):
  // the blades are counted instead, and the picture is not blank.
  bound('embed on a land: the picture\'s luma spread (not blank)', lumaStdDev(land.image), '>', 8);
  bound('embed on a land: blades drawn', land.stats.bladesDrawn, '>', 10000);
  const r = await run('xvfb-run', ['-a', '-s', '-screen 0 1280x720x24', exe, '--frames', '1', '--heightmap', bad]);
  assert.equal(r.code, 1);
  assert.match(r.stderr, /embed-native: heightmap '.*bad\.png': not a PNG file/);
});

// The marker: drawn by the program's own shader after the meadow, one flat colour (255, 217, 0).
const markerPixels = (img) => {
  let n = 0;
  for (let i = 0; i < img.data.length; i += 4)
    if (img.data[i] === 255 && Math.abs(img.data[i + 1] - 217) <= 1 && img.data[i + 2] === 0) n++;
  return n;
};

test('the program\'s own GL after the meadow, depth-tested against the meadow\'s depth: the grass hides the marker\'s foot', async () => {
  const depth = await shot(['--hide-post']);
  const over = await shot(['--hide-post', '--no-depth']);
  const none = await shot(['--hide-post', '--no-marker']);
  const seen = markerPixels(depth.image), whole = markerPixels(over.image);
  bound('the marker drawn without the meadow\'s depth: pixels', whole, '>', 100);
  bound('the marker in the meadow\'s depth: pixels', seen, '>', 30);
  // Its foot, 0.3 m under the ground and in the grass, is hidden.
  bound('the marker in the meadow\'s depth: share of its whole', seen / whole, '<', 0.9);
  assert.equal(markerPixels(none.image), 0);
  // The meadow's own picture is the same either way (its depth is written after its colour).
  bound('the meadow with and without writing its depth: share of pixels apart', compare(depth.image, over.image).fractionOver, '<', 0.05);
});
