// <grass-meadow>: the meadow as an element any page embeds with one script tag.
//
//   <script type="module" src="grass-meadow.js"></script>
//   <grass-meadow time-of-day="18" blade-count="300000" alt="A meadow at dusk"></grass-meadow>
//
// Each element runs its own instance of the WebAssembly module behind the project's page (grass.js
// and grass.wasm through grass-module.js: compiled once a page, instantiated per element) on its own
// canvas and WebGL2 context, in its own shadow root. It finds its files next to this module (import.meta.url), so it works from
// any folder and from another origin that serves them with CORS. docs/EMBEDDING.md lists every
// attribute, property, method and event; in short:
//   every setting          an attribute in kebab-case (time-of-day) and a property in camelCase
//                          (timeOfDay); a bad value warns in the console and the last one stays
//   controls               none (default) | look (drag to turn) | walk (drag, and WASD / arrows /
//                          Shift while focused)
//   camera                 "x,z,yaw,pitch": metres and degrees, the height follows the ground
//   auto-turn              degrees a second of slow turn (the attribute alone: 3)
//   loading                lazy (default: starts within a screen of the viewport) | eager
//   alt                    the label screen readers read
//   benchmark              each frame waits until the GPU has drawn it (timing; slower)
//   methods                settings() set(obj) camera(pose?) stats() frames(n) frameTimes()
//                          freeze(t|null) heightAt(x, z) capture({coverage}) screenshot()
//                          setHeightmap(Float32Array, width, height) land()
//                          setGrassMap(Float32Array, width, height) addClearing(shape) removeClearing(id)
//                          paintGrass(x, z, radius, density) grassAt(x, z) grassMapPng() pick(x, y)
//   loaded, events         `loaded` turns true with the first frame (the start's picture: the sky and
//                          the ground while the meadow's programs compile), `meadowReady` once the
//                          full meadow is in (its blades grown in); `load`, `meadowready`, `error`
//                          (detail.message); `landload` (a new land is in use), `landerror` (detail.message)
//   start-log              (attribute, before the start) records the start's frames: startLog()
// The land (heightmap="URL"): fetched (from another origin with CORS), decoded in the module, and
// used once ready; until then the land it replaces stays drawn, and one that cannot be used warns,
// fires landerror and leaves the land as it was.
// A good guest: no global names, no listeners outside its box (a drag keeps its pointer through
// pointer capture), the wheel scrolls the page, keys reach it only while it has focus, nothing is
// stored. It draws only while on screen (and the tab visible), and frees its context and heap when
// removed from the page.
import { createGrassInstance } from './grass-module.js';
import { SETTINGS, VIEW_ATTRIBUTES, kebab } from './grass-meadow-settings.js';
import * as land from './grass-land.js';

// Every setting, its type and what it does (web/grass-meadow-settings.js).
export { SETTINGS, VIEW_ATTRIBUTES };
const TYPES = Object.fromEntries(Object.entries(SETTINGS).map(([name, [type]]) => [name, type]));
const CONTROLS = ['none', 'look', 'walk'];
const DEFAULT_TURN = 3;       // degrees a second for a bare auto-turn attribute
const MAX_PIXEL_RATIO = 2;    // the canvas's pixels per CSS pixel at most (as the page)
// A context the browser drops for good: the meadow starts over on a new canvas RESTART_AFTER_MS
// later. Lost again within LASTED_MS of that start, it waits RESTART_SPACING_MS from the start,
// twice as long for each loss in a row after that (at most RESTART_SPACING_MAX_MS): more meadows on
// screen than the browser keeps contexts would otherwise drop one another round and round at once.
const RESTART_AFTER_MS = 2000;
const LASTED_MS = 30000;
const RESTART_SPACING_MS = 10000;
const RESTART_SPACING_MAX_MS = 160000;

// The meadow keeps its settings in single precision: 0.8 comes back as 0.800000012. Seven
// significant digits give back what was set.
const fromFloat = (key, v) => (typeof v === 'number' && !Number.isInteger(v) ? Number(v.toPrecision(7)) : v);
const readSettings = (json) => JSON.parse(json, fromFloat);
const ATTRIBUTE_TO_SETTING = new Map(Object.keys(SETTINGS).map((n) => [kebab(n), n]));

function hasWebGL2(canvas) {
  try {
    return !!(window.WebGL2RenderingContext && canvas.getContext('webgl2', { alpha: false, depth: false, antialias: false }));
  } catch (e) {
    return false;
  }
}

const STYLE = `
:host { display: block; position: relative; width: 300px; height: 150px; overflow: hidden;
  contain: content; background: #8fa9c4; outline-offset: -2px; }
:host([hidden]) { display: none; }
canvas { display: block; width: 100%; height: 100%; touch-action: auto; }
:host([controls="look"]) canvas { touch-action: pan-y; cursor: grab; }
:host([controls="walk"]) canvas { touch-action: none; cursor: grab; }
.message { position: absolute; inset: 0; display: flex; align-items: center; justify-content: center;
  padding: 1em; text-align: center; font: 14px/1.4 system-ui, sans-serif; color: #fff;
  background: rgba(30, 40, 50, 0.85); }
.message[hidden] { display: none; }
`;

