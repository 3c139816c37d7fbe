// The meadow on a WebGL2 context of someone else's (docs/EMBEDDING.md, "Any WebGL2 context"): no
// canvas of its own, no loop, no camera. The caller's renderer (Babylon.js, PlayCanvas, regl, a
// map's custom layer, hand-written WebGL2) owns the context and the frame, and asks the meadow to
// draw with its view and projection into the framebuffer it has bound, depth included, before it
// draws its own things depth-tested against the hills and the grass.
//
//   import { createMeadow } from './grass-webgl.js';
//   const meadow = await createMeadow(gl, { timeOfDay: 10, bladeCount: 200000 });
//   meadow.render({ view, projection, framebuffer: null, width, height, time });  // then your draws
//
// The module is the page's (grass.js / grass.wasm next to this file); each meadow is its own
// instance of it, drawing through the context it was given. The GL state render() leaves is
// written down in docs/EMBEDDING.md; a renderer that caches GL state (three.js, Babylon.js) resets
// its cache after it.
import { createGrassInstance } from './grass-module.js';
import { SETTINGS } from './grass-meadow-settings.js';
import * as land from './grass-land.js';

const NAME = 'grass-meadow/webgl';
const readSettings = (json) => JSON.parse(json, (k, v) => (typeof v === 'number' && !Number.isInteger(v) ? Number(v.toPrecision(7)) : v));
const isMatrix = (m) => (m instanceof Float32Array || m instanceof Float64Array || Array.isArray(m)) && m.length === 16 &&
  Array.prototype.every.call(m, Number.isFinite);

// Creates a meadow that draws through `gl` (a WebGL2RenderingContext) with `settings` (the
// element's names, camelCase). Rejects with why when it cannot (not a WebGL2 context, a lost one,
// a module that did not load, a shader that did not build).
export async function createMeadow(gl, settings = {}) {
  if (typeof WebGL2RenderingContext === 'undefined' || !(gl instanceof WebGL2RenderingContext))
    throw new TypeError(`${NAME}: createMeadow(gl): expected a WebGL2RenderingContext, got ${Object.prototype.toString.call(gl)}`);
  if (gl.isContextLost()) throw new Error(`${NAME}: createMeadow(gl): the context is lost`);
  const core = await createGrassInstance({
    canvas: gl.canvas,
    noInitialRun: true,
    print: () => {},
    printErr: (text) => console.warn(`${NAME}: ${text}`),
  });
  const call = (name, types = [], args = []) => core.ccall(name, 'string', types, args);
  // The module's context is the caller's: asked for on the same canvas, the browser hands back the
  // context it already has.
  if (!core.ccall('gm_create', 'number', ['string'], [''])) throw new Error(`${NAME}: the meadow could not start: ${call('gm_error')}`);
  const meadow = new Meadow(gl, core, call);
  meadow.set(settings);
  return meadow;
}

class Meadow {
  constructor(gl, core, call) {
    this.gl = gl;
    this._core = core;
    this._call = call;
    this._lost = false;
    // The two matrices' room in the module's heap, made once.
    this._matrices = core._gm_malloc(16 * 8 + 16 * 4);
    this._fetches = new Map();  // heightmap / grassMap -> {token, promise} of the file on its way
  }

