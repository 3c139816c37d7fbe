// npm run package: the npm package of <grass-meadow>, build/package/grass-meadow-<version>.tgz.
// Its package.json names it grass-meadow and exports the element's module; inside are the module,
// the settings list it imports, the WebAssembly module behind it (grass.js, grass.wasm) and its
// loader (grass-module.js), a TypeScript
// declaration of the element (attributes, properties, methods, events; written here from
// web/grass-meadow-settings.js) and a README. The version is the library's (include/grass/Meadow.h).
// Builds the web target first unless --no-build is given (the web build must then be current).
//   node scripts/package.mjs [--no-build] [--out DIR]
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { SETTINGS, kebab } from '../web/grass-meadow-settings.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const args = process.argv.slice(2);
const fail = (msg) => { console.error(`[package] ERROR: ${msg}`); process.exit(1); };
let build = true, outDir = path.join(ROOT, 'build/package');
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--no-build') build = false;
  else if (args[i] === '--out' && args[i + 1]) outDir = path.resolve(args[++i]);
  else fail(`unknown argument '${args[i]}' (--no-build, --out DIR)`);
}

const header = fs.readFileSync(path.join(ROOT, 'include/grass/Meadow.h'), 'utf8');
const m = header.match(/kVersionMajor = (\d+), kVersionMinor = (\d+), kVersionPatch = (\d+)/);
if (!m) fail('include/grass/Meadow.h holds no kVersionMajor/Minor/Patch');
const version = `${m[1]}.${m[2]}.${m[3]}`;

if (build) execFileSync('bash', [path.join(ROOT, 'scripts/build.sh'), 'web'], { stdio: 'inherit' });
const WEB = path.join(ROOT, 'build/web');
const FILES = ['grass-meadow.js', 'grass-meadow-settings.js', 'grass-module.js', 'grass-land.js', 'grass-webgl.js', 'grass-three.js', 'grass.js', 'grass.wasm'];
for (const f of FILES) if (!fs.existsSync(path.join(WEB, f))) fail(`build/web/${f} is missing: build the web target (bash scripts/build.sh web)`);

const stage = path.join(outDir, 'grass-meadow');
fs.rmSync(stage, { recursive: true, force: true });
fs.mkdirSync(stage, { recursive: true });
for (const f of FILES) fs.copyFileSync(path.join(WEB, f), path.join(stage, f));

const pkg = {
  name: 'grass-meadow',
  version,
  description: '<grass-meadow>: a real-time meadow of wind-blown grass on endless hills, as a web component (WebAssembly, WebGL2)',
  license: 'MIT',
  type: 'module',
  main: './grass-meadow.js',
  module: './grass-meadow.js',
  types: './grass-meadow.d.ts',
  exports: {
    '.': { types: './grass-meadow.d.ts', default: './grass-meadow.js' },
    './webgl': { types: './grass-webgl.d.ts', default: './grass-webgl.js' },
    './three': { types: './grass-three.d.ts', default: './grass-three.js' },
    './grass-meadow-settings.js': './grass-meadow-settings.js',
    './grass-module.js': './grass-module.js',
    './grass.wasm': './grass.wasm',
    './package.json': './package.json',
  },
  files: [...FILES, 'grass-meadow.d.ts', 'grass-webgl.d.ts', 'grass-three.d.ts', 'README.md'],
  // grass-meadow/three imports three.js; the element and grass-meadow/webgl need nothing.
  peerDependencies: { three: '>=0.160.0' },
  peerDependenciesMeta: { three: { optional: true } },
  sideEffects: ['./grass-meadow.js'],
  keywords: ['web-component', 'custom-element', 'webgl2', 'webassembly', 'grass', 'terrain'],
};
fs.writeFileSync(path.join(stage, 'package.json'), JSON.stringify(pkg, null, 2) + '\n');

// --- the TypeScript declaration -------------------------------------------------------------
const settingProps = Object.entries(SETTINGS).map(([name, [, ts, what]]) =>
  `  /** ${what}. Attribute: \`${kebab(name)}\`. */\n  ${name}: ${ts};`).join('\n');
