// The npm package as a site that is not ours takes it: `npm run package`'s tarball installed by path
// into a scratch project (npm install, offline), imported by name through an import map, and its
// page shows two meadows with different attributes; a program of three.js and the layer bundled
// with esbuild draws three's box in the meadow. The package's TypeScript declaration types a
// program that uses the element, and rejects one that misuses it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFile } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { ROOT, engine, launchBrowser, startServer } from '../lib/harness.mjs';
import { differsFraction, greenFraction, lumaStdDev } from '../lib/pixels.mjs';
import { bound } from '../lib/bounds.mjs';

const skip = engine !== 'chromium' ? 'Chromium only (tests/browser/engines.txt)' : false;
let dir, site, tgz;

const run = (cmd, args, cwd) => new Promise((resolve) => {
  execFile(cmd, args, { cwd, timeout: 300000, maxBuffer: 32 << 20 }, (err, stdout, stderr) =>
    resolve({ code: err ? (err.code ?? 1) : 0, stdout, stderr }));
});
const ok = (r, what) => assert.equal(r.code, 0, `${what} failed:\n${r.stdout}\n${r.stderr}`);

before(async () => {
  if (skip) return;
  dir = fs.mkdtempSync(path.join(os.tmpdir(), 'grass-package-'));
  ok(await run('node', [path.join(ROOT, 'scripts/package.mjs'), '--no-build', '--out', path.join(dir, 'dist')], ROOT), 'npm run package');
  const made = fs.readdirSync(path.join(dir, 'dist')).filter((f) => /^grass-meadow-\d+\.\d+\.\d+\.tgz$/.test(f));
  assert.equal(made.length, 1, `the tarball: ${made}`);
  tgz = path.join(dir, 'dist', made[0]);
  site = path.join(dir, 'site');
  fs.mkdirSync(site);
  fs.writeFileSync(path.join(site, 'package.json'), JSON.stringify({ name: 'scratch-site', private: true, type: 'module' }));
  ok(await run('npm', ['install', '--offline', '--no-audit', '--no-fund', '--ignore-scripts', tgz], site), 'npm install <tarball>');
  fs.writeFileSync(path.join(site, 'index.html'), `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>scratch</title><link rel="icon" href="data:,">
<script type="importmap">{ "imports": { "grass-meadow": "./node_modules/grass-meadow/grass-meadow.js" } }</script>
<script type="module">import 'grass-meadow';</script>
<style>body { margin: 0; display: flex } grass-meadow { width: 320px; height: 180px }</style>
</head><body>
<grass-meadow id="noon" time-of-day="12" blade-count="40000" loading="eager"></grass-meadow>
<grass-meadow id="evening" time-of-day="17" blade-count="40000" cloud-cover="0.5" loading="eager"></grass-meadow>
</body></html>
`);
});
after(() => { if (dir) fs.rmSync(dir, { recursive: true, force: true }); });

test('the tarball holds the element, its wasm and its types, and names itself grass-meadow', { skip }, () => {
  const pkgDir = path.join(site, 'node_modules/grass-meadow');
  const pkg = JSON.parse(fs.readFileSync(path.join(pkgDir, 'package.json'), 'utf8'));
  assert.equal(pkg.name, 'grass-meadow');
  assert.equal(path.basename(tgz), `grass-meadow-${pkg.version}.tgz`);
  assert.equal(pkg.exports['.'].default, './grass-meadow.js');
  assert.equal(pkg.exports['.'].types, './grass-meadow.d.ts');
  for (const f of ['grass-meadow.js', 'grass-meadow-settings.js', 'grass-module.js', 'grass.js', 'grass.wasm', 'grass-meadow.d.ts'])
    assert.ok(fs.existsSync(path.join(pkgDir, f)), `${f} in the package`);
  const wasm = fs.readFileSync(path.join(pkgDir, 'grass.wasm'));
  assert.equal(wasm.subarray(0, 4).toString('latin1'), '\0asm');
});

