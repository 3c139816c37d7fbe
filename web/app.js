// The page's glue: checks for WebGL2, starts the WebAssembly module with the URL's settings,
// shows loading and error states, and exposes window.grass, the automation interface used by the
// tests and the benchmark:
//   ready            Promise, resolved after the first frame was drawn
//   settings()       current settings (object)          defaults()   the fixed defaults
//   set(partial)     apply settings, returns the applied (clamped) settings
//   reset()          restore the defaults
//   camera(pose?)    get, or set {x, y, z, yaw, pitch} (metres, degrees; y follows the ground)
//   freeze(t|null)   fix the animation clock at t seconds, or let it run
//   frames(n)        Promise resolved after n more frames
//   stats()          {frame, frameMs, instancesDrawn, verticesDrawn, drawCalls, renderer, ...}
//   heightAt(x, z)   terrain height in metres
//   capture({ui})    Promise of {width, height, data: Uint8Array RGBA, rows top first}
'use strict';

(function () {
  const statusBox = document.getElementById('status');
  const statusText = document.getElementById('status-text');
  const canvas = document.getElementById('canvas');

  function showStatus(text, isError) {
    statusText.textContent = text;
    statusBox.classList.toggle('error', !!isError);
    statusBox.hidden = false;
  }
  function hideStatus() { statusBox.hidden = true; }

  // Parameters that are not settings: they steer the page itself.
  const PAGE_PARAMS = new Set(['camera', 'time', 'probe', 'benchmark', 'cameraPath']);

  function moduleArguments(search) {
    const params = new URLSearchParams(search);
    const args = [];
    const settings = [];
    for (const [name, value] of params) {
      if (name === 'camera') args.push('--camera', value);
      else if (name === 'time') args.push('--time', value);
      else if (name === 'benchmark' && value === 'true') args.push('--benchmark');
      else if (name === 'cameraPath' && value === 'bench') args.push('--camera-path');
      else if (!PAGE_PARAMS.has(name)) settings.push(encodeURIComponent(name) + '=' + encodeURIComponent(value));
    }
    if (settings.length) args.push('--query', settings.join('&'));
    return args;
  }

  let resolveReady, rejectReady;
  const ready = new Promise((res, rej) => { resolveReady = res; rejectReady = rej; });
  ready.catch(() => {});  // failures are shown in the page; callers that await still see them
  const frameWaiters = [];
  let frameCount = 0;
  let mod = null;

  const grass = {
    ready,
    settings() { return JSON.parse(call('grass_settings')); },
    defaults() { return JSON.parse(call('grass_defaults')); },
    set(partial) {
      if (partial === null || typeof partial !== 'object' || Array.isArray(partial)) {
        console.warn('grass.set: expected an object of settings, got ' + typeof partial);
        return grass.settings();
      }
      const lines = Object.entries(partial).map(([k, v]) =>
        String(k).replace(/[\r\n=]/g, ' ') + '=' + String(v).replace(/[\r\n]/g, ' '));
      return JSON.parse(call('grass_set', ['string'], [lines.join('\n')]));
    },
    reset() { return JSON.parse(call('grass_reset')); },
    camera(pose) {
      if (pose === undefined) return JSON.parse(call('grass_camera_get'));
      const cur = JSON.parse(call('grass_camera_get'));
      const p = Object.assign({}, cur, pose || {});
      const num = (v, d) => (typeof v === 'number' ? v : Number(v));
      return JSON.parse(call('grass_camera_set', ['number', 'number', 'number', 'number', 'number'],
        [num(p.x), num(p.y), num(p.z), num(p.yaw), num(p.pitch)]));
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
      const withUi = !!(options && options.ui);
      mod.ccall('grass_request_capture', null, ['number'], [withUi ? 1 : 0]);
      await grass.frames(1);
      const ptr = mod.ccall('grass_capture_ptr', 'number', [], []);
      const width = mod.ccall('grass_capture_width', 'number', [], []);
      const height = mod.ccall('grass_capture_height', 'number', [], []);
      if (!ptr) throw new Error('grass.capture: no frame was captured');
      return { width, height, data: mod.HEAPU8.slice(ptr, ptr + width * height * 4) };
    },
  };
  window.grass = grass;

  function call(name, types, args) {
    if (!mod) throw new Error('grass: the module is not loaded yet (await grass.ready)');
    return mod.ccall(name, 'string', types || [], args || []);
  }

  function fail(message) {
    showStatus(message, true);
    rejectReady(new Error(message));
  }

  // WebGL2 first: a clear message instead of a blank canvas.
  const probe = document.createElement('canvas').getContext('webgl2');
  if (!probe) {
    fail('This browser cannot run the meadow: it has no WebGL2. Try a current Firefox, Chrome, Edge or Safari, ' +
         'and check that hardware acceleration is enabled.');
    return;
  }
  if (typeof createGrassModule !== 'function') {
    fail('The renderer (grass.js) did not load. If you host this page, check that grass.js and grass.wasm are next to index.html.');
    return;
  }

  showStatus('Loading the meadow\u2026');
  const config = {
    canvas,
    arguments: moduleArguments(window.location.search),
    print: (text) => console.log(text),
    printErr: (text) => console.warn(text),
    onFrame(n) {
      frameCount = n;
      if (n === 1) {
        hideStatus();
        resolveReady(grass);
      }
      for (let i = frameWaiters.length - 1; i >= 0; --i) {
        if (frameWaiters[i].target <= n) {
          frameWaiters[i].resolve(n);
          frameWaiters.splice(i, 1);
        }
      }
    },
    onFatal(message) { fail(message); },
    // The module object is this config object, extended; it is usable once the runtime is up,
    // which is before the first frame.
    onRuntimeInitialized() { mod = config; },
  };
  createGrassModule(config).catch((err) => fail('The renderer failed to start: ' + err));

  canvas.addEventListener('webglcontextlost', (e) => e.preventDefault());
})();
