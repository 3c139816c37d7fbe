// The land's calls into the module, shared by every door that takes one (<grass-meadow> in
// grass-meadow.js, the WebGL2 entry in grass-webgl.js): a heightmap or a grass map from a file's
// bytes or from numbers, a clearing from a shape. Each takes the module instance (`core`) and its
// string-returning ccall (`call`) and returns the module's answer; the door says it to its user.

// A file's bytes (heightmap="URL", grass-map="URL"), fetched from this origin or another with CORS.
export async function fetchBytes(url) {
  const response = await fetch(new URL(url, document.baseURI), { mode: 'cors', credentials: 'same-origin' });
  if (!response.ok) throw new Error(`the server answered ${response.status}${response.statusText ? ` ${response.statusText}` : ''}`);
  return new Uint8Array(await response.arrayBuffer());
}

// `bytes` copied into the module's heap for `fn(ptr, size)`, freed after. null when there is no room.
function withHeap(core, bytes, heap, fn) {
  const ptr = core.ccall('gm_malloc', 'number', ['number'], [Math.max(bytes.byteLength, 4)]);
  if (!ptr) return null;
  if (heap === 'u8') core.HEAPU8.set(bytes, ptr);
  else core.HEAPF32.set(bytes, ptr >> 2);
  try {
    return fn(ptr);
  } finally {
    core.ccall('gm_free', null, ['number'], [ptr]);
  }
}

// A heightmap file (PNG, 16-bit PNG, raw, .hgt, .asc...; `name` tells its kind): {land} or {error}.
export function heightmapFromBytes(core, call, bytes, name) {
  return withHeap(core, bytes, 'u8', (ptr) => JSON.parse(call('gm_set_heightmap_png', ['number', 'number', 'string'], [ptr, bytes.length, name]))) ??
    { error: `no memory for the file's ${bytes.length} bytes; the land stays as it was` };
}

// A grass map file (a PNG's red: density; green, where there is one: tall): {} or {error}.
export function grassMapFromBytes(core, call, bytes, name) {
  return withHeap(core, bytes, 'u8', (ptr) => JSON.parse(call('gm_set_grass_map_png', ['number', 'number', 'string'], [ptr, bytes.length, name]))) ??
    { error: `no memory for the file's ${bytes.length} bytes; the grass map stays as it was` };
}

// Why `values` (a Float32Array of `what`) cannot fill width x height, or '' when they can.
export function gridProblem(values, width, height, what) {
  if (!(values instanceof Float32Array)) return `the ${what} must be a Float32Array`;
  const w = Number(width), h = Number(height);
  if (!Number.isInteger(w) || !Number.isInteger(h) || w < 2 || h < 2) return `the size ${width} x ${height} is not two whole numbers of at least 2`;
  if (values.length !== w * h) return `${values.length} ${what} do not fill ${w} x ${h} (${w * h})`;
  return '';
}

// Heights in metres, row 0 the north: {land} or {error}.
export function heightmapFromArray(core, call, heights, width, height) {
  return withHeap(core, heights, 'f32', (ptr) => JSON.parse(call('gm_set_heightmap_array', ['number', 'number', 'number'], [ptr, width, height]))) ??
    { error: `no memory for ${heights.byteLength} bytes of heights` };
}

// Densities 0..1, row 0 the north: {} or {error}.
export function grassMapFromArray(core, call, density, width, height) {
  return withHeap(core, density, 'f32', (ptr) => JSON.parse(call('gm_set_grass_map_array', ['number', 'number', 'number', 'number', 'number'],
    [ptr, width, height, 0, 0]))) ?? { error: `no memory for ${density.byteLength} bytes of densities` };
}

const SHAPES = { circle: 0, rect: 1, path: 2 };

// A clearing from {shape: 'circle', x, z, radius}, {shape: 'rect', x, z, width, depth, angle} or
// {shape: 'path', points: [[x, z], ...], width} (each with an optional margin, 0.15 m): the module's
// id, or {error}.
export function addClearing(core, call, shape) {
  if (!shape || typeof shape !== 'object' || !(shape.shape in SHAPES)) return { error: "expected an object whose shape is 'circle', 'rect' or 'path'" };
  const n = (v, d) => (v === undefined ? d : Number(v));
  let ptr = 0, count = 0;
  if (shape.shape === 'path') {
    const pts = Array.isArray(shape.points) ? shape.points : [];
    count = pts.length;
    const flat = new Float64Array(Math.max(count, 1) * 2);
    pts.forEach((p, i) => { flat[i * 2] = Array.isArray(p) ? Number(p[0]) : NaN; flat[i * 2 + 1] = Array.isArray(p) ? Number(p[1]) : NaN; });
    ptr = core.ccall('gm_malloc', 'number', ['number'], [flat.byteLength]);
    core.HEAPF64.set(flat, ptr >> 3);
  }
  const id = core.ccall('gm_add_clearing', 'number', Array(11).fill('number'),
    [SHAPES[shape.shape], n(shape.x, 0), n(shape.z, 0), n(shape.radius, NaN), n(shape.width, shape.shape === 'path' ? 1 : NaN),
      n(shape.depth, NaN), n(shape.angle, 0), n(shape.width, 1), n(shape.margin, 0.15), ptr, count]);
  if (ptr) core.ccall('gm_free', null, ['number'], [ptr]);
  return id ? { id } : { error: `${call('gm_error')}; nothing was cleared` };
}

// Why paintGrass(x, z, radius, density)'s arguments cannot be used, or '' (then it paints).
export function paintGrass(core, x, z, radius, density) {
  const args = [x, z, radius, density].map(Number);
  if (args.some((v) => !Number.isFinite(v)) || args[2] <= 0) return 'expected four numbers, a radius above 0';
  core.ccall('gm_paint_grass', null, ['number', 'number', 'number', 'number'], args);
  return '';
}