test('a scratch project imports it by name and its page shows two different meadows', { skip }, async () => {
  const browser = await launchBrowser();
  const server = await startServer('/', site);
  try {
    const page = await browser.newPage({ viewport: { width: 640, height: 180 } });
    const messages = [];
    page.on('console', (m) => { if (m.type() === 'warning' || m.type() === 'error') messages.push(`${m.type()}: ${m.text()}`); });
    page.on('pageerror', (e) => messages.push(`pageerror: ${e.message}`));
    await page.goto(server.url);
    await page.waitForFunction(() => ['noon', 'evening'].every((id) => document.getElementById(id).loaded), null, { timeout: 120000 });
    const shots = {};
    for (const id of ['noon', 'evening']) {
      const r = await page.evaluate(async (sel) => {
        const m = document.getElementById(sel);
        m.freeze(2);
        await m.frames(2);
        const c = await m.capture();
        let s = '';
        for (let i = 0; i < c.data.length; i += 0x8000) s += String.fromCharCode.apply(null, c.data.subarray(i, i + 0x8000));
        return { width: c.width, height: c.height, b64: btoa(s), tod: m.timeOfDay, blades: m.stats().bladesDrawn };
      }, id);
      shots[id] = { width: r.width, height: r.height, data: Buffer.from(r.b64, 'base64'), tod: r.tod, blades: r.blades };
    }
    assert.equal(shots.noon.tod, 12);
    assert.equal(shots.evening.tod, 17);
    for (const [id, img] of Object.entries(shots)) {
      assert.equal(img.width, 320);
      bound(`package, ${id}: luma standard deviation (not blank)`, lumaStdDev(img), '>', 8);
      // Blades drawn, not bare ground (0): 3,678 at noon in a 320x180 meadow (measured).
      bound(`package, ${id}: blades in view`, img.blades, '>', 500);
    }
    // Grass, not bare ground (blade-count 0 leaves no pixel grass-green) in the noon light; 17:00's
    // golden light under half cover leaves few pixels that green (0.5 % in a CI run), so there the
    // meadow's own count of blades in view says it.
    bound('package, noon: grass-green share of the lower third', greenFraction(shots.noon, { y0: 0.67 }), '>', 0.01);
    // Different attributes, different pictures (noon under a clear sky, 17:00 under half cover).
    bound('package: share of pixels that differ between the two', differsFraction(shots.noon, shots.evening), '>', 0.2);
    assert.deepEqual(messages, []);
  } finally {
    await browser.close();
    await server.close();
  }
});

test('a scratch project bundles the three.js layer with esbuild: three\'s box stands in the meadow', { skip }, async () => {
  // The page's program: three from npm (this project's devDependency), the layer by its package name.
  fs.writeFileSync(path.join(site, 'layer.js'), `import * as THREE from 'three';
import { MeadowLayer } from 'grass-meadow/three';
const canvas = document.querySelector('canvas');
const renderer = new THREE.WebGLRenderer({ canvas });
const camera = new THREE.PerspectiveCamera(60, canvas.width / canvas.height, 0.05, 6000);
const meadow = await MeadowLayer.create(renderer, { bladeCount: 40000, timeOfDay: 12 });
const scene = new THREE.Scene();
meadow.applyLighting(scene);
const box = new THREE.Mesh(new THREE.BoxGeometry(1, 1, 1), new THREE.MeshBasicMaterial({ color: 0xff00ff, toneMapped: false }));
box.position.set(0, meadow.heightAt(0, -5) + 0.8, -5);
scene.add(box);
camera.position.set(0, meadow.heightAt(0, 0) + 1.7, 0);
camera.lookAt(0, meadow.heightAt(0, -6) + 0.6, -6);
meadow.render(camera, 5);
renderer.render(scene, camera);
const gl = renderer.getContext(), w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
const px = new Uint8Array(w * h * 4);
gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
let magenta = 0;
for (let i = 0; i < px.length; i += 4) if (px[i] === 255 && px[i + 1] === 0 && px[i + 2] === 255) magenta++;
const row = (y) => [0, 1, 2].map((c) => { let s = 0; for (let x = 0; x < w; x++) s += px[(y * w + x) * 4 + c]; return s / w; });
window.result = { magenta, sky: row(h - 3), ground: row(3), error: gl.getError() };
`);
  const esbuild = await import(path.join(ROOT, 'node_modules/esbuild/lib/main.js'));
  const built = await esbuild.build({ entryPoints: [path.join(site, 'layer.js')], bundle: true, format: 'esm', target: 'es2022',
    outfile: path.join(site, 'dist/layer.js'), nodePaths: [path.join(ROOT, 'node_modules')], logLevel: 'silent' });
  assert.deepEqual(built.errors, []);
  // The one step a bundle needs (docs/EMBEDDING.md): grass.wasm beside it.
  fs.copyFileSync(path.join(site, 'node_modules/grass-meadow/grass.wasm'), path.join(site, 'dist/grass.wasm'));
  fs.writeFileSync(path.join(site, 'bundled.html'), `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>bundled</title>
<link rel="icon" href="data:,"></head><body style="margin: 0"><canvas width="320" height="180"></canvas>
<script type="module" src="dist/layer.js"></script></body></html>`);
  const browser = await launchBrowser();
  const server = await startServer('/', site);
  try {
    const page = await browser.newPage({ viewport: { width: 320, height: 180 } });
    const messages = [];
    page.on('console', (m) => { if (m.type() === 'warning' || m.type() === 'error') messages.push(`${m.type()}: ${m.text()}`); });
    page.on('pageerror', (e) => messages.push(`pageerror: ${e.message}`));
    await page.goto(server.url + 'bundled.html');
    await page.waitForFunction(() => window.result, null, { timeout: 120000 });
    const r = await page.evaluate(() => window.result);
    assert.equal(r.error, 0);
    bound('bundled layer: three\'s box in the meadow: pixels', r.magenta, '>', 100);
    bound('bundled layer: the sky\'s blue over its red', r.sky[2] - r.sky[0], '>', 30, JSON.stringify(r.sky));
    bound('bundled layer: the ground\'s green over its blue', r.ground[1] - r.ground[2], '>', 5, JSON.stringify(r.ground));
    assert.deepEqual(messages, []);
  } finally {
    await browser.close();
    await server.close();
  }
});