let serial = 0;

export class GrassMeadowElement extends HTMLElement {
  static get observedAttributes() { return [...ATTRIBUTE_TO_SETTING.keys(), ...VIEW_ATTRIBUTES]; }

  constructor() {
    super();
    this._serial = ++serial;
    this._root = this.attachShadow({ mode: 'open' });
    this._root.innerHTML = `<style>${STYLE}</style><div class="message" part="message" role="status" hidden></div>`;
    this._message = this._root.querySelector('.message');
    this._canvas = null;
    this._core = null;          // the module instance, once loaded
    this._state = 'idle';       // idle | loading | running | failed
    this._loaded = false;
    this._meadowReady = false;
    this._visible = false;      // on screen
    this._raf = 0;
    this._waiters = [];         // frames(n): [frame to reach, resolve]
    this._captures = [];        // pending capture requests
    this._keys = 0;
    this._drag = null;
    this._clock = { frozen: null, offset: 0 };
    this._lastFrameAt = 0;
    this._frameTimes = [];      // frameTimes(): ms between the frames stepped since the last call
    this._restartedAt = -Infinity;  // when the meadow last started over after a lost context
    this._quickLosses = 0;      // contexts lost in a row, each within LASTED_MS of its start
    this._size = { width: 1, height: 1 };
    this._landToken = 0;        // the latest land asked for (an older fetch that ends later is dropped)
    this._grassMapToken = 0;    // ... and grass map
    this._clearings = new Map();  // addClearing()'s: id -> {shape, core: the module's id}, added again after a new start
    this._clearingSerial = 0;
    this._landFetching = false; // a heightmap is on its way
    this._landParts = { pending: new Map(), flushing: false };  // heightmapFormat and heightmapRange for it
    this._pendingArray = null;  // setHeightmap() before the meadow started
    this._onKey = this._onKey.bind(this);
    this._onBlur = () => this._setKeys(0);
    this._frame = this._frame.bind(this);
    // Settings set as properties before the element was upgraded become attributes.
    for (const name of Object.keys(SETTINGS)) {
      if (Object.prototype.hasOwnProperty.call(this, name)) {
        const v = this[name];
        delete this[name];
        this[name] = v;
      }
    }
  }

  // --- lifecycle ----------------------------------------------------------------------------

  connectedCallback() {
    if (!this.hasAttribute('role')) this.setAttribute('role', 'img');
    this._applyAlt();
    this._applyControls();
    this._resizer = new ResizeObserver((entries) => this._resized(entries[entries.length - 1]));
    this._resizer.observe(this);
    // On screen: draw. Within a screen of it (lazy loading): start.
    this._onScreen = new IntersectionObserver((entries) => {
      this._visible = entries[entries.length - 1].isIntersecting;
      if (this._visible && this._lost) this._restart();
      else this._schedule();
    });
    this._onScreen.observe(this);
    if (this.loading === 'eager') this._start();
    else {
      this._nearScreen = new IntersectionObserver((entries) => {
        if (entries.some((e) => e.isIntersecting)) this._start();
      }, { rootMargin: '100% 0px 100% 0px' });
      this._nearScreen.observe(this);
    }
  }

  disconnectedCallback() {
    for (const o of [this._resizer, this._onScreen, this._nearScreen]) if (o) o.disconnect();
    this._resizer = this._onScreen = this._nearScreen = null;
    this._visible = false;
    this._shutDown();
  }

  attributeChangedCallback(name, previous, value) {
    const setting = ATTRIBUTE_TO_SETTING.get(name);
    if (setting) {
      if (this._core) this._applySetting(setting, name, value);
      return;
    }
    if (name === 'alt') this._applyAlt();
    else if (name === 'controls') this._applyControls();
    else if (name === 'camera' && this._core) this._applyCameraAttribute();
    else if (name === 'loading' && value === 'eager' && this.isConnected) this._start();
  }

  // --- the view's own properties ------------------------------------------------------------

  get controls() {
    const v = (this.getAttribute('controls') || 'none').toLowerCase();
    return CONTROLS.includes(v) ? v : 'none';
  }
  set controls(v) { this.setAttribute('controls', String(v)); }
  get loading() { return (this.getAttribute('loading') || '').toLowerCase() === 'eager' ? 'eager' : 'lazy'; }
  set loading(v) { this.setAttribute('loading', String(v)); }
  get alt() { return this.getAttribute('alt') || ''; }
  set alt(v) { this.setAttribute('alt', String(v)); }
  get autoTurn() {
    if (!this.hasAttribute('auto-turn')) return 0;
    const text = this.getAttribute('auto-turn').trim();
    if (text === '') return DEFAULT_TURN;
    const v = Number(text);
    return Number.isFinite(v) ? Math.max(-90, Math.min(90, v)) : 0;
  }
  set autoTurn(v) {
    if (v === null || v === false || v === 0) this.removeAttribute('auto-turn');
    else this.setAttribute('auto-turn', v === true ? '' : String(v));
  }
  get loaded() { return this._loaded; }
  get meadowReady() { return this._meadowReady; }
  // The start's frames (with the start-log attribute set before the meadow started), else [].
  startLog() { return this._core ? JSON.parse(this._call('gm_start_log_json')) : []; }