const settingsType = Object.entries(SETTINGS).map(([name, [, ts]]) => `  ${name}: ${ts};`).join('\n');
const attributeNames = Object.keys(SETTINGS).map((n) => `  | '${kebab(n)}'`).join('\n');
const dts = `// <grass-meadow> ${version}: the element's attributes, properties, methods and events.
// Written by scripts/package.mjs from the element's settings list.

/** Every setting of the meadow, with the value the element's properties give. */
export interface GrassMeadowSettings {
${settingsType}
}

/** The element's attributes: every setting in kebab-case, and the view's own. */
export type GrassMeadowAttribute =
${attributeNames}
  | 'controls' | 'camera' | 'auto-turn' | 'loading' | 'alt' | 'benchmark';

/** Where the camera stands and looks: metres (y follows the ground) and degrees. */
export interface GrassMeadowCamera {
  x: number;
  y: number;
  z: number;
  /** degrees; 0 looks towards -z, 90 towards +x */
  yaw: number;
  /** degrees, -89 to 89; positive looks up */
  pitch: number;
}

/** A picture read back from the element: RGBA, rows top first. */
export interface GrassMeadowCapture {
  width: number;
  height: number;
  data: Uint8Array;
}

/** What the last frame drew (the library's statistics as JSON, plus the frames drawn and the size). */
export interface GrassMeadowStats {
  frame: number;
  renderer?: string;
  width?: number;
  height?: number;
  instancesDrawn?: number;
  drawCalls?: number;
  bladesDrawn?: number;
  [field: string]: unknown;
}

/** The land in use (land()). */
export interface GrassMeadowLand {
  heightmap: boolean;
  source: string;
  minHeight: number;
  maxHeight: number;
  width?: number;
  height?: number;
  spacing?: number;
  mapMinHeight?: number;
  mapMaxHeight?: number;
  west?: number;
  east?: number;
  north?: number;
  south?: number;
  bytes?: number;
  warnings: string[];
  error: string | null;
}

/** A shape inside which no grass grows (world metres; angle in degrees; margin 0.15 m unless given). */
export type GrassMeadowClearing =
  | { shape: 'circle'; x: number; z: number; radius: number; margin?: number }
  | { shape: 'rect'; x: number; z: number; width: number; depth: number; angle?: number; margin?: number }
  | { shape: 'path'; points: Array<[number, number]>; width: number; margin?: number };

/** The grass at a point (grassAt()). */
export interface GrassMeadowGrass {
  density: number;
  height: number;
  trampled: number;
}

export interface GrassMeadowPick {
  x: number;
  y: number;
  z: number;
  /** metres from the eye */
  distance: number;
}

export interface GrassMeadowEventMap extends Omit<HTMLElementEventMap, 'load' | 'error'> {
  /** The first frame was drawn (the start's picture: the sky and the ground). */
  load: Event;
  /** The full meadow is in: its programs built, its blades grown in. */
  meadowready: Event;
  /** The meadow cannot be shown (no WebGL2, the module failed to load, a shader failed). */
  error: CustomEvent<{ message: string }>;
  /** A new land or grass map is in use. */
  landload: CustomEvent<GrassMeadowLand>;
  /** A heightmap or grass map could not be used (the land stays as it was). */
  landerror: CustomEvent<{ message: string }>;
}

export declare const SETTINGS: Readonly<Record<keyof GrassMeadowSettings, readonly [string, string, string]>>;
export declare const VIEW_ATTRIBUTES: readonly string[];

export declare class GrassMeadowElement extends HTMLElement {
${settingProps}
  /** none (default), look (drag to turn) or walk (drag, and W A S D / arrows / Shift while focused). */
  controls: 'none' | 'look' | 'walk';
  /** lazy (default: starts within a screen of the viewport) or eager. */
  loading: 'lazy' | 'eager';
  /** The label screen readers read. */
  alt: string;
  /** Degrees a second of slow automatic turn (0: none). */
  autoTurn: number;
  /** True once the first frame was drawn (the start's picture). */
  readonly loaded: boolean;
  /** True once the full meadow is in (its blades grown in). */
  readonly meadowReady: boolean;
  /** With the start-log attribute set before the start: the start's frames (else []). */
  startLog(): Array<{ frame: number; ms: number; kind: 'start' | 'growing' | 'meadow'; grow: number;
    top: [number, number, number]; bottom: [number, number, number]; black: number }>;

  /** The current settings (before the meadow starts: the attributes given). */
  settings(): Partial<GrassMeadowSettings>;
  /** The defaults, once the meadow has started (null before). */
  defaults(): GrassMeadowSettings | null;
  /** Applies settings by their camelCase names, as the attributes do; returns the settings after. */
  set(settings: Partial<GrassMeadowSettings>): Partial<GrassMeadowSettings>;
  /** Gets, or sets and returns, the camera (null before the meadow has started). */
  camera(pose?: Partial<GrassMeadowCamera>): GrassMeadowCamera | null;
  stats(): GrassMeadowStats;
  /** Resolves with the frame count after n more frames (drawn only while on screen). */
  frames(n?: number): Promise<number>;
  /** The milliseconds between the frames drawn since the last call (the last 600 at most). */
  frameTimes(): number[];
  /** Holds the animation clock at t seconds, or lets it run on (null); returns the clock. */
  freeze(t: number | null): number;
  /** The ground's height in metres at a world point (NaN before the meadow has started). */
  heightAt(x: number, z: number): number;
  /** The next frame's picture; with coverage the G-buffer's albedo (alpha 0 where the sky shows). */
  capture(options?: { coverage?: boolean }): Promise<GrassMeadowCapture>;
  /** A PNG of the next frame. */
  screenshot(): Promise<Blob>;
  /** The WebAssembly heap: its size and the bytes in use (null before the meadow has started). */
  memory(): { heapBytes: number; usedBytes: number } | null;
  /** The land in use (null before the meadow has started). */
  land(): GrassMeadowLand | null;
  /** Heights in metres (row 0 the north): resolves with land() once in use. */
  setHeightmap(heights: Float32Array, width: number, height: number): Promise<GrassMeadowLand>;
  /** Densities 0..1 (row 0 the north): the grass map. */
  setGrassMap(density: Float32Array, width: number, height: number): Promise<boolean>;
  /** No grass inside the shape from the next frame: its id, or 0 (with a warning). */
  addClearing(shape: GrassMeadowClearing): number;
  removeClearing(id: number): boolean;
  /** A soft brush into the grass map towards density (0 bare .. 1 full). */
  paintGrass(x: number, z: number, radius: number, density: number): void;
  /** The grass at a world point (null before the meadow has started). */
  grassAt(x: number, z: number): GrassMeadowGrass | null;
  /** The grass map as a PNG (null without one). */
  grassMapPng(): Blob | null;
  /** The world point the last frame drew at a point of the element (CSS pixels), null on the sky. */
  pick(x: number, y: number): GrassMeadowPick | null;

  addEventListener<K extends keyof GrassMeadowEventMap>(type: K,
    listener: (this: GrassMeadowElement, ev: GrassMeadowEventMap[K]) => unknown, options?: boolean | AddEventListenerOptions): void;
  addEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | AddEventListenerOptions): void;
  removeEventListener<K extends keyof GrassMeadowEventMap>(type: K,
    listener: (this: GrassMeadowElement, ev: GrassMeadowEventMap[K]) => unknown, options?: boolean | EventListenerOptions): void;
  removeEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | EventListenerOptions): void;
}

declare global {
  interface HTMLElementTagNameMap {
    'grass-meadow': GrassMeadowElement;
  }
}
`;
fs.writeFileSync(path.join(stage, 'grass-meadow.d.ts'), dts);

