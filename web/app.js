// The page's start-up: checks for WebGL2, starts the WebAssembly module with the stored and the
// URL's settings, follows its stages, context loss and failures, and exposes window.grass, the
// automation interface used by the tests and the bench. The rest of the page is one module per
// concern, loaded as ES modules (no build step):
//   grass-module.js  the WebAssembly module (grass.js, grass.wasm), shared with <grass-meadow>
//   storage.js   the stored settings and the URL's          probe.js    the start-up probe
//   overlays.js  status, notices, controls card, toolbar   input.js    pointers, touch stick, the page as an app
// window.grass:
//   ready            Promise, resolved after the first frame was drawn (the start's picture: the
//                    sky and the ground, while the meadow's programs compile)
//   meadowReady      Promise, resolved once the full meadow is in (its blades grown in); a
//                    'meadowready' event on window says the same
//   probed           Promise of the start-up probe's result {ran, reason, quality, medianMs, bladeCount,
//                    tried: [{quality, medianMs}]}
//   qualityLevels()  the quality levels, cheapest first (scene/Quality.h)
//   settings()       current settings (object)          defaults()   the fixed defaults
//   set(partial)     apply settings, returns the applied (clamped) settings
//   reset()          restore the defaults
//   camera(pose?)    get, or set {x, y, z, yaw, pitch} (metres, degrees; y follows the ground)
//   freeze(t|null)   fix the animation clock at t seconds, or let it run
//   frames(n)        Promise resolved after n more frames
//   stats()          {frame, frameMs, instancesDrawn, verticesDrawn, drawCalls, renderer, ...}
//   frameTimes()     milliseconds between frame starts since the last call
//   heightAt(x, z)   terrain height in metres
//   capture({ui})    Promise of {width, height, data: Uint8Array RGBA, rows top first}, from the
//                    first frame of the full meadow (or with {start: true} the next frame drawn)
//   capture({coverage: true})  ... of the G-buffer's albedo at the scene resolution: alpha 255 on
//                    geometry, 0 where the sky shows through (holes in the terrain)
//   link()           a URL with every changed setting and the camera
//   screenshot()     Promise of a PNG Blob of the scene without the panel
//   glErrors()       GL errors raised since the last call (names)
//   memory()         {heapBytes, usedBytes} of the WebAssembly heap
//   timing()         {runtimeMs, firstFrameMs, meadowMs, stages}: milliseconds from navigation to
//                    the module's runtime being up, to the first frame drawn, to the full meadow,
//                    and to the start of each start-up stage the status names (download, compile,
//                    prepare, shaders)
//   startLog()       with the URL's startLog=1: the start's frames (grass::Meadow::startLogJson:
//                    kind, ms, grow, top and bottom thirds' mean RGB, black share), else []
//   uiLayout()       {windows: [{name, x, y, w, h}], folded, items: [{label, x, y, w, h}]}: the
//                    panel's windows and some of its controls as drawn last frame, CSS pixels
//   input()          {touch, gamepad}: whether the interface is sized for fingers, a gamepad is seen
import { loadStored, moduleArguments, mapSources, createStore, isPlainObject } from './storage.js';
import { runProbe, PROBE_SETTINGS } from './probe.js';
import * as overlays from './overlays.js';
import { initInput, isTouchDevice } from './input.js';
import { createGrassInstance } from './grass-module.js';

const canvas = document.getElementById('canvas');
const { showStatus, hideStatus, showNotice } = overlays;

let resolveReady, rejectReady, resolveProbed;
const ready = new Promise((res, rej) => { resolveReady = res; rejectReady = rej; });
ready.catch(() => {});  // failures are shown in the page; callers that await still see them
const probed = new Promise((res) => { resolveProbed = res; });
let resolveMeadow;
const meadowReady = new Promise((res) => { resolveMeadow = res; });
let meadowMs = null;    // the full meadow in
const frameWaiters = [];
let frameCount = 0;
let firstFrameMs = null;
let runtimeMs = null;   // the module compiled and its runtime up
let mod = null;
let failed = false;
const stages = {};      // stage name -> milliseconds from navigation to its start
const inputState = { touch: isTouchDevice(), gamepad: false };