  // --- the automation interface (as the project page's window.grass) ------------------------

  settings() { return this._core ? readSettings(this._call('gm_settings')) : this._attributeSettings(); }
  defaults() { return this._defaults ? { ...this._defaults } : null; }
  // Applies {name: value} (camelCase names), as the attributes do; returns the settings after.
  set(partial) {
    if (partial === null || typeof partial !== 'object') throw new TypeError(`${this._describe()}: set() takes an object of settings`);
    for (const [name, value] of Object.entries(partial)) {
      if (!(name in SETTINGS)) {
        console.warn(`${this._describe()}: set(): there is no setting '${name}'`);
        continue;
      }
      this[name] = value;
    }
    return this.settings();
  }
  camera(pose) {
    if (!this._core) return null;
    if (pose && typeof pose === 'object') {
      const cur = JSON.parse(this._call('gm_camera'));
      const pick = (k) => (Number.isFinite(Number(pose[k])) && pose[k] !== null && pose[k] !== '' ? Number(pose[k]) : cur[k]);
      return JSON.parse(this._call('gm_set_camera', ['number', 'number', 'number', 'number'],
        [pick('x'), pick('z'), pick('yaw'), pick('pitch')]));
    }
    return JSON.parse(this._call('gm_camera'));
  }
  stats() {
    if (!this._core) return { frame: 0 };
    const s = JSON.parse(this._call('gm_stats'));
    s.width = this._size.width;
    s.height = this._size.height;
    return s;
  }
  // Resolves after n more frames have been drawn (frames are drawn only while the element is on
  // screen and its tab visible).
  frames(n = 1) {
    const count = Math.max(0, Math.floor(Number(n) || 0));
    const target = this._frameCount() + count;
    if (count === 0) return Promise.resolve(this._frameCount());
    return new Promise((resolve) => this._waiters.push([target, resolve]));
  }
  // The milliseconds between the frames since the last call: the steps the walk and the turns
  // moved by (each clamped to 0.25 s there). At most the last 600.
  frameTimes() {
    const times = this._frameTimes;
    this._frameTimes = [];
    return times;
  }
  // Holds the animation clock at t seconds (the wind, the clouds, the trail), or lets it run on
  // from where it is (null).
  freeze(t) {
    const now = this._seconds();
    if (t === null || t === undefined) {
      if (this._clock.frozen !== null) this._clock.offset = this._clock.frozen - performance.now() / 1000;
      this._clock.frozen = null;
    } else if (Number.isFinite(Number(t))) {
      this._clock.frozen = Number(t);
    } else {
      console.warn(`${this._describe()}: freeze(): '${t}' is not a number of seconds`);
    }
    return this._clock.frozen ?? now;
  }
  heightAt(x, z) { return this._core ? this._core.ccall('gm_height_at', 'number', ['number', 'number'], [Number(x), Number(z)]) : NaN; }
  // The next frame's picture: {width, height, data: Uint8Array RGBA, rows top first}; with
  // {coverage: true} the G-buffer's albedo, alpha 255 on geometry and 0 where the sky shows.
  capture(options = {}) {
    return new Promise((resolve, reject) => {
      if (this._state === 'failed') { reject(new Error(`${this._describe()}: ${this._error}`)); return; }
      this._captures.push({ coverage: !!options.coverage, resolve, reject, requested: false });
    });
  }
  // A PNG of the next frame.
  async screenshot() {
    const c = await this.capture();
    const canvas = document.createElement('canvas');
    canvas.width = c.width;
    canvas.height = c.height;
    canvas.getContext('2d').putImageData(new ImageData(new Uint8ClampedArray(c.data.buffer, c.data.byteOffset, c.data.byteLength), c.width, c.height), 0, 0);
    return new Promise((resolve, reject) => canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('PNG encoding failed'))), 'image/png'));
  }
  memory() { return this._core ? JSON.parse(this._call('gm_memory')) : null; }

  // --- internals ----------------------------------------------------------------------------

  _describe() { return `<grass-meadow${this.id ? ` id="${this.id}"` : ` #${this._serial}`}>`; }
  _call(name, types, args) { return this._core.ccall(name, 'string', types || [], args || []); }
  _frameCount() { return this._core ? this._frames : 0; }
  _seconds() {
    return this._clock.frozen !== null ? this._clock.frozen : performance.now() / 1000 + this._clock.offset;
  }

  _attributeSettings() {
    const out = {};
    for (const [attr, name] of ATTRIBUTE_TO_SETTING) if (this.hasAttribute(attr)) out[name] = this.getAttribute(attr);
    return out;
  }

  _applyAlt() {
    const alt = this.alt || 'A meadow of grass on rolling hills';
    this.setAttribute('aria-label', alt);
  }

  _applyControls() {
    const c = this.controls;
    if (this.hasAttribute('controls') && !CONTROLS.includes((this.getAttribute('controls') || '').toLowerCase()))
      console.warn(`${this._describe()}: attribute controls="${this.getAttribute('controls')}": expected none, look or walk; using none`);
    // Keys reach it only in walk mode, and only while it has focus.
    if (c === 'walk') {
      if (!this.hasAttribute('tabindex')) { this.setAttribute('tabindex', '0'); this._ownTabIndex = true; }
      this.addEventListener('keydown', this._onKey);
      this.addEventListener('keyup', this._onKey);
      this.addEventListener('blur', this._onBlur);
    } else {
      if (this._ownTabIndex) { this.removeAttribute('tabindex'); this._ownTabIndex = false; }
      this.removeEventListener('keydown', this._onKey);
      this.removeEventListener('keyup', this._onKey);
      this.removeEventListener('blur', this._onBlur);
      this._setKeys(0);
    }
  }

  _applySetting(setting, attr, value) {
    if (setting === 'heightmap') { this._loadLand(value === null ? '' : String(value).trim(), attr); return; }
    if (setting === 'grassMap') { this._loadGrassMap(value === null ? '' : String(value).trim(), attr); return; }
    // How the next map is read: given with it (in the same task), it applies to that map when its
    // bytes arrive, not to the map in use meanwhile.
    if ((setting === 'heightmapFormat' || setting === 'heightmapRange') && !this._landParts.flushing) {
      this._landParts.pending.set(setting, [attr, value]);
      queueMicrotask(() => { if (!this._landFetching) this._flushLandParts(); });
      return;
    }
    const before = readSettings(this._call('gm_settings'));
    // A bare boolean attribute (<grass-meadow shadows>) means true; a removed one, the default.
    let text = value === null ? String(this._defaults[setting]) : String(value);
    if (TYPES[setting] === 'boolean' && text.trim() === '') text = 'true';
    const r = JSON.parse(this._call('gm_set', ['string'], [`${setting}=${text}`]), fromFloat);
    for (const w of r.warnings)
      console.warn(`${this._describe()}: attribute ${attr}="${value}": ${w}; ${setting} is ${JSON.stringify(r.settings[setting])}` +
        (JSON.stringify(r.settings[setting]) === JSON.stringify(before[setting]) ? ' (unchanged)' : ''));
  }

  // --- the land ---------------------------------------------------------------------------

  // Heights in metres from code: a Float32Array of width x height, row 0 the north. Resolves with
  // land() once in use; rejects (and fires landerror) with why it could not be.
  setHeightmap(heights, width, height) {
    return new Promise((resolve, reject) => {
      const fail = (message) => { this._landFailed(`setHeightmap(): ${message}`); reject(new Error(`${this._describe()}: setHeightmap(): ${message}`)); };
      const problem = land.gridProblem(heights, width, height, 'heights');
      if (problem) { fail(problem); return; }
      const w = Number(width), h = Number(height);
      const apply = () => {
        const token = ++this._landToken;
        const r = land.heightmapFromArray(this._core, (...a) => this._call(...a), heights, w, h);
        this._pendingArray = null;
        if (token !== this._landToken) return;
        if (r.error) { this._landFailed(`setHeightmap(): ${r.error}`); reject(new Error(`${this._describe()}: ${r.error}`)); return; }
        this._landArray = { heights: heights.slice(), w, h };  // given again after a new start
        this._landLoaded(r, 'setHeightmap()');
        resolve(r.land);
      };
      if (this._core) apply();
      else this._pendingArray = apply;  // applied once the meadow has started
    });
  }
  land() { return this._core ? JSON.parse(this._call('gm_land')) : null; }

  // --- where the grass grows ----------------------------------------------------------------

  // Densities 0..1 from code (row 0 the north): the grass map. Resolves once in use, rejects
  // (and fires landerror) with why it could not be.
  setGrassMap(density, width, height) {
    return new Promise((resolve, reject) => {
      const fail = (message) => { this._landFailed(`setGrassMap(): ${message}`); reject(new Error(`${this._describe()}: setGrassMap(): ${message}`)); };
      if (!this._core) { fail('the meadow has not started yet (wait for load)'); return; }
      const problem = land.gridProblem(density, width, height, 'densities');
      if (problem) { fail(problem); return; }
      const r = land.grassMapFromArray(this._core, (...a) => this._call(...a), density, Number(width), Number(height));
      if (r.error) { fail(r.error); return; }
      this.dispatchEvent(new CustomEvent('landload', { detail: this.land() }));
      resolve(true);
    });
  }
  // A shape inside which no grass grows, in world metres: {shape: 'circle', x, z, radius},
  // {shape: 'rect', x, z, width, depth, angle} (degrees) or {shape: 'path', points: [[x, z], ...],
  // width}, each with an optional margin (metres, 0.15). Returns its id, or 0 with a warning.
  addClearing(shape) {
    const core = this._addClearing(shape);
    if (!core) return 0;
    const id = ++this._clearingSerial;
    this._clearings.set(id, { shape, core });
    return id;
  }
  _addClearing(shape) {
    const where = `${this._describe()}: addClearing(${(() => { try { return JSON.stringify(shape); } catch (e) { return String(shape); } })()})`;
    if (!this._core) { console.warn(`${where}: the meadow has not started yet (wait for load)`); return 0; }
    const r = land.addClearing(this._core, (...a) => this._call(...a), shape);
    if (r.error) console.warn(`${where}: ${r.error}`);
    return r.id || 0;
  }
  removeClearing(id) {
    const c = this._clearings.get(Number(id));
    if (!c) { console.warn(`${this._describe()}: removeClearing(${id}): there is no clearing ${id}`); return false; }
    this._clearings.delete(Number(id));
    if (this._core) this._core.ccall('gm_remove_clearing', 'number', ['number'], [c.core]);
    return true;
  }
  // A soft brush into the grass map towards density (0 bare .. 1 full): mowing, burning, growing back.
  paintGrass(x, z, radius, density) {
    if (!this._core) return;
    const problem = land.paintGrass(this._core, x, z, radius, density);
    if (problem) console.warn(`${this._describe()}: paintGrass(${[x, z, radius, density].join(', ')}): ${problem}`);
  }
  // {density, height, trampled} of the grass at (x, z): after every map, rule and clearing.
  grassAt(x, z) {
    if (!this._core) return null;
    return JSON.parse(this._call('gm_grass_at', ['number', 'number'], [Number(x), Number(z)]));
  }
  // What the last frame drew at a point of the element (CSS pixels from its top left, as a pointer
  // event's offsetX / offsetY give it): {x, y, z, distance} in world metres, or null on the sky.
  // It reads a pixel back from the GPU: for clicks, not for every frame.
  pick(x, y) {
    if (!this._core || !this._cssSize) return null;
    const px = Number(x) * this._size.width / this._cssSize.w, py = Number(y) * this._size.height / this._cssSize.h;
    if (!Number.isFinite(px) || !Number.isFinite(py)) {
      console.warn(`${this._describe()}: pick(${x}, ${y}): expected two numbers (CSS pixels from the element's top left)`);
      return null;
    }
    return JSON.parse(this._call('gm_pick', ['number', 'number'], [px, py]));
  }
  // The grass map (as painted) as a PNG Blob, or null when there is none.
  grassMapPng() {
    if (!this._core) return null;
    const size = this._core.ccall('gm_grass_map_png', 'number', [], []);
    if (!size) return null;
    const ptr = this._core.ccall('gm_grass_map_png_ptr', 'number', [], []);
    return new Blob([this._core.HEAPU8.slice(ptr, ptr + size)], { type: 'image/png' });
  }

  // grass-map="URL": fetched and handed to the module; '' takes the map away.
  async _loadGrassMap(url, attr) {
    const token = ++this._grassMapToken;
    const label = `attribute ${attr}="${url}"`;
    if (!url) {
      if (this._core) this._core.ccall('gm_clear_grass_map', null, [], []);
      return;
    }
    let bytes;
    try {
      bytes = await land.fetchBytes(url);
    } catch (e) {
      if (token === this._grassMapToken && this._core) this._landFailed(`${label}: the grass map could not be fetched: ${e.message}; the grass map stays as it was`);
      return;
    }
    if (token !== this._grassMapToken || !this._core) return;
    const r = land.grassMapFromBytes(this._core, (...a) => this._call(...a), bytes, url);
    if (r.error) { this._landFailed(`${label}: ${r.error}`); return; }
    this.dispatchEvent(new CustomEvent('landload', { detail: this.land() }));
  }

  // heightmap="URL": fetches it and hands the bytes to the module; '' goes back to the hills.
  async _loadLand(url, attr) {
    const token = ++this._landToken;
    this._landArray = null;
    const label = `attribute ${attr}="${url}"`;
    if (!url) {
      if (!this._core) return;
      const r = JSON.parse(this._call('gm_clear_heightmap'));
      this._landLoaded(r, label);
      return;
    }
    let bytes;
    this._landFetching = true;
    try {
      bytes = await land.fetchBytes(url);
    } catch (e) {
      if (token === this._landToken) {
        this._landFetching = false;
        if (this._core) {
          this._landFailed(`${label}: the heightmap could not be fetched: ${e.message}; the land stays as it was`);
          this._flushLandParts();
        }
      }
      return;
    }
    if (token !== this._landToken || !this._core) return;  // a newer land was asked for, or the meadow stopped
    this._landFetching = false;
    this._flushLandParts();  // the format and range given with this map
    const r = land.heightmapFromBytes(this._core, (...a) => this._call(...a), bytes, url);
    if (r.error) { this._landFailed(`${label}: ${r.error}`); return; }
    this._landLoaded(r, label);
  }

  _flushLandParts() {
    const parts = [...this._landParts.pending];
    this._landParts.pending.clear();
    if (!this._core) return;
    this._landParts.flushing = true;
    try {
      for (const [setting, [attr, value]] of parts) this._applySetting(setting, attr, value);
    } finally {
      this._landParts.flushing = false;
    }
  }

  _landLoaded(r, label) {
    for (const w of r.warnings) console.warn(`${this._describe()}: ${label}: ${w}`);
    this.dispatchEvent(new CustomEvent('landload', { detail: r.land }));
  }

  _landFailed(message) {
    console.warn(`${this._describe()}: ${message}`);
    this.dispatchEvent(new CustomEvent('landerror', { detail: { message } }));
  }

  _applyCameraAttribute() {
    const text = this.getAttribute('camera');
    if (text === null) return;
    const parts = text.split(',').map((p) => p.trim());
    const nums = parts.map(Number);
    if (parts.length !== 4 || nums.some((n) => !Number.isFinite(n)) || parts.some((p) => p === '')) {
      console.warn(`${this._describe()}: attribute camera="${text}": expected four numbers "x,z,yaw,pitch" (metres, degrees); the camera stays`);
      return;
    }
    this.camera({ x: nums[0], z: nums[1], yaw: nums[2], pitch: nums[3] });
  }

  _showMessage(text) {
    this._message.textContent = text;
    this._message.hidden = !text;
  }

  _fail(message) {
    this._state = 'failed';
    this._error = message;
    this._showMessage(message);
    for (const c of this._captures.splice(0)) c.reject(new Error(`${this._describe()}: ${message}`));
    console.warn(`${this._describe()}: ${message}`);
    this.dispatchEvent(new CustomEvent('error', { detail: { message } }));
  }

  _newCanvas() {
    if (this._canvas) this._canvas.remove();
    const canvas = document.createElement('canvas');
    canvas.setAttribute('part', 'canvas');
    canvas.setAttribute('aria-hidden', 'true');
    canvas.addEventListener('pointerdown', (e) => this._pointer(e));
    canvas.addEventListener('pointermove', (e) => this._pointer(e));
    canvas.addEventListener('pointerup', (e) => this._pointer(e));
    canvas.addEventListener('pointercancel', (e) => this._pointer(e));
    canvas.addEventListener('lostpointercapture', () => { this._drag = null; });
    canvas.addEventListener('webglcontextlost', (e) => {
      e.preventDefault();  // asks the browser to restore it
      if (!this._core || this._canvas !== canvas) return;
      this._core.ccall('gm_context_lost', null, [], []);
      this._contextLost();
    });
    canvas.addEventListener('webglcontextrestored', () => {
      if (!this._core || this._canvas !== canvas) return;
      this._lost = false;
      clearTimeout(this._lostTimer);
      if (this._core.ccall('gm_context_restored', 'number', [], [])) {
        this._showMessage('');
        this._schedule();
      } else this._fail(`the restored graphics context failed: ${this._call('gm_error')}`);
    });
    this._root.insertBefore(canvas, this._message);
    this._canvas = canvas;
    this._sizeCanvas();
    return canvas;
  }

  async _start() {
    if (this._state !== 'idle' || !this.isConnected) return;
    this._state = 'loading';
    if (this._nearScreen) { this._nearScreen.disconnect(); this._nearScreen = null; }
    const canvas = this._newCanvas();
    if (!hasWebGL2(canvas)) {
      this._fail('This browser does not offer WebGL2, which the meadow needs, so it cannot be shown here.');
      return;
    }
    const session = this._session = {};
    let core;
    try {
      // The page's own module (grass-module.js): compiled once, one instance per element, which
      // never runs the program's main() but the element's entry points (src/element/MeadowCore.cpp).
      core = await createGrassInstance({
        canvas,
        noInitialRun: true,
        print: () => {},
        printErr: (text) => console.warn(`${this._describe()}: ${text}`),
      });
    } catch (e) {
      if (this._session === session && this._state !== 'failed')
        this._fail(e.stage === 'script' ? `grass.js, next to grass-meadow.js, did not load: ${e.message}`
          : e.stage === 'wasm' ? `grass.wasm, next to grass-meadow.js, could not be loaded: ${e.message}`
          : `the meadow could not start: ${e.message || e}`);
      return;
    }
    if (this._session !== session || !this.isConnected) return;  // removed meanwhile
    if (canvas.getContext('webgl2').isContextLost()) {
      // Dropped by the browser while the module loaded (its event came with nothing to tell yet):
      // as a context lost while drawing, the meadow starts over on a new canvas.
      this._contextLost();
      return;
    }
    this._core = core;
    this._frames = 0;
    this._defaults = readSettings(this._call('gm_defaults'));
    if (this.hasAttribute('start-log')) core.ccall('gm_start_log', null, ['number'], [1]);
    if (!core.ccall('gm_create', 'number', ['string'], [''])) {
      const why = this._call('gm_error');
      this._core = null;
      this._fail(`the meadow could not start: ${why}`);
      return;
    }
    // The attributes, the quality level first (it sets several settings the others may refine).
    const attrs = [...ATTRIBUTE_TO_SETTING.keys()].filter((a) => this.hasAttribute(a));
    attrs.sort((a, b) => (a === 'quality' ? -1 : b === 'quality' ? 1 : 0));
    for (const a of attrs) this._applySetting(ATTRIBUTE_TO_SETTING.get(a), a, this.getAttribute(a));
    if (this._pendingArray) this._pendingArray();
    else if (this._landArray && !this.getAttribute('heightmap')) {
      // Started over (a lost context): the land from code comes back with it.
      const { heights, w, h } = this._landArray;
      this._landArray = null;
      this.setHeightmap(heights, w, h).catch(() => {});
    }
    for (const c of this._clearings.values()) c.core = this._addClearing(c.shape);
    this._applyCameraAttribute();
    if (this._resumeCamera) this.camera(this._resumeCamera);
    this._resumeCamera = null;
    this._state = 'running';
    this._lastFrameAt = performance.now();
    this._schedule();
  }

  // The context is lost: says so, and starts the timer that starts the meadow over unless the
  // browser restores the context first.
  _contextLost() {
    this._lost = true;
    this._showMessage('The graphics context was lost; the meadow comes back when the browser restores it.');
    // A browser that keeps too many contexts drops the oldest and never gives it back: once the
    // meadow is on screen again (or still is, a moment later) it starts over on a new canvas.
    this._quickLosses = performance.now() - this._restartedAt < LASTED_MS ? this._quickLosses + 1 : 0;
    clearTimeout(this._lostTimer);
    this._lostTimer = setTimeout(() => this._restartLost(), RESTART_AFTER_MS);
  }

  // The lost context's timer: starts over if the meadow is on screen (off screen, the intersection
  // observer starts it over when it comes back), not sooner than the spacing after its last start.
  _restartLost() {
    if (!this._lost || !this._visible) return;
    const spacing = this._quickLosses === 0 ? 0
      : Math.min(RESTART_SPACING_MS * 2 ** (this._quickLosses - 1), RESTART_SPACING_MAX_MS);
    const wait = this._restartedAt + spacing - performance.now();
    if (wait > 0) this._lostTimer = setTimeout(() => this._restartLost(), wait);
    else this._restart();
  }

  // Starts over on a new canvas and context, keeping the settings (the attributes) and the camera.
  _restart() {
    this._restartedAt = performance.now();
    const camera = this._core ? this.camera() : this._resumeCamera;  // lost while loading: the one it had
    this._shutDown();
    this._resumeCamera = camera;
    this._start();
  }

  _shutDown() {
    clearTimeout(this._lostTimer);
    this._lost = false;
    if (this._raf) cancelAnimationFrame(this._raf);
    this._raf = 0;
    this._session = null;
    // frames(n) still waiting: the frames they wait for, counted from the new start's first.
    const drawn = this._frameCount();
    this._waiters = this._waiters.map(([target, resolve]) => [target - drawn, resolve]);
    const core = this._core;
    this._core = null;
    if (core) {
      try { core.ccall('gm_destroy', null, [], []); } catch (e) { /* the instance is dropped anyway */ }
    }
    if (this._canvas) {
      // Frees the context now rather than when the garbage collector gets to it: the browser keeps
      // only so many (about 16) and drops the oldest.
      const gl = this._canvas.getContext('webgl2');
      const lose = gl && gl.getExtension('WEBGL_lose_context');
      if (lose) lose.loseContext();
      this._canvas.remove();
      this._canvas = null;
    }
    for (const c of this._captures.splice(0)) c.reject(new Error(`${this._describe()} was removed from the page`));
    this._setKeys(0);
    this._drag = null;
    if (this._state !== 'failed') this._state = 'idle';
    this._loaded = false;
    this._meadowReady = false;
  }

  _schedule() {
    const want = this._visible && this._state === 'running' && this._core;
    if (want && !this._raf) this._raf = requestAnimationFrame(this._frame);
    if (!want && this._raf) { cancelAnimationFrame(this._raf); this._raf = 0; }
  }

  _resized(entry) {
    const box = entry.contentBoxSize && entry.contentBoxSize[0];
    const w = box ? box.inlineSize : entry.contentRect.width;
    const h = box ? box.blockSize : entry.contentRect.height;
    this._cssSize = { w, h };
    this._sizeCanvas();
  }

  _sizeCanvas() {
    if (!this._canvas || !this._cssSize) return;
    const ratio = Math.min(window.devicePixelRatio || 1, MAX_PIXEL_RATIO);
    const width = Math.max(1, Math.round(this._cssSize.w * ratio));
    const height = Math.max(1, Math.round(this._cssSize.h * ratio));
    if (this._canvas.width !== width) this._canvas.width = width;
    if (this._canvas.height !== height) this._canvas.height = height;
    this._size = { width, height };
  }

  _frame(now) {
    this._raf = 0;
    if (!this._core || this._state !== 'running') return;
    for (const c of this._captures) {
      if (!c.requested) { this._core.ccall('gm_request_capture', null, ['number'], [c.coverage ? 1 : 0]); c.requested = true; break; }
    }
    const dt = Math.max(0, (now - this._lastFrameAt) / 1000);
    this._lastFrameAt = now;
    const turn = this._drag ? 0 : this.autoTurn;
    const r = this._core.ccall('gm_frame', 'number', ['number', 'number', 'number', 'number', 'number', 'number'],
      [this._size.width, this._size.height, this._seconds(), dt, turn, this.hasAttribute('benchmark') ? 1 : 0]);
    if (r === -2) return;  // the context is lost: drawing resumes when it is restored
    if (r >= 0) {
      this._frameTimes.push(dt * 1000);
      if (this._frameTimes.length > 600) this._frameTimes.shift();
    }
    if (r < 0) {
      this._fail(`the meadow cannot draw: ${this._call('gm_error') || 'its graphics context is gone'}`);
      return;
    }
    if (r > 0) {
      this._frames += 1;
      this._takeCapture();
      if (!this._loaded) {
        this._loaded = true;
        this._showMessage('');
        this.dispatchEvent(new Event('load'));
      }
      if (!this._meadowReady && this._core.ccall('gm_meadow_ready', 'number', [], [])) {
        this._meadowReady = true;
        this.dispatchEvent(new Event('meadowready'));
      }
      const frames = this._frames;
      this._waiters = this._waiters.filter(([target, resolve]) => (frames >= target ? (resolve(frames), false) : true));
    }
    this._schedule();
  }

  _takeCapture() {
    const c = this._captures[0];
    if (!c || !c.requested) return;
    if (!this._core.ccall('gm_take_capture', 'number', [], [])) return;
    const width = this._core.ccall('gm_capture_width', 'number', [], []);
    const height = this._core.ccall('gm_capture_height', 'number', [], []);
    const ptr = this._core.ccall('gm_capture_ptr', 'number', [], []);
    const data = this._core.HEAPU8.slice(ptr, ptr + width * height * 4);
    this._core.ccall('gm_capture_free', null, [], []);
    this._captures.shift();
    c.resolve({ width, height, data });
  }

  _setKeys(bits) {
    this._keys = bits;
    if (this._core) this._core.ccall('gm_keys', null, ['number'], [bits]);
  }

  _onKey(e) {
    const bit = { KeyW: 1, ArrowUp: 1, KeyS: 2, ArrowDown: 2, KeyA: 4, ArrowLeft: 4, KeyD: 8, ArrowRight: 8,
      ShiftLeft: 16, ShiftRight: 16 }[e.code];
    if (!bit || e.ctrlKey || e.metaKey || e.altKey) return;
    e.preventDefault();  // the arrows would scroll the page while the visitor walks
    this._setKeys(e.type === 'keydown' ? this._keys | bit : this._keys & ~bit);
  }

  _pointer(e) {
    if (this.controls === 'none' || !this._core) return;
    if (e.type === 'pointerdown') {
      if (e.button !== 0) return;
      this._drag = { id: e.pointerId, x: e.clientX, y: e.clientY };
      this._canvas.setPointerCapture(e.pointerId);
      if (this.controls === 'walk') this.focus({ preventScroll: true });
    } else if (e.type === 'pointermove') {
      if (!this._drag || this._drag.id !== e.pointerId) return;
      // Dragging moves the view as the page's drag-look does.
      this._core.ccall('gm_look', null, ['number', 'number'], [e.clientX - this._drag.x, e.clientY - this._drag.y]);
      this._drag.x = e.clientX;
      this._drag.y = e.clientY;
    } else if (this._drag && this._drag.id === e.pointerId) {
      this._drag = null;
    }
  }
}

// Properties for every setting, in step with the attributes: reading gives the meadow's current
// value (the attribute's text before the meadow has started), writing sets the attribute.
for (const [name, type] of Object.entries(TYPES)) {
  const attr = kebab(name);
  Object.defineProperty(GrassMeadowElement.prototype, name, {
    configurable: true,
    enumerable: true,
    get() {
      if (this._core) return readSettings(this._call('gm_settings'))[name];
      const text = this.getAttribute(attr);
      if (text === null) return this._defaults ? this._defaults[name] : undefined;
      if (type === 'number') return Number(text);
      if (type === 'boolean') return text !== 'false';
      return text;
    },
    set(value) {
      if (value === null || value === undefined) this.removeAttribute(attr);
      else this.setAttribute(attr, String(value));
    },
  });
}

if (!customElements.get('grass-meadow')) customElements.define('grass-meadow', GrassMeadowElement);