  // Sets settings by name ({cloudCover: 0.6}); a name it does not know or a value it cannot use
  // warns and changes nothing. Returns settings().
  set(values = {}) {
    if (!this._core) return null;
    if (values === null || typeof values !== 'object') {
      console.warn(`${NAME}: set(${values}): expected an object of settings`);
      return this.settings();
    }
    for (const [name, value] of Object.entries(values)) {
      if (!(name in SETTINGS) || name === 'ui') {
        console.warn(`${NAME}: set(): ${name in SETTINGS ? `'${name}' is the element's own panel, which this door does not draw` : `there is no setting '${name}'`}`);
        continue;
      }
      if (name === 'heightmap' || name === 'grassMap') {
        this._loadFile(name, value === null || value === undefined ? '' : String(value).trim());
        continue;
      }
      const r = JSON.parse(this._call('gm_set', ['string'], [`${name}=${value}`]));
      for (const w of r.warnings) console.warn(`${NAME}: set(): ${name}=${JSON.stringify(value)}: ${w}; ${name} is ${JSON.stringify(r.settings[name])}`);
    }
    return this.settings();
  }

  settings() { return this._core ? readSettings(this._call('gm_settings')) : null; }

  // --- the land (the element's names: docs/EMBEDDING.md, "Your own land") ------------------

  // set({heightmap: URL}) and set({grassMap: URL}): the file fetched (CORS from another origin) and
  // put in; '' goes back to the hills or takes the grass map away. A newer one wins over one still
  // on its way. A file that cannot be fetched or read warns and leaves the land as it was.
  _loadFile(name, url) {
    const token = (this._fetches.get(name)?.token ?? 0) + 1;
    const what = name === 'heightmap' ? 'heightmap' : 'grass map';
    const label = `set(): ${name}=${JSON.stringify(url)}`;
    const put = (r) => {
      if (r.error) console.warn(`${NAME}: ${label}: ${r.error}`);
      return !r.error;
    };
    const promise = (async () => {
      if (!url) {
        if (!this._core) return false;
        if (name === 'heightmap') return put(JSON.parse(this._call('gm_clear_heightmap')));
        this._core.ccall('gm_clear_grass_map', null, [], []);
        return true;
      }
      let bytes;
      try {
        bytes = await land.fetchBytes(url);
      } catch (e) {
        if (this._core && this._fetches.get(name)?.token === token)
          console.warn(`${NAME}: ${label}: the ${what} could not be fetched: ${e.message}; it stays as it was`);
        return false;
      }
      if (!this._core || this._fetches.get(name)?.token !== token) return false;  // disposed, or a newer file asked for
      return put(name === 'heightmap' ? land.heightmapFromBytes(this._core, this._call, bytes, url)
        : land.grassMapFromBytes(this._core, this._call, bytes, url));
    })();
    this._fetches.set(name, { token, promise });
  }

  // Resolves with land() once every heightmap and grass map asked for by set() is in (or has
  // failed, which warned).
  async loaded() {
    let waited;
    do {
      waited = [...this._fetches.values()].map((f) => f.promise);
      await Promise.all(waited);
    } while ([...this._fetches.values()].some((f) => !waited.includes(f.promise)));  // one asked for meanwhile
    return this.land();
  }

  // Heights in metres from code (row 0 the north), width x height of them. Resolves with land()
  // once in use; rejects with why it cannot be.
  async setHeightmap(heights, width, height) {
    if (!this._core) throw new Error(`${NAME}: setHeightmap(): the meadow was disposed`);
    const problem = land.gridProblem(heights, width, height, 'heights');
    if (problem) throw new Error(`${NAME}: setHeightmap(): ${problem}`);
    const r = land.heightmapFromArray(this._core, this._call, heights, Number(width), Number(height));
    if (r.error) throw new Error(`${NAME}: setHeightmap(): ${r.error}`);
    return r.land;
  }
  // Densities 0..1 from code (row 0 the north): the grass map. Resolves once in use.
  async setGrassMap(density, width, height) {
    if (!this._core) throw new Error(`${NAME}: setGrassMap(): the meadow was disposed`);
    const problem = land.gridProblem(density, width, height, 'densities');
    if (problem) throw new Error(`${NAME}: setGrassMap(): ${problem}`);
    const r = land.grassMapFromArray(this._core, this._call, density, Number(width), Number(height));
    if (r.error) throw new Error(`${NAME}: setGrassMap(): ${r.error}`);
    return true;
  }
  // The land in use: {source, width, height, size, lo, hi, ...}, or null on the procedural hills.
  land() { return this._core ? JSON.parse(this._call('gm_land')) : null; }
  // A clearing (the element's shapes): its id, or 0 with a warning.
  addClearing(shape) {
    if (!this._core) return 0;
    const r = land.addClearing(this._core, this._call, shape);
    if (r.error) console.warn(`${NAME}: addClearing(${(() => { try { return JSON.stringify(shape); } catch (e) { return String(shape); } })()}): ${r.error}`);
    return r.id || 0;
  }
  removeClearing(id) {
    if (!this._core) return false;
    const ok = this._core.ccall('gm_remove_clearing', 'number', ['number'], [Number(id)]) === 1;
    if (!ok) console.warn(`${NAME}: removeClearing(${id}): there is no clearing ${id}`);
    return ok;
  }
  // A soft brush into the grass map towards density (0 bare .. 1 full).
  paintGrass(x, z, radius, density) {
    if (!this._core) return;
    const problem = land.paintGrass(this._core, x, z, radius, density);
    if (problem) console.warn(`${NAME}: paintGrass(${[x, z, radius, density].join(', ')}): ${problem}`);
  }

  // What bends the grass from the next render() on: [{id, x, z, radius}] (world metres; radius
  // 0.6 by default; the same id each frame for the same thing, so that the stretch it moved is
  // trampled too), replacing the last list. Only those within 10 m of the camera leave a trail; the
  // setting trampling turns it all off.
  setTramplers(list = []) {
    if (!this._core) return;
    if (!Array.isArray(list)) {
      console.warn(`${NAME}: setTramplers(): expected an array of {id, x, z, radius}`);
      return;
    }
    const good = [];
    list.forEach((t, i) => {
      const x = Number(t?.x), z = Number(t?.z), radius = t?.radius === undefined ? 0.6 : Number(t.radius);
      const id = t?.id === undefined ? i + 1 : Number(t.id);
      if (![x, z, radius].every(Number.isFinite) || !(radius > 0) || !Number.isInteger(id) || id < 0 || id > 0xffffffff) {
        console.warn(`${NAME}: setTramplers(): entry ${i} (${(() => { try { return JSON.stringify(t); } catch (e) { return String(t); } })()}) ` +
          'is not {id (a whole number), x, z (metres), radius (above 0)}; left out');
        return;
      }
      good.push(id, x, z, radius);
    });
    const core = this._core;
    const p = core._gm_malloc(Math.max(good.length, 1) * 8);
    core.HEAPF64.set(good, p >> 3);
    core.ccall('gm_set_tramplers', null, ['number', 'number'], [p, good.length / 4]);
    core._gm_free(p);
  }

  // A mesh of the caller's in the meadow (grass::Meadow::addMesh): {positions, normals (Float32Array,
  // 3 a vertex), indices (Uint32Array or Uint16Array; none: every three vertices), albedo ([r, g, b]
  // sRGB 0..1), roughness, clearsGrass (true), drawn (true: the meadow draws it, lit and shadowed;
  // false: only its shadow and footprint, the caller draws it)}. Its id, or 0 with a warning.
  addMesh({ positions, normals, indices = null, albedo = [0.6, 0.6, 0.6], roughness = 0.6, clearsGrass = true, drawn = true } = {}) {
    if (!this._core) return 0;
    if (!(positions instanceof Float32Array) || !(normals instanceof Float32Array) || normals.length !== positions.length) {
      console.warn(`${NAME}: addMesh(): positions and normals must be Float32Arrays of the same length`);
      return 0;
    }
    const core = this._core;
    const idx = indices ? Uint32Array.from(indices) : new Uint32Array(0);
    const bytes = positions.byteLength * 2 + idx.byteLength;
    const p = core._gm_malloc(Math.max(bytes, 4));
    core.HEAPF32.set(positions, p >> 2);
    core.HEAPF32.set(normals, (p + positions.byteLength) >> 2);
    core.HEAPU32.set(idx, (p + positions.byteLength * 2) >> 2);
    const id = core.ccall('gm_add_mesh', 'number', Array(11).fill('number'), [p, p + positions.byteLength, positions.length / 3,
      p + positions.byteLength * 2, idx.length, Number(albedo[0]), Number(albedo[1]), Number(albedo[2]), Number(roughness),
      clearsGrass ? 1 : 0, drawn ? 1 : 0]);
    core._gm_free(p);
    if (!id) console.warn(`${NAME}: ${this._call('gm_error')}`);
    return id;
  }
  // Its world matrix: 16 numbers, column-major (object to world).
  setMeshTransform(id, matrix) {
    if (!this._core || !isMatrix(matrix)) return;
    this._core.HEAPF64.set(matrix, this._matrices >> 3);
    this._core.ccall('gm_set_mesh_transform', null, ['number', 'number'], [id, this._matrices]);
  }
  setMeshVisible(id, visible) { if (this._core) this._core.ccall('gm_set_mesh_visible', null, ['number', 'number'], [id, visible ? 1 : 0]); }
  removeMesh(id) { if (this._core) this._core.ccall('gm_remove_mesh', null, ['number'], [id]); }

  // What the grass is at a world point: {density, height, trampled} (grass::Meadow::grassAt).
  grassAt(x, z) { return this._core ? JSON.parse(this._call('gm_grass_at', ['number', 'number'], [Number(x), Number(z)])) : null; }

  // The meadow's light now, to light the caller's own things alike: {direction (towards the sun,
  // or the moon at night), color (its radiance at the ground), sky and ground (the light from above
  // and below, over pi), exposure, ambientOcclusion, moon}, linear and already exposed; tone map
  // them as the meadow does (ACES, then a 2.2 gamma) (grass::Meadow::lighting).
  lighting() { return this._core ? JSON.parse(this._call('gm_lighting')) : null; }

  // The ground's height in metres at a world point.
  heightAt(x, z) { return this._core ? this._core.ccall('gm_height_at', 'number', ['number', 'number'], [Number(x), Number(z)]) : 0; }

  // One frame: the sky, the ground, the grass (and the water) from `view` (world to eye, rigid,
  // column-major) and `projection` (a perspective one, GL's clip depth) into `framebuffer` (a
  // WebGLFramebuffer, or null for the canvas's) of width x height pixels, with its depth when
  // `depth` (the default) so that the caller's draws after it are depth-tested against the meadow.
  // `time` is the caller's clock in seconds (the wind, the clouds, the day). Returns false when it
  // drew nothing (disposed, the context lost, or a bad argument, which warns).
  render({ view, projection, framebuffer = null, width, height, time = 0, depth = true } = {}) {
    if (!this._core || this._lost) return false;
    if (!isMatrix(view) || !isMatrix(projection)) {
      console.warn(`${NAME}: render(): view and projection must be 16 finite numbers each (column-major)`);
      return false;
    }
    const w = Math.round(Number(width)), h = Math.round(Number(height));
    if (!(w > 0 && h > 0)) {
      console.warn(`${NAME}: render(): width and height must be above 0, got ${width} x ${height}`);
      return false;
    }
    if (framebuffer !== null && !(framebuffer instanceof WebGLFramebuffer)) {
      console.warn(`${NAME}: render(): framebuffer must be a WebGLFramebuffer or null`);
      return false;
    }
    const core = this._core, p = this._matrices;
    core.HEAPF64.set(view, p >> 3);
    core.HEAPF32.set(projection, (p + 128) >> 2);
    core.adoptFramebuffer = framebuffer;
    const name = framebuffer ? core.ccall('gm_adopt_framebuffer', 'number', [], []) : 0;
    core.adoptFramebuffer = null;
    return core.ccall('gm_render_view', 'number', ['number', 'number', 'number', 'number', 'number', 'number', 'number'],
      [p, p + 128, name, w, h, Number(time) || 0, depth ? 1 : 0]) === 1;
  }

  // The context's loss and return, as the caller's renderer hears of them: the meadow forgets its
  // GL objects, then makes them again on the restored context.
  contextLost() {
    if (!this._core || this._lost) return;
    this._lost = true;
    this._core.ccall('gm_context_lost', null, [], []);
  }
  contextRestored() {
    if (!this._core || !this._lost) return true;
    this._lost = false;
    const ok = this._core.ccall('gm_context_restored', 'number', [], []) === 1;
    if (!ok) console.warn(`${NAME}: the meadow could not be made again on the restored context: ${this._call('gm_error')}`);
    return ok;
  }

  // Frees every GL object the meadow made (and nothing of the caller's) and its heap.
  dispose() {
    if (!this._core) return;
    const core = this._core;
    core.ccall('gm_free', null, ['number'], [this._matrices]);
    core.ccall('gm_destroy', null, [], []);  // the meadow's GL objects; the context stays the caller's
    this._core = null;
    this._fetches.clear();
  }
}