// grass-meadow/webgl: the meadow on a WebGL2 context of the caller's (web/grass-webgl.js).
fs.writeFileSync(path.join(stage, 'grass-webgl.d.ts'), `// grass-meadow/webgl ${version}: the meadow on a WebGL2 context of yours.
import type { GrassMeadowSettings, GrassMeadowLand, GrassMeadowClearing, GrassMeadowGrass } from './grass-meadow.js';

/** One frame's view: world to eye (rigid) and a perspective projection, column-major. */
export interface MeadowView {
  view: Float64Array | Float32Array | number[];
  projection: Float32Array | Float64Array | number[];
  /** Where it draws: a framebuffer of yours, or null (the default) for the canvas's. */
  framebuffer?: WebGLFramebuffer | null;
  width: number;
  height: number;
  /** Your clock in seconds: the wind, the clouds, the day. */
  time?: number;
  /** Also write the meadow's depth (the default), so your draws after it are depth-tested against it. */
  depth?: boolean;
}

/** The land's calls, the element's names, on every door. */
export interface MeadowLandCalls {
  heightAt(x: number, z: number): number;
  grassAt(x: number, z: number): GrassMeadowGrass | null;
  /** Resolves with land() once the heightmap and grass map set() asked for are in. */
  loaded(): Promise<GrassMeadowLand | null>;
  land(): GrassMeadowLand | null;
  setHeightmap(heights: Float32Array, width: number, height: number): Promise<GrassMeadowLand>;
  setGrassMap(density: Float32Array, width: number, height: number): Promise<boolean>;
  addClearing(shape: GrassMeadowClearing): number;
  removeClearing(id: number): boolean;
  paintGrass(x: number, z: number, radius: number, density: number): void;
}

export interface WebGLMeadow extends MeadowLandCalls {
  readonly gl: WebGL2RenderingContext;
  /** Draws one frame; false (with a warning for a bad argument) when it drew nothing. */
  render(frame: MeadowView): boolean;
  set(settings: Partial<GrassMeadowSettings>): GrassMeadowSettings;
  settings(): GrassMeadowSettings;
  /** A mesh of yours in the meadow: its id, or 0 with a warning. */
  addMesh(mesh: MeadowMesh): number;
  /** Its world matrix: 16 numbers, column-major. */
  setMeshTransform(id: number, matrix: Float64Array | Float32Array | number[]): void;
  setMeshVisible(id: number, visible: boolean): void;
  removeMesh(id: number): void;
  /** What bends the grass from the next render() on (replaces the last list). */
  setTramplers(tramplers: MeadowTrampler[]): void;
  contextLost(): void;
  contextRestored(): boolean;
  /** Frees every GL object the meadow made, and nothing of yours. */
  dispose(): void;
}

/** A mesh for addMesh: positions and normals 3 floats a vertex; no indices: every three vertices a triangle. */
export interface MeadowMesh {
  positions: Float32Array;
  normals: Float32Array;
  indices?: Uint32Array | Uint16Array | number[] | null;
  /** sRGB, 0..1 */
  albedo?: [number, number, number];
  roughness?: number;
  /** No grass under it (true). */
  clearsGrass?: boolean;
  /** The meadow draws it (true); false: only its shadow and footprint, you draw it. */
  drawn?: boolean;
}

/** Something that bends the grass: world metres; the same id each frame for the same thing. */
export interface MeadowTrampler {
  id?: number;
  x: number;
  z: number;
  /** metres (0.6) */
  radius?: number;
}

/** Creates a meadow drawing through gl with the element's settings (camelCase names). */
export function createMeadow(gl: WebGL2RenderingContext, settings?: Partial<GrassMeadowSettings>): Promise<WebGLMeadow>;

/** The meadow's light now: linear, exposed colours; sky and ground over pi. */
export interface MeadowLighting {
  direction: [number, number, number];
  color: [number, number, number];
  sky: [number, number, number];
  ground: [number, number, number];
  exposure: number;
  ambientOcclusion: number;
  moon: boolean;
  /** The height fog near the camera: per metre (0: none), its light from all round, and the light's glow (times Henyey-Greenstein, g 0.55). */
  fogExtinction: number;
  fogColor: [number, number, number];
  fogGlow: [number, number, number];
}
export interface WebGLMeadow {
  lighting(): MeadowLighting;
}
`);

