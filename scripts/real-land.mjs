// A real land for the tests: the USGS elevation model of the Jacksboro fault in the Cumberland
// Mountains, Tennessee (3 arc-seconds a sample, 403 x 344 samples, 236 to 1,076 m; public domain),
// as matplotlib's sample data ships it in Debian's python-matplotlib-data (scripts/bootstrap.sh
// installs it). Its .npz (a zip of NumPy arrays) is read here and resampled, bilinearly, from its
// samples of 3 arc-seconds (74.5 m east-west, 92.6 m north-south at 36.6 degrees north) to square
// ones, row 0 the north and column 0 the west as the land takes them, then written as a 16-bit
// greyscale PNG with the metres its black and white stand for.
//
//   node scripts/real-land.mjs OUT.png     writes it and prints its heightmapRange and heightmapSize
import fs from 'node:fs';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';
import { encodePng } from './land-png.mjs';

export const JACKSBORO = '/usr/share/matplotlib/mpl-data/sample_data/jacksboro_fault_dem.npz';

// The files of a zip archive (stored or deflated entries), by name.
function unzip(bytes) {
  // The end of central directory record: its signature within the last 64 KiB + 22 bytes.
  let end = -1;
  for (let i = bytes.length - 22; i >= Math.max(0, bytes.length - 65558); i--)
    if (bytes.readUInt32LE(i) === 0x06054b50) { end = i; break; }
  if (end < 0) throw new Error('not a zip archive (no end of central directory)');
  const count = bytes.readUInt16LE(end + 10);
  let at = bytes.readUInt32LE(end + 16);
  const files = {};
  for (let n = 0; n < count; n++) {
    if (bytes.readUInt32LE(at) !== 0x02014b50) throw new Error('a broken zip central directory');
    const method = bytes.readUInt16LE(at + 10), size = bytes.readUInt32LE(at + 20);
    const nameLen = bytes.readUInt16LE(at + 28), extraLen = bytes.readUInt16LE(at + 30), commentLen = bytes.readUInt16LE(at + 32);
    const local = bytes.readUInt32LE(at + 42);
    const name = bytes.toString('utf8', at + 46, at + 46 + nameLen);
    const dataAt = local + 30 + bytes.readUInt16LE(local + 26) + bytes.readUInt16LE(local + 28);
    const raw = bytes.subarray(dataAt, dataAt + size);
    if (method === 0) files[name] = raw;
    else if (method === 8) files[name] = zlib.inflateRawSync(raw);
    else throw new Error(`zip entry ${name}: compression method ${method}`);
    at += 46 + nameLen + extraLen + commentLen;
  }
  return files;
}

// A NumPy .npy array: {shape, values} (little-endian int16, float32 or float64, C order).
function npy(bytes) {
  if (bytes.toString('latin1', 1, 6) !== 'NUMPY') throw new Error('not a .npy array');
  const headerLen = bytes[6] === 1 ? bytes.readUInt16LE(8) : bytes.readUInt32LE(8);
  const start = bytes[6] === 1 ? 10 : 12;
  const header = bytes.toString('latin1', start, start + headerLen);
  const descr = /'descr':\s*'([^']+)'/.exec(header)[1];
  if (/'fortran_order':\s*True/.test(header)) throw new Error('a Fortran-ordered array');
  const shape = /'shape':\s*\(([^)]*)\)/.exec(header)[1].split(',').map((s) => s.trim()).filter(Boolean).map(Number);
  const data = bytes.subarray(start + headerLen);
  const n = shape.reduce((a, b) => a * b, 1);
  const read = { '<i2': [2, (o) => data.readInt16LE(o)], '<f4': [4, (o) => data.readFloatLE(o)], '<f8': [8, (o) => data.readDoubleLE(o)] }[descr];
  if (!read) throw new Error(`a .npy array of ${descr}`);
  const values = new Float64Array(n);
  for (let i = 0; i < n; i++) values[i] = read[1](i * read[0]);
  return { shape, values };
}

// The land: {png, width, height, range: [min, max] metres, size: metres the width spans, spacing}.
export function jacksboro(file = JACKSBORO) {
  const z = unzip(fs.readFileSync(file));
  const elevation = npy(z['elevation.npy']);
  const [rows, cols] = elevation.shape;
  const degrees = npy(z['dx.npy']).values[0];
  const north = npy(z['ymin.npy']).values[0], south = npy(z['ymax.npy']).values[0];  // its row 0 is the north
  const latitude = ((north + south) / 2) * Math.PI / 180;
  const metresPerDegree = 111320;
  const dxMetres = degrees * metresPerDegree * Math.cos(latitude), dzMetres = degrees * metresPerDegree;
  const spacing = dxMetres;  // square samples at the east-west spacing
  const width = cols, height = Math.round(((rows - 1) * dzMetres) / spacing) + 1;
  let lo = Infinity, hi = -Infinity;
  for (const v of elevation.values) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
  const samples = new Array(width * height);
  for (let r = 0; r < height; r++) {
    const f = (r * spacing) / dzMetres, r0 = Math.min(Math.floor(f), rows - 2), t = f - r0;
    for (let c = 0; c < width; c++) {
      const v = elevation.values[r0 * cols + c] * (1 - t) + elevation.values[(r0 + 1) * cols + c] * t;
      samples[r * width + c] = Math.round(((v - lo) / (hi - lo)) * 65535);
    }
  }
  return { png: encodePng({ width, height, depth: 16, channels: 1, samples }), width, height, range: [lo, hi],
    size: (width - 1) * spacing, spacing };
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const out = process.argv[2];
  if (!out) { console.error('usage: node scripts/real-land.mjs OUT.png'); process.exit(2); }
  const land = jacksboro();
  fs.writeFileSync(out, land.png);
  console.log(`${out}: ${land.width} x ${land.height} samples, ${land.spacing.toFixed(2)} m apart; ` +
    `heightmapRange=${land.range.join(',')} heightmapSize=${land.size.toFixed(1)}`);
}