// Until the first frame the status says what the page is doing. A stage's text shows only while
// nothing failed (a failure's message stays).
const STAGE_TEXT = {
  download: 'Downloading the renderer\u2026',
  compile: 'Compiling the renderer\u2026',
  prepare: 'Preparing the meadow\u2026',
  shaders: 'Preparing shaders\u2026',
};
function stage(name, detail) {
  if (!(name in stages)) stages[name] = performance.now();
  if (!failed && firstFrameMs === null && STAGE_TEXT[name])
    showStatus(STAGE_TEXT[name].replace('\u2026', detail ? ' ' + detail + '\u2026' : '\u2026'));
}

function call(name, types, args) {
  if (!mod) throw new Error('grass: the module is not loaded yet (await grass.ready)');
  return mod.ccall(name, 'string', types || [], args || []);
}
// The input entries return nothing or a number.
function callNumber(name, types, args) { return mod.ccall(name, 'number', types || [], args || []); }

// Settings whose value differs from the defaults, as strings (URL and storage form).
function changedSettings() {
  const cur = grass.settings();
  const def = grass.defaults();
  const out = {};
  for (const [name, value] of Object.entries(cur))
    if (JSON.stringify(value) !== JSON.stringify(def[name])) out[name] = String(value);
  return out;
}

const round = (v, d) => Number(Number(v).toFixed(d));