// grass-meadow/three: the meadow as a layer of a three.js scene (web/grass-three.js).
fs.writeFileSync(path.join(stage, 'grass-three.d.ts'), `// grass-meadow/three ${version}: the meadow as a layer of a three.js scene.
import type { WebGLRenderer, PerspectiveCamera, Object3D, DirectionalLight, HemisphereLight, Fog } from 'three';
import type { GrassMeadowSettings } from './grass-meadow.js';
import type { WebGLMeadow, MeadowLighting, MeadowLandCalls } from './grass-webgl.js';

/** The land's calls, as on the element and grass-meadow/webgl. */
export interface MeadowLayer extends MeadowLandCalls {}

export declare class MeadowLayer {
  /** On the renderer's own WebGL2 context; rejects a logarithmic or reversed depth buffer. */
  static create(renderer: WebGLRenderer, settings?: Partial<GrassMeadowSettings>): Promise<MeadowLayer>;
  readonly renderer: WebGLRenderer;
  readonly meadow: WebGLMeadow | null;
  /** The sky, the hills and the grass into the renderer's current target, with depth. */
  render(camera: PerspectiveCamera, time?: number): boolean;
  /** The meadow's sun and sky as lights of the scene, its fog as scene.fog, and its tone curve on the renderer. */
  applyLighting(scene: Object3D): { sun: DirectionalLight; sky: HemisphereLight; fog: Fog } | null;
  lighting(): MeadowLighting | null;
  /** Its meshes cast shadows on the grass and clear their footprints; three draws them. */
  addObject(object: Object3D): number[];
  removeObject(object: Object3D): void;
  /** It bends the grass where it goes (radius: metres, by default from its size). */
  addTrampler(object: Object3D, radius?: number): void;
  removeTrampler(object: Object3D): void;
  set(settings: Partial<GrassMeadowSettings>): GrassMeadowSettings | null;
  settings(): GrassMeadowSettings | null;
  contextLost(): void;
  contextRestored(): boolean;
  dispose(): void;
}
`);

