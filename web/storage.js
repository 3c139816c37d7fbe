// Settings kept in the browser and read from the URL: the versioned localStorage record, the URL's
// parameters turned into the module's command line, and a store that writes a changed setting at
// once (within one frame of the change, however slow the frames), never on a timer.
export const STORAGE_KEY = 'grass-renderer.settings';
export const STORAGE_VERSION = 1;
// Settings that describe how the page is driven rather than the meadow: not stored.
export const NOT_STORED = new Set(['ui']);
// Parameters that are not settings: they steer the page itself.
// probeFrameMs=N (tests only): the probe reads every frame as taking N ms, whatever it took, to
// stand in for a machine of that speed at every level.
const PAGE_PARAMS = new Set(['camera', 'time', 'probe', 'probeFrameMs', 'benchmark', 'cameraPath', 'shaders', 'start', 'startLog']);
const MAX_PARAM_LENGTH = 2048;

export function isPlainObject(v) { return v !== null && typeof v === 'object' && !Array.isArray(v); }

// The stored record {version, settings: {name: value}}; anything else is discarded with a warning.
export function loadStored() {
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

function hasStored() {
  try { return window.localStorage.getItem(STORAGE_KEY) !== null; } catch (e) { return false; }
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

// The maps the page fetches itself (web/app.js) rather than the module: a URL the module cannot
// read. The URL's win over the stored ones.
export const MAP_SETTINGS = ['heightmap', 'grassMap'];
export function mapSources(params, stored) {
  const out = {};
  for (const name of MAP_SETTINGS) {
    const v = params.has(name) ? params.get(name) : stored[name];
    if (typeof v === 'string' && v.trim() !== '') out[name] = v.trim();
  }
  return out;
}

// Module arguments: stored settings first, then the URL's, so the URL wins.
export function moduleArguments(params, stored) {
  const args = [];
  const pairs = [];
  for (const [name, value] of Object.entries(stored)) if (!MAP_SETTINGS.includes(name)) pairs.push([name, value]);
  for (const [name, value] of params) {
    if (MAP_SETTINGS.includes(name)) continue;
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
    } else if (name === 'start') {
      if (value === 'progressive' || value === 'full') args.push('--start', value);
      else console.warn("grass: ignored start '" + clip(value).slice(0, 40) + "': expected progressive or full");
    } else if (name === 'startLog') {
      if (value === '1' || value === 'true') args.push('--start-log');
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

// Writes the visitor's changed settings. `changed()` gives the settings that differ from the
// defaults ({name: string}), `probed()` what the start-up probe chose (not the visitor's choice) or
// null, `probeSettings` the names the probe sets. save() writes at once when something changed;
// the module calls it in the frame a setting changed, and the page on pagehide.
export function createStore({ changed, probed, probeSettings, enabled }) {
  let lastSaved = null;
  return {
    save() {
      if (!enabled()) return;
      const now = changed();
      for (const name of NOT_STORED) delete now[name];
      // While the probe's level stands, what it set is not the visitor's; once they pick another
      // level or change one of its settings, their mix is kept whole (renderScale=auto included).
      const p = probed();
      if (p && now.quality === p.quality)
        for (const name of probeSettings) if (now[name] === p[name]) delete now[name];
      const text = JSON.stringify(now);
      // Nothing changed and nothing stored: no empty record.
      if (lastSaved === null && text === '{}' && !hasStored()) return;
      if (text !== lastSaved) {
        saveStored(now);
        lastSaved = text;
      }
    },
  };
}
