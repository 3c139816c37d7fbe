// The WebAssembly module behind the project's page (app.js) and every <grass-meadow> element
// (grass-meadow.js): grass.js, an ES module whose default export is the module's factory, and
// grass.wasm, both found next to this file (import.meta.url), so they load from any folder and from
// another origin that serves them with CORS. The wasm is downloaded and compiled once a page, and
// instantiated once for each user: the page runs the program in it (main), each element the
// element's entry points (src/element/MeadowCore.cpp).
//
//   const module = await createGrassInstance(config, { onStage })
// config is Emscripten's module object (canvas, noInitialRun, print, ...), which the call extends
// into the module itself; onStage(name, detail) is
// told 'download' (with a percentage while the bytes arrive, where the size is known) and 'compile'.
// Rejects with an Error whose `stage` is 'script' (grass.js did not load) or 'wasm' (grass.wasm did
// not download or compile).

const WASM_URL = new URL('grass.wasm', import.meta.url);

let factory = null;   // Promise of the factory (grass.js's default export)
let compiled = null;  // Promise of the compiled WebAssembly.Module

function failed(stage, err) {
  const e = new Error(err && err.message ? err.message : String(err));
  e.stage = stage;
  return e;
}

function loadFactory() {
  if (!factory) {
    factory = import('./grass.js').then((m) => {
      if (typeof m.default !== 'function') throw new Error('grass.js exports no module factory');
      return m.default;
    });
    factory.catch(() => { factory = null; });  // a later user tries again
  }
  return factory.catch((err) => { throw failed('script', err); });
}

// Compiles grass.wasm while it downloads (compileStreaming, where it is served as
// application/wasm), telling onStage how much has arrived.
function compileWasm(onStage) {
  if (!compiled) {
    compiled = fetch(WASM_URL, { credentials: 'same-origin' }).then((response) => {
      if (!response.ok) throw new Error(`grass.wasm: HTTP ${response.status} ${response.statusText}`);
      const total = Number(response.headers.get('Content-Length')) || 0;
      const streaming = typeof WebAssembly.compileStreaming === 'function' && response.body &&
        typeof TransformStream === 'function' && /^application\/wasm\b/.test(response.headers.get('Content-Type') || '');
      if (!streaming) {
        // Served with another type (or an old browser): download, then compile.
        return response.arrayBuffer().then((bytes) => { onStage('compile'); return WebAssembly.compile(bytes); });
      }
      let received = 0;
      const counted = response.body.pipeThrough(new TransformStream({
        transform(chunk, controller) {
          received += chunk.byteLength;
          if (total) onStage('download', Math.min(99, Math.round(100 * received / total)) + '%');
          controller.enqueue(chunk);
        },
        flush() { onStage('compile'); },
      }));
      return WebAssembly.compileStreaming(new Response(counted, { headers: response.headers }));
    });
    compiled.catch(() => { compiled = null; });
  }
  return compiled.catch((err) => { throw failed('wasm', err); });
}

export async function createGrassInstance(config, { onStage = () => {} } = {}) {
  onStage('download');
  const create = await loadFactory();
  let rejectLoad;
  const loadFailed = new Promise((resolve, reject) => { rejectLoad = reject; });
  // The factory's own fetch is never used: the shared compiled module is instantiated here. The
  // config object itself becomes the module (Emscripten extends it), as its callers expect.
  config.instantiateWasm = (imports, receive) => {
    compileWasm(onStage)
      .then((module) => WebAssembly.instantiate(module, imports).then((inst) => receive(inst, module)))
      .catch((err) => rejectLoad(err.stage ? err : failed('wasm', err)));
    return {};  // the exports come through receive()
  };
  const instance = create(config);
  return Promise.race([instance, loadFailed]);
}