fs.writeFileSync(path.join(stage, 'README.md'), `# grass-meadow ${version}

A real-time meadow of wind-blown grass on endless hills, as a web component: WebAssembly and WebGL2,
no dependencies.

\`\`\`html
<script type="module">import 'grass-meadow';</script>
<grass-meadow time-of-day="18" blade-count="300000" alt="A meadow at dusk"></grass-meadow>
\`\`\`

Import it by name through a bundler or an import map; it loads \`grass.js\` and \`grass.wasm\` from next
to itself (\`new URL(..., import.meta.url)\`), so serve the package's folder as it is. Every setting is
an attribute in kebab-case and a property in camelCase; \`grass-meadow.d.ts\` declares them all, with
the element's methods and its \`load\` and \`error\` events.

On a WebGL2 context of your own, \`import { createMeadow } from 'grass-meadow/webgl'\`:
\`const m = await createMeadow(gl, settings)\`, then each frame
\`m.render({ view, projection, framebuffer, width, height, time })\` before your own draws, which are
depth-tested against the meadow.

In a three.js scene, \`import { MeadowLayer } from 'grass-meadow/three'\` (three is its peer):
\`const meadow = await MeadowLayer.create(renderer, settings)\`, \`meadow.applyLighting(scene)\`, then
each frame \`meadow.render(camera, seconds)\` before \`renderer.render(scene, camera)\`. With a bundler,
copy \`grass.wasm\` beside the bundle.
`);

fs.mkdirSync(outDir, { recursive: true });
const tgz = path.join(outDir, `grass-meadow-${version}.tgz`);
fs.rmSync(tgz, { force: true });
const packed = execFileSync('npm', ['pack', '--silent', '--pack-destination', outDir], { cwd: stage, encoding: 'utf8' }).trim().split('\n').pop();
if (path.join(outDir, packed) !== tgz) fail(`npm pack wrote ${packed}, expected ${path.basename(tgz)}`);
console.log(`[package] ${path.relative(process.cwd(), tgz)} (${(fs.statSync(tgz).size / 1024).toFixed(0)} KiB)`);