const grass = {
  ready,
  meadowReady,
  probed,
  settings() { return JSON.parse(call('grass_settings')); },
  defaults() { return JSON.parse(call('grass_defaults')); },
  set(partial) {
    if (!isPlainObject(partial)) {
      console.warn('grass.set: expected an object of settings, got ' + (partial === null ? 'null' : typeof partial));
      return grass.settings();
    }
    // The maps are fetched by the page (loadMap), not read by the module ('' goes back to none).
    const fetched = (k, v) => (k === 'heightmap' || k === 'grassMap') && String(v).trim() !== '';
    for (const [k, v] of Object.entries(partial)) if (fetched(k, v)) loadMap(k === 'heightmap' ? 0 : 1, String(v).trim()).catch(() => {});
    const lines = Object.entries(partial).filter(([k, v]) => !fetched(k, v)).map(([k, v]) =>
      String(k).replace(/[\r\n=]/g, ' ') + '=' + String(v).replace(/[\r\n]/g, ' '));
    return JSON.parse(call('grass_set', ['string'], [lines.join('\n')]));
  },
  reset() { return JSON.parse(call('grass_reset')); },
  camera(pose) {
    if (pose === undefined) return JSON.parse(call('grass_camera_get'));
    const cur = JSON.parse(call('grass_camera_get'));
    const p = Object.assign({}, cur, isPlainObject(pose) ? pose : {});
    return JSON.parse(call('grass_camera_set', ['number', 'number', 'number', 'number', 'number'],
      [Number(p.x), Number(p.y), Number(p.z), Number(p.yaw), Number(p.pitch)]));
  },
  freeze(t) {
    if (t === null || t === undefined) mod.ccall('grass_freeze', null, ['number', 'number'], [0, 0]);
    else mod.ccall('grass_freeze', null, ['number', 'number'], [1, Number(t)]);
  },
  frames(n) {
    const target = frameCount + Math.max(1, Math.floor(Number(n) || 1));
    return new Promise((resolve) => frameWaiters.push({ target, resolve }));
  },
  stats() { return JSON.parse(call('grass_stats')); },
  // Milliseconds between frame starts since the last call (each frame waits until drawn when the
  // page was opened with benchmark=true).
  frameTimes() { return JSON.parse(call('grass_frame_times')); },
  heightAt(x, z) { return mod.ccall('grass_height_at', 'number', ['number', 'number'], [x, z]); },
  async capture(options) {
    const mode = (options && options.coverage ? 2 : options && options.ui ? 1 : 0) + (options && options.start ? 4 : 0);
    mod.ccall('grass_request_capture', null, ['number'], [mode]);
    // Taken from the first frame of the full meadow (the start's picture comes before it), or with
    // `start` from the next frame drawn.
    let ptr = 0;
    for (let i = 0; i < 1200 && !ptr; ++i) {
      await grass.frames(1);
      ptr = mod.ccall('grass_capture_ptr', 'number', [], []);
    }
    const width = mod.ccall('grass_capture_width', 'number', [], []);
    const height = mod.ccall('grass_capture_height', 'number', [], []);
    if (!ptr) throw new Error('grass.capture: no frame was captured');
    return { width, height, data: mod.HEAPU8.slice(ptr, ptr + width * height * 4) };
  },
  link() {
    const params = new URLSearchParams();
    for (const [name, value] of Object.entries(changedSettings())) params.set(name, value);
    const c = grass.camera();
    params.set('camera', [round(c.x, 2), round(c.y, 2), round(c.z, 2), round(c.yaw, 1), round(c.pitch, 1)].join(','));
    return window.location.origin + window.location.pathname + '?' + params.toString();
  },
  async screenshot() {
    const shot = await grass.capture({ ui: false });
    const c = document.createElement('canvas');
    c.width = shot.width;
    c.height = shot.height;
    const ctx2d = c.getContext('2d');
    ctx2d.putImageData(new ImageData(new Uint8ClampedArray(shot.data.buffer), shot.width, shot.height), 0, 0);
    return new Promise((resolve, reject) =>
      c.toBlob((b) => (b ? resolve(b) : reject(new Error('grass.screenshot: PNG encoding failed'))), 'image/png'));
  },
  // The land: what is in use, and a heightmap or grass map PNG from a URL (as heightmap= and
  // grassMap= in the page's URL) or a File (a PNG dropped onto the page). Resolves with land();
  // rejects with why the map could not be used (the land stays as it was).
  land() { return JSON.parse(call('grass_land')); },
  loadHeightmap(source) { return loadMap(0, source); },
  loadGrassMap(source) { return loadMap(1, source); },
  grassAt(x, z) {
    const g = (w) => mod.ccall('grass_grass_at', 'number', ['number', 'number', 'number'], [Number(x), Number(z), w]);
    return { density: g(0), height: g(1), trampled: g(2) };
  },
  // Clearings and painting, as <grass-meadow>'s (docs/EMBEDDING.md "Where the grass grows").
  addClearing(shape) {
    const kinds = { circle: 0, rect: 1, path: 2 };
    if (!isPlainObject(shape) || !(shape.shape in kinds)) {
      console.warn("grass.addClearing: expected an object whose shape is 'circle', 'rect' or 'path'");
      return 0;
    }
    const n = (v, d) => (v === undefined ? d : Number(v));
    const pts = shape.shape === 'path' && Array.isArray(shape.points) ? shape.points : [];
    const flat = new Float64Array(Math.max(pts.length, 1) * 2);
    pts.forEach((p, i) => { flat[i * 2] = Array.isArray(p) ? Number(p[0]) : NaN; flat[i * 2 + 1] = Array.isArray(p) ? Number(p[1]) : NaN; });
    const ptr = callNumber('grass_malloc', ['number'], [flat.byteLength]);
    mod.HEAPF64.set(flat, ptr >> 3);
    const id = callNumber('grass_add_clearing', Array(11).fill('number'), [kinds[shape.shape], n(shape.x, 0), n(shape.z, 0),
      n(shape.radius, NaN), n(shape.width, shape.shape === 'path' ? 1 : NaN), n(shape.depth, NaN), n(shape.angle, 0),
      n(shape.width, 1), n(shape.margin, 0.15), ptr, pts.length]);
    callNumber('grass_free', ['number'], [ptr]);
    if (!id) console.warn(`grass.addClearing: ${call('grass_clearing_error')}; nothing was cleared`);
    return id;
  },
  removeClearing(id) { return callNumber('grass_remove_clearing', ['number'], [Number(id)]) === 1; },
  paintGrass(x, z, radius, density) {
    mod.ccall('grass_paint_grass', null, ['number', 'number', 'number', 'number'], [x, z, radius, density].map(Number));
  },
  grassMapPng() {
    const size = callNumber('grass_grass_map_png');
    if (!size) return null;
    const ptr = callNumber('grass_grass_map_png_ptr');
    return new Blob([mod.HEAPU8.slice(ptr, ptr + size)], { type: 'image/png' });
  },
  qualityLevels() { return JSON.parse(call('grass_quality_levels')); },
  glErrors() { return JSON.parse(call('grass_gl_errors')); },
  memory() { return JSON.parse(call('grass_memory')); },
  timing() { return { runtimeMs, firstFrameMs, meadowMs, stages: { ...stages } }; },
  startLog() { return JSON.parse(call('grass_start_log')); },
  uiLayout() { return JSON.parse(call('grass_ui_layout')); },
  input() { return { ...inputState }; },
};
window.grass = grass;

