// The page's glue: checks for WebGL2, starts the WebAssembly module with the stored and the URL's
// settings, shows loading, error and context-loss states, the controls overlay, the toolbar
// (copy link, screenshot), keeps settings in localStorage, picks the starting quality level with a
// short probe, and exposes window.grass, the automation interface used by the tests and the bench:
//   ready            Promise, resolved after the first frame was drawn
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
//   capture({ui})    Promise of {width, height, data: Uint8Array RGBA, rows top first}
//   capture({coverage: true})  ... of the G-buffer's albedo at the scene resolution: alpha 255 on
//                    geometry, 0 where the sky shows through (holes in the terrain)
//   link()           a URL with every changed setting and the camera
//   screenshot()     Promise of a PNG Blob of the scene without the panel
//   glErrors()       GL errors raised since the last call (names)
//   memory()         {heapBytes, usedBytes} of the WebAssembly heap
//   timing()         {runtimeMs, firstFrameMs, stages}: milliseconds from navigation to the
//                    module's runtime being up, to the first frame drawn, and to the start of each
//                    start-up stage the status names (download, compile, prepare, shaders)
'use strict';

(function () {
  const STORAGE_KEY = 'grass-renderer.settings';
  const STORAGE_VERSION = 1;
  // Settings that describe how the page is driven rather than the meadow: not stored.
  const NOT_STORED = new Set(['ui']);
  // Parameters that are not settings: they steer the page itself.
  // probeFrameMs=N (tests only): the probe reads every frame as taking N ms, whatever it took, to
  // stand in for a machine of that speed at every level.
  const PAGE_PARAMS = new Set(['camera', 'time', 'probe', 'probeFrameMs', 'benchmark', 'cameraPath', 'shaders']);
  // What the probe sets: the quality level's settings and renderScale=auto.
  const PROBE_SETTINGS = ['quality', 'renderScale', 'bladeCount', 'shadowMapSize', 'shadowCascades', 'antiAliasing',
    'contactShadows'];
  const MAX_PARAM_LENGTH = 2048;

  const $ = (id) => document.getElementById(id);
  const statusBox = $('status');
  const statusText = $('status-text');
  const canvas = $('canvas');
  const controls = $('controls');
  const toolbar = $('toolbar');
  const notice = $('notice');
  const linkBox = $('link-box');
  const linkField = $('link-field');

  function showStatus(text, kind) {
    statusText.textContent = text;
    statusBox.classList.toggle('error', kind === 'error');
    statusBox.hidden = false;
  }
  function hideStatus() { statusBox.hidden = true; }

  let noticeTimer = 0;
  let noticeSticky = false;
  // A short message at the bottom; `sticky` ones (errors) stay until replaced or cleared.
  function showNotice(text, { sticky = false, error = false } = {}) {
    clearTimeout(noticeTimer);
    notice.textContent = text;
    notice.classList.toggle('error', error);
    notice.hidden = !text;
    noticeSticky = sticky;
    if (!sticky && text) noticeTimer = setTimeout(() => { notice.hidden = true; }, 3500);
  }

  // --- settings from localStorage and the URL -----------------------------------------------------

  function isPlainObject(v) { return v !== null && typeof v === 'object' && !Array.isArray(v); }

  // The stored record {version, settings: {name: value}}; anything else is discarded with a warning.
  function loadStored() {
    let text = null;
    try { text = window.localStorage.getItem(STORAGE_KEY); } catch (e) { return {}; }  // storage disabled
    if (text === null) return {};
    let record = null;
    try { record = JSON.parse(text); } catch (e) { record = null; }
    const ok = isPlainObject(record) && record.version === STORAGE_VERSION && isPlainObject(record.settings);
    if (!ok) {
      console.warn('grass: discarded the stored settings: not a version ' + STORAGE_VERSION + ' settings record');
      try { window.localStorage.removeItem(STORAGE_KEY); } catch (e) { /* nothing to do */ }
      return {};
    }
    const out = {};
    for (const [name, value] of Object.entries(record.settings)) {
      if (NOT_STORED.has(name)) continue;
      // Numbers, booleans and strings only; the module's parser judges the rest (one warning each).
      out[name] = (value !== null && typeof value === 'object') ? JSON.stringify(value) : String(value);
    }
    return out;
  }

  function saveStored(changed) {
    try {
      window.localStorage.setItem(STORAGE_KEY, JSON.stringify({ version: STORAGE_VERSION, settings: changed }));
    } catch (e) { /* storage full or disabled: the page works without it */ }
  }

  const clip = (v) => (v.length > MAX_PARAM_LENGTH ? v.slice(0, MAX_PARAM_LENGTH) : v);

  function parseCamera(text) {
    const parts = String(text).split(',');
    if (parts.length !== 5 || parts.some((p) => p.trim() === '' || !Number.isFinite(Number(p)))) return null;
    return parts.map(Number);
  }

  // Module arguments: stored settings first, then the URL's, so the URL wins.
  function moduleArguments(params, stored) {
    const args = [];
    const pairs = [];
    for (const [name, value] of Object.entries(stored)) pairs.push([name, value]);
    for (const [name, value] of params) {
      if (name === 'camera') {
        const c = parseCamera(value);
        if (c) args.push('--camera', c.join(','));
        else console.warn("grass: ignored camera '" + clip(value).slice(0, 40) + "': expected x,y,z,yaw,pitch (five numbers)");
      } else if (name === 'time') {
        const t = Number(value);
        if (value.trim() !== '' && Number.isFinite(t)) args.push('--time', String(t));
        else console.warn("grass: ignored time '" + clip(value).slice(0, 40) + "': expected a number of seconds");
      } else if (name === 'benchmark') {
        if (value === 'true') args.push('--benchmark');
      } else if (name === 'shaders') {
        if (value === 'eager' || value === 'lazy') args.push('--shaders', value);
        else console.warn("grass: ignored shaders '" + clip(value).slice(0, 40) + "': expected lazy or eager");
      } else if (name === 'cameraPath') {
        if (value === 'bench') args.push('--camera-path');
        else if (value === 'walk') args.push('--walk-path');
      } else if (!PAGE_PARAMS.has(name)) {
        pairs.push([clip(name), clip(value)]);
      }
    }
    if (pairs.length)
      args.push('--query', pairs.map(([n, v]) => encodeURIComponent(n) + '=' + encodeURIComponent(v)).join('&'));
    return args;
  }

  // --- window.grass -------------------------------------------------------------------------------

  let resolveReady, rejectReady, resolveProbed;
  const ready = new Promise((res, rej) => { resolveReady = res; rejectReady = rej; });
  ready.catch(() => {});  // failures are shown in the page; callers that await still see them
  const probed = new Promise((res) => { resolveProbed = res; });
  const frameWaiters = [];
  let frameCount = 0;
  let firstFrameMs = null;
  let runtimeMs = null;   // the module compiled and its runtime up
  let mod = null;
  let failed = false;
  const stages = {};      // stage name -> milliseconds from navigation to its start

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
    probed,
    settings() { return JSON.parse(call('grass_settings')); },
    defaults() { return JSON.parse(call('grass_defaults')); },
    set(partial) {
      if (!isPlainObject(partial)) {
        console.warn('grass.set: expected an object of settings, got ' + (partial === null ? 'null' : typeof partial));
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
      const mode = options && options.coverage ? 2 : options && options.ui ? 1 : 0;
      mod.ccall('grass_request_capture', null, ['number'], [mode]);
      await grass.frames(1);
      const ptr = mod.ccall('grass_capture_ptr', 'number', [], []);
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
    qualityLevels() { return JSON.parse(call('grass_quality_levels')); },
    glErrors() { return JSON.parse(call('grass_gl_errors')); },
    memory() { return JSON.parse(call('grass_memory')); },
    timing() { return { runtimeMs, firstFrameMs, stages: { ...stages } }; },
  };
  window.grass = grass;

  function fail(message) {
    failed = true;
    showStatus(message, 'error');
    controls.hidden = true;
    toolbar.hidden = true;
    rejectReady(new Error(message));
    resolveProbed({ ran: false, reason: 'failed' });
  }

  // --- start-up --------------------------------------------------------------------------------------

  // WebGL2 first: a clear message instead of a blank canvas.
  const webgl2 = document.createElement('canvas').getContext('webgl2');
  if (!webgl2) {
    fail('This browser cannot draw the meadow: it has no WebGL2. Try a current Firefox, Chrome, Edge or Safari, ' +
         'and check that hardware acceleration is enabled in its settings.');
    return;
  }
  if (typeof createGrassModule !== 'function') {
    fail('The renderer (grass.js) did not load. If you host this page, check that grass.js and grass.wasm are next to index.html.');
    return;
  }

  const params = new URLSearchParams(window.location.search);
  const stored = loadStored();
  const automation = params.get('probe') === 'false' || params.get('benchmark') === 'true';
  let probeReason = null;
  if (automation) probeReason = 'automation';
  else if (params.has('bladeCount') || params.has('quality')) probeReason = 'url';
  else if ('bladeCount' in stored || 'quality' in stored) probeReason = 'stored';
  const fakeFrameMs = Number(params.get('probeFrameMs'));
  const probeFake = params.has('probeFrameMs') && Number.isFinite(fakeFrameMs) && fakeFrameMs > 0 ? fakeFrameMs : null;
  let probedSettings = null;  // what the probe chose ({name: value}): not stored as the visitor's choice
  let lastSaved = null;
  let lastError = null;

  function persist() {
    if (!mod || params.get('benchmark') === 'true') return;
    const changed = changedSettings();
    for (const name of NOT_STORED) delete changed[name];
    // While the probe's level stands, what it set is not the visitor's; once they pick another level
    // or change one of its settings, their mix is kept whole (renderScale=auto included).
    if (probedSettings && changed.quality === probedSettings.quality)
      for (const name of PROBE_SETTINGS) if (changed[name] === probedSettings[name]) delete changed[name];
    const text = JSON.stringify(changed);
    if (text !== lastSaved) {
      saveStored(changed);
      lastSaved = text;
    }
  }

  function checkError() {
    const err = grass.stats().error;
    if (err !== lastError) {
      lastError = err;
      if (err) showNotice(err, { sticky: true, error: true });
      else if (noticeSticky) showNotice('');
    }
  }

  // The median cost of the next frames, each drawn and waited for: about `count` frames, on a slow
  // machine at least 3, within `maxMs` at most (then at least `least`). Milliseconds, or null.
  async function measureFrames(count, maxMs, least, warm) {
    await grass.frames(warm);  // shaders compiled, buffers uploaded (after a change of level too)
    call('grass_probe', ['number'], [1]);
    const start = performance.now();
    const first = frameCount;
    const enough = () => {
      const n = frameCount - first, t = performance.now() - start;
      return n >= count || (n >= 3 && t > maxMs / 4) || t > maxMs;
    };
    while (!enough()) await grass.frames(1);
    const times = JSON.parse(call('grass_probe', ['number'], [0])).filter(Number.isFinite).sort((a, b) => a - b);
    if (times.length < least) return null;
    return { medianMs: probeFake ?? times[Math.floor(times.length / 2)], frames: times.length };
  }

  // Picks the quality level: measures `high`, then steps down a level at a time while
  // the frames do not fit the budget, or tries ultra when they fit with room to spare. A slow machine
  // so keeps a dense meadow and gives up resolution and shadow detail; then renderScale=auto holds
  // the frame time as the view changes. Skipped when the visitor chose a level or a blade count, or
  // for automation (probe=false, benchmark=true).
  async function runProbe() {
    if (probeReason) return { ran: false, reason: probeReason };
    if (document.hidden) return { ran: false, reason: 'hidden' };
    const budgetMs = 12;  // of a 16.7 ms frame: the rest for the browser and the compositor
    const names = grass.qualityLevels().map((l) => l.name);
    let index = names.indexOf('high');
    const tried = [];
    let setByProbe = grass.settings();
    // Sets a level (at its fixed scale while measuring), unless the visitor changed a setting meanwhile.
    const apply = (patch) => {
      const now = grass.settings();
      if (PROBE_SETTINGS.some((n) => JSON.stringify(now[n]) !== JSON.stringify(setByProbe[n]))) return false;
      setByProbe = grass.set(patch);
      return true;
    };
    const measure = async (i, count, maxMs, least, warm) => {
      if (names[i] !== grass.settings().quality && !apply({ quality: names[i] })) return null;
      const m = await measureFrames(count, maxMs, least, warm);
      if (m) tried.push({ quality: names[i], medianMs: m.medianMs, frames: m.frames });
      return m;
    };
    // A slow machine may draw only a frame or two of a level in its time: enough to compare levels.
    const first = await measure(index, 20, 6000, 1, 3);
    if (!first) return { ran: false, reason: 'too few frames' };
    let medianMs = first.medianMs;
    if (medianMs > budgetMs) {
      while (index > 0 && medianMs > budgetMs) {
        const m = await measure(index - 1, 10, 4000, 1, 2);
        if (!m) break;
        index -= 1;
        medianMs = m.medianMs;
      }
    } else if (medianMs < budgetMs / 2 && index + 1 < names.length) {
      const m = await measure(index + 1, 10, 4000, 1, 2);
      if (m && m.medianMs <= budgetMs) {
        index += 1;
        medianMs = m.medianMs;
      }
    }
    const quality = names[index];
    if (!apply({ quality, renderScale: 'auto' })) return { ran: true, reason: 'changed by the visitor', tried };
    probedSettings = {};
    const chosen = changedSettings();
    for (const name of PROBE_SETTINGS) if (name in chosen) probedSettings[name] = chosen[name];
    return { ran: true, quality, medianMs, frames: first.frames, bladeCount: setByProbe.bladeCount, tried };
  }

  function onPointerLock(locked) {
    controls.hidden = locked || !mod;
    canvas.classList.toggle('locked', !!locked);
  }

  // grass.wasm compiles while it downloads (instantiateStreaming, where it is served as
  // application/wasm); the bytes received so far show in the status.
  function instantiateWasm(imports, receive) {
    stage('download');
    fetch('grass.wasm', { credentials: 'same-origin' }).then((response) => {
      if (!response.ok) throw new Error('grass.wasm: HTTP ' + response.status + ' ' + response.statusText);
      const total = Number(response.headers.get('Content-Length')) || 0;
      const streaming = typeof WebAssembly.instantiateStreaming === 'function' && response.body &&
        typeof TransformStream === 'function' && /^application\/wasm\b/.test(response.headers.get('Content-Type') || '');
      if (!streaming) {
        // Served with another type (or an old browser): download, then compile.
        return response.arrayBuffer().then((bytes) => { stage('compile'); return WebAssembly.instantiate(bytes, imports); });
      }
      let received = 0;
      const counted = response.body.pipeThrough(new TransformStream({
        transform(chunk, controller) {
          received += chunk.byteLength;
          if (total) stage('download', Math.min(99, Math.round(100 * received / total)) + '%');
          controller.enqueue(chunk);
        },
        flush() { stage('compile'); },
      }));
      return WebAssembly.instantiateStreaming(new Response(counted, { headers: response.headers }), imports);
    }).then((result) => receive(result.instance, result.module),
      (err) => fail('The renderer (grass.wasm) could not be loaded: ' + (err && err.message ? err.message : err) +
                    '. If you host this page, check that grass.wasm is next to index.html.'));
    return {};  // the exports come through receive()
  }

  stage('download');
  const config = {
    canvas,
    arguments: moduleArguments(params, stored),
    print: (text) => console.log(text),
    printErr: (text) => console.warn(text),
    onFrame(n) {
      frameCount = n;
      if (n === 1) {
        firstFrameMs = performance.now();
        hideStatus();
        controls.hidden = !!document.pointerLockElement;
        toolbar.hidden = false;
        resolveReady(grass);
        runProbe().then(resolveProbed, (e) => resolveProbed({ ran: false, reason: String(e) }));
      }
      if (n % 30 === 0) {
        checkError();
        persist();
      }
      for (let i = frameWaiters.length - 1; i >= 0; --i) {
        if (frameWaiters[i].target <= n) {
          frameWaiters[i].resolve(n);
          frameWaiters.splice(i, 1);
        }
      }
    },
    onPointerLock,
    onContext(state, message) {
      if (state === 0) {
        showStatus('The graphics context was lost. Restoring the meadow\u2026');
        statusBox.classList.add('restoring');
      } else if (state === 1) {
        hideStatus();
        statusBox.classList.remove('restoring');
        showNotice('The meadow was restored.');
      } else {
        fail('The graphics context came back but the meadow could not be rebuilt: ' + message);
      }
    },
    onFatal(message) { fail(message); },
    onStage(name) { stage(name); },
    instantiateWasm,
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
  createGrassModule(config).catch((err) => fail('The renderer failed to start: ' + err));

  canvas.addEventListener('webglcontextlost', (e) => e.preventDefault());
  window.addEventListener('pagehide', persist);
  document.addEventListener('visibilitychange', () => { if (document.hidden) persist(); });

  // --- controls overlay and toolbar -----------------------------------------------------------------

  controls.addEventListener('click', () => {
    canvas.focus();
    if (canvas.requestPointerLock) canvas.requestPointerLock();
  });

  $('copy-link').addEventListener('click', async () => {
    if (!mod) return;
    const url = grass.link();
    try {
      await navigator.clipboard.writeText(url);
      linkBox.hidden = true;
      showNotice('Link copied: it opens this view with these settings.');
    } catch (e) {
      // No clipboard (an insecure origin, or permission refused): show the link to copy by hand.
      linkField.value = url;
      linkBox.hidden = false;
      linkField.focus();
      linkField.select();
    }
  });
  $('link-close').addEventListener('click', () => { linkBox.hidden = true; });

  $('screenshot').addEventListener('click', async () => {
    if (!mod) return;
    try {
      const blob = await grass.screenshot();
      const a = document.createElement('a');
      const stamp = new Date().toISOString().replace(/[:T]/g, '-').slice(0, 19);
      a.href = URL.createObjectURL(blob);
      a.download = 'meadow-' + stamp + '.png';
      document.body.appendChild(a);
      a.click();
      a.remove();
      setTimeout(() => URL.revokeObjectURL(a.href), 10000);
    } catch (e) {
      showNotice('The screenshot failed: ' + e.message, { error: true });
    }
  });
})();