test("the package's TypeScript declaration types the element, and rejects its misuse", { skip }, async () => {
  const tsc = path.join(ROOT, 'node_modules/.bin/tsc');
  const flags = ['--noEmit', '--strict', '--target', 'es2020', '--module', 'esnext', '--moduleResolution', 'bundler',
    '--lib', 'es2020,dom'];
  fs.writeFileSync(path.join(site, 'good.ts'), `import 'grass-meadow';
import { createMeadow } from 'grass-meadow/webgl';
import type { GrassMeadowElement, GrassMeadowSettings } from 'grass-meadow';
const m: GrassMeadowElement = document.createElement('grass-meadow');
m.timeOfDay = 18;
m.antiAliasing = 'taa';
m.controls = 'walk';
m.addEventListener('error', (e) => console.log(e.detail.message));
const s: Partial<GrassMeadowSettings> = m.set({ bladeCount: 300000, cloudCover: 0.5 });
m.frames(3).then((n: number) => { const times: number[] = m.frameTimes(); console.log(n, times.length); return m.capture(); }).then((c) => console.log(c.width, c.data.length, s.bladeCount));
const found = document.querySelector('grass-meadow');
if (found) found.freeze(null);
m.heightmapSize = 8000;
m.addEventListener('landload', (e) => console.log(e.detail.heightmap, e.detail.width));
m.addEventListener('landerror', (e) => console.log(e.detail.message));
const cleared: number = m.addClearing({ shape: 'path', points: [[0, 0], [10, 5]], width: 1.5 });
m.removeClearing(cleared);
m.paintGrass(1, 2, 0.5, 0);
const g = m.grassAt(1, 2);
if (g) console.log(g.density + g.height + g.trampled);
m.setHeightmap(new Float32Array(4), 2, 2).then((land) => console.log(land.spacing));
const gl = document.createElement('canvas').getContext('webgl2');
if (gl) createMeadow(gl, { bladeCount: 1000 }).then((w) => {
  w.set({ heightmap: 'land.png', heightmapSize: 8000 });
  w.setTramplers([{ id: 1, x: 0, z: 0, radius: 0.5 }]);
  const id: number = w.addMesh({ positions: new Float32Array(9), normals: new Float32Array(9), drawn: false });
  w.setMeshTransform(id, new Float64Array(16));
  const l = w.lighting();
  console.log(l.fogExtinction, l.fogColor[0], w.grassAt(0, 0)?.trampled);
  return w.loaded();
}).then((land) => console.log(land?.spacing));
`);
  ok(await run(tsc, [...flags, 'good.ts'], site), 'tsc on a program that uses the element');
  fs.writeFileSync(path.join(site, 'bad.ts'), `import 'grass-meadow';
const m = document.createElement('grass-meadow');
m.timeOfDay = 'noon';
m.antiAliasing = 'msaa';
m.fly();
`);
  const r = await run(tsc, [...flags, 'bad.ts'], site);
  assert.notEqual(r.code, 0, 'tsc accepted a misuse');
  // One error for each misuse, on its line.
  for (const line of [3, 4, 5]) assert.match(r.stdout, new RegExp(`bad\\.ts\\(${line},`), r.stdout);
});