// A heightmap (kind 0) or grass map (1) from a URL or a File, handed to the module as bytes.
async function loadMap(kind, source) {
  const what = kind === 0 ? 'heightmap' : 'grassMap';
  const name = typeof source === 'string' ? source : '';
  const label = `grass: ${what} '${typeof source === 'string' ? source : source && source.name}'`;
  let bytes;
  try {
    if (typeof source === 'string') {
      const r = await fetch(new URL(source, document.baseURI), { mode: 'cors', credentials: 'same-origin' });
      if (!r.ok) throw new Error(`the server answered ${r.status}${r.statusText ? ' ' + r.statusText : ''}`);
      bytes = new Uint8Array(await r.arrayBuffer());
    } else if (source && typeof source.arrayBuffer === 'function') {
      bytes = new Uint8Array(await source.arrayBuffer());
    } else {
      throw new Error('expected a URL or a File');
    }
  } catch (e) {
    const message = `${label}: could not be read: ${e.message}; the land stays as it was`;
    console.warn(message);
    throw new Error(message);
  }
  await ready;
  const ptr = callNumber('grass_malloc', ['number'], [Math.max(bytes.length, 1)]);
  mod.HEAPU8.set(bytes, ptr);
  // A dropped file has no name the page could fetch again: it is not kept as the setting.
  const text = call('grass_set_map_png', ['number', 'number', 'number', 'string'], [kind, ptr, bytes.length, name]);
  callNumber('grass_free', ['number'], [ptr]);
  const lines = text ? text.split('\n') : [];
  for (const line of lines) if (line.startsWith('warning: ')) console.warn(`${label}: ${line.slice(9)}`);
  if (lines.length && lines[0].startsWith('error: ')) {
    const message = `${label}: ${lines[0].slice(7)}`;
    console.warn(message);
    throw new Error(message);
  }
  return grass.land();
}

function fail(message) {
  failed = true;
  showStatus(message, 'error');
  overlays.failOverlays();
  rejectReady(new Error(message));
  resolveProbed({ ran: false, reason: 'failed' });
}

// --- start-up --------------------------------------------------------------------------------------

function start() {
  // WebGL2 first: a clear message instead of a blank canvas.
  const webgl2 = document.createElement('canvas').getContext('webgl2');
  if (!webgl2) {
    fail('This browser cannot draw the meadow: it has no WebGL2. Try a current Firefox, Chrome, Edge or Safari, ' +
         'and check that hardware acceleration is enabled in its settings.');
    return;
  }

  const params = new URLSearchParams(window.location.search);
  const stored = loadStored();
  const benchmark = params.get('benchmark') === 'true';
  const automation = params.get('probe') === 'false' || benchmark;
  let probeReason = null;
  if (automation) probeReason = 'automation';
  else if (params.has('bladeCount') || params.has('quality')) probeReason = 'url';
  else if ('bladeCount' in stored || 'quality' in stored) probeReason = 'stored';
  const fakeFrameMs = Number(params.get('probeFrameMs'));
  const probeFake = params.has('probeFrameMs') && Number.isFinite(fakeFrameMs) && fakeFrameMs > 0 ? fakeFrameMs : null;
  let probedSettings = null;  // what the probe set ({name: value}): not stored as the visitor's choice
  let lastError = null;

  const store = createStore({
    changed: changedSettings,
    probed: () => probedSettings,
    probeSettings: PROBE_SETTINGS,
    enabled: () => !!mod && !benchmark,
  });
  const persist = () => store.save();

  function checkError() {
    const err = grass.stats().error;
    if (err !== lastError) {
      lastError = err;
      if (err) showNotice(err, { sticky: true, error: true });
      else overlays.clearStickyNotice();
    }
  }

  function probe() {
    if (probeReason) return Promise.resolve({ ran: false, reason: probeReason });
    return runProbe({
      grass, call, frameCount: () => frameCount, fakeMs: probeFake,
      onSet() {
        const now = changedSettings();
        probedSettings = {};
        for (const name of PROBE_SETTINGS) if (name in now) probedSettings[name] = now[name];
      },
    });
  }

  const args = moduleArguments(params, stored);
  if (inputState.touch) args.push('--touch');
  overlays.updateCard({ touch: inputState.touch });

  stage('download');
  const config = {
    canvas,
    arguments: args,
    print: (text) => console.log(text),
    printErr: (text) => console.warn(text),
    onFrame(n) {
      frameCount = n;
      if (n === 1) {
        firstFrameMs = performance.now();
        hideStatus();
        overlays.updateCard({ shown: true, walking: !!document.pointerLockElement });
        overlays.showToolbar(true);
        resolveReady(grass);
      }
      if (n % 30 === 0) checkError();
      for (let i = frameWaiters.length - 1; i >= 0; --i) {
        if (frameWaiters[i].target <= n) {
          frameWaiters[i].resolve(n);
          frameWaiters.splice(i, 1);
        }
      }
    },
    // The full meadow is in: the probe (it measures the meadow's frames) starts now.
    onMeadowReady() {
      if (meadowMs !== null) return;
      meadowMs = performance.now();
      resolveMeadow(grass);
      window.dispatchEvent(new Event('meadowready'));
      probe().then(resolveProbed, (e) => resolveProbed({ ran: false, reason: String(e) })).then(persist);
    },
    // A setting changed in this frame (the panel, grass.set, a reset): stored now.
    onSettingsChanged: persist,
    onPointerLock(locked) {
      overlays.updateCard({ walking: !!locked });
      canvas.classList.toggle('locked', !!locked);
    },
    // The panel's "Download grass map": the module's PNG bytes saved as a file, in the page.
    onDownload(name, ptr, size) {
      const type = /\.png$/i.test(name) ? 'image/png' : 'application/octet-stream';
      overlays.downloadBlob(new Blob([config.HEAPU8.slice(ptr, ptr + size)], { type }), name);
    },
    // The panel opened or folded: on a phone held upright the toolbar gives way to it.
    onPanel(folded) { document.body.classList.toggle('panel-open', !folded); },
    onGamepad(connected) {
      inputState.gamepad = !!connected;
      overlays.updateCard({ gamepad: !!connected });
      if (connected) showNotice('Gamepad connected: the left stick walks, the right stick looks, LB or RB runs.');
    },
    onContext(state, message) {
      if (state === 0) {
        showStatus('The graphics context was lost. Restoring the meadow\u2026');
        overlays.setRestoring(true);
      } else if (state === 1) {
        hideStatus();
        overlays.setRestoring(false);
        showNotice('The meadow was restored.');
      } else {
        fail('The graphics context came back but the meadow could not be rebuilt: ' + message);
      }
    },
    onFatal(message) { fail(message); },
    onStage(name) { stage(name); },
    noInitialRun: true,  // main() runs from startMain(), after the page said it is preparing the meadow
    // The module object is this config object, extended; it is usable once main() has built the
    // App, which is before the first frame.
    onRuntimeInitialized() {
      runtimeMs = performance.now();
      stage('prepare');
      // main() builds the meadow in one go: first let the status be painted (the callback of the
      // next animation frame runs before that paint, a timeout set there after it). A hidden page
      // paints nothing and runs no animation frames: it starts after a short timeout instead.
      let started = false;
      const startMain = () => {
        if (started) return;
        started = true;
        mod = config;
        config.callMain(config.arguments);
      };
      requestAnimationFrame(() => setTimeout(startMain, 0));
      setTimeout(startMain, 100);
    },
  };
  // The same module, and the same start-up, as every <grass-meadow> (grass-module.js): downloaded
  // and compiled while the status counts the bytes, then main() runs the program with its panel.
  createGrassInstance(config, { onStage: stage }).catch((err) => {
    if (err.stage === 'script')
      fail('The renderer (grass.js) did not load. If you host this page, check that grass.js and grass.wasm are next to index.html.');
    else if (err.stage === 'wasm')
      fail('The renderer (grass.wasm) could not be loaded: ' + err.message + '. If you host this page, check that grass.wasm is next to index.html.');
    else fail('The renderer failed to start: ' + (err && err.message ? err.message : err));
  });

  // The maps the URL or the stored record name: fetched once the meadow is up (its hills stay
  // drawn meanwhile).
  const maps = mapSources(params, stored);
  ready.then(() => {
    if (maps.heightmap) loadMap(0, maps.heightmap).catch(() => {});
    if (maps.grassMap) loadMap(1, maps.grassMap).catch(() => {});
  }, () => {});
  // A PNG dropped onto the page is the heightmap (a local file: nothing leaves the machine).
  document.addEventListener('dragover', (e) => { if (e.dataTransfer && [...e.dataTransfer.types].includes('Files')) e.preventDefault(); });
  document.addEventListener('drop', (e) => {
    const file = e.dataTransfer && e.dataTransfer.files && e.dataTransfer.files[0];
    if (!file) return;
    e.preventDefault();
    loadMap(0, file).then((land) => showNotice(`Heightmap ${file.name}: ${land.width} x ${land.height} samples, ` +
      `${Math.round(land.mapMinHeight)} to ${Math.round(land.mapMaxHeight)} m.`), (err) => showNotice(err.message));
  });

  canvas.addEventListener('webglcontextlost', (e) => e.preventDefault());
  window.addEventListener('pagehide', persist);
  document.addEventListener('visibilitychange', () => { if (document.hidden) persist(); });

  const walk = () => {
    canvas.focus();
    if (canvas.requestPointerLock) canvas.requestPointerLock();
  };
  overlays.initOverlays({ link: () => grass.link(), screenshot: () => grass.screenshot(), onWalk: walk, ready: () => !!mod });
  initInput({
    canvas,
    call: callNumber,
    ready: () => !!mod && frameCount > 0,
    locked: () => !!document.pointerLockElement,
    onTouch() {
      if (inputState.touch) return;
      inputState.touch = true;
      callNumber('grass_set_touch', ['number'], [1]);
      overlays.updateCard({ touch: true });
    },
    onSceneTouch() { overlays.updateCard({ dismissed: true }); },
  });
}

start();
