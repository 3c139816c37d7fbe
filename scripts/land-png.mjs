// Heightmap PNGs made by code: a small PNG encoder (8 or 16 bits a channel, grey, grey + alpha, RGB,
// RGBA; node's zlib for the deflate) and the example land, a valley between mountains, as a 16-bit
// greyscale PNG. The tests make their ramps and hostile files with the same encoder.
//
//   node scripts/land-png.mjs OUT.png [size]     writes the example valley (size x size samples)
import fs from 'node:fs';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';

const CRC_TABLE = (() => {
  const t = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    t[n] = c >>> 0;
  }
  return t;
})();

function crc32(bytes) {
  let c = 0xffffffff;
  for (const b of bytes) c = CRC_TABLE[(c ^ b) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

function chunk(type, data) {
  const out = Buffer.alloc(12 + data.length);
  out.writeUInt32BE(data.length, 0);
  out.write(type, 4, 'latin1');
  Buffer.from(data).copy(out, 8);
  out.writeUInt32BE(crc32(out.subarray(4, 8 + data.length)), 8 + data.length);
  return out;
}

const COLOUR_TYPE = { 1: 0, 2: 4, 3: 2, 4: 6 };

// samples: width * height * channels values, row 0 at the top, each 0..255 (depth 8) or 0..65535
// (depth 16).
export function encodePng({ width, height, depth = 16, channels = 1, samples }) {
  if (!COLOUR_TYPE.hasOwnProperty(channels)) throw new Error(`encodePng: ${channels} channels`);
  if (samples.length !== width * height * channels) throw new Error(`encodePng: ${samples.length} samples for ${width} x ${height} x ${channels}`);
  const bytesPer = depth / 8;
  const stride = width * channels * bytesPer;
  const raw = Buffer.alloc((stride + 1) * height);
  for (let y = 0; y < height; y++) {
    raw[y * (stride + 1)] = 0;  // filter: none
    for (let i = 0; i < width * channels; i++) {
      const v = Math.max(0, Math.min(depth === 16 ? 65535 : 255, Math.round(samples[y * width * channels + i])));
      const at = y * (stride + 1) + 1 + i * bytesPer;
      if (depth === 16) raw.writeUInt16BE(v, at);
      else raw[at] = v;
    }
  }
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(width, 0);
  ihdr.writeUInt32BE(height, 4);
  ihdr[8] = depth;
  ihdr[9] = COLOUR_TYPE[channels];
  return Buffer.concat([Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]), chunk('IHDR', ihdr),
    chunk('IDAT', zlib.deflateSync(raw)), chunk('IEND', Buffer.alloc(0))]);
}

// Terrain-RGB's and Terrarium's bytes for a height in metres.
export function terrainRgb(h) {
  const v = Math.round((h + 10000) * 10);
  return [(v >> 16) & 255, (v >> 8) & 255, v & 255];
}
export function terrarium(h) {
  const v = h + 32768;
  const r = Math.floor(v / 256), g = Math.floor(v - r * 256), b = Math.round((v - r * 256 - g) * 256);
  return [r, g, Math.min(b, 255)];
}

// A smooth value noise in [-1, 1] (hash of the lattice, quintic fade), for the example land.
function noise(x, y, seed) {
  const hash = (i, j) => {
    let h = (i * 374761393 + j * 668265263 + seed * 2147483647) | 0;
    h = Math.imul(h ^ (h >>> 13), 1274126177);
    return ((h ^ (h >>> 16)) >>> 0) / 4294967295 * 2 - 1;
  };
  const i = Math.floor(x), j = Math.floor(y), fx = x - i, fy = y - j;
  const f = (t) => t * t * t * (t * (t * 6 - 15) + 10);
  const u = f(fx), v = f(fy);
  const a = hash(i, j), b = hash(i + 1, j), c = hash(i, j + 1), d = hash(i + 1, j + 1);
  return a + (b - a) * u + (c - a) * v + (a - b - c + d) * u * v;
}

// The example land: a valley running north to south between two ridges, a saddle at its northern
// end, a basin to the south, mountains to 1,850 m on either side. Heights 0..1 (of the range
// the page gives it: 300..2150 m).
export function valley(size) {
  const out = new Float64Array(size * size);
  for (let y = 0; y < size; y++)
    for (let x = 0; x < size; x++) {
      const u = x / (size - 1) * 2 - 1, v = y / (size - 1) * 2 - 1;  // -1..1, v -1 at the top (north)
      let fbm = 0, amp = 0.5, freq = 3;
      for (let o = 0; o < 6; o++) {
        fbm += amp * noise(u * freq, v * freq, 11 + o);
        amp *= 0.5;
        freq *= 2.03;
      }
      const across = Math.abs(u + 0.12 * Math.sin(v * 2.4));  // the valley winds a little
      const walls = Math.pow(Math.min(across / 0.75, 1), 1.6);
      const basin = Math.max(0, 1 - Math.hypot(u * 1.4, (v - 0.55) * 2.2));  // the southern basin
      let h = 0.06 + 0.62 * walls + 0.22 * (fbm + 0.5) * (0.3 + walls) - 0.05 * basin;
      h += 0.08 * Math.max(0, 1 - Math.hypot(u * 3, (v + 0.8) * 3));  // the saddle
      out[y * size + x] = Math.max(0, Math.min(1, h));
    }
  return out;
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const file = process.argv[2];
  const size = Number(process.argv[3] || 513);
  if (!file || !Number.isInteger(size) || size < 2) {
    console.error('usage: node scripts/land-png.mjs OUT.png [size]');
    process.exit(2);
  }
  const h = valley(size);
  fs.writeFileSync(file, encodePng({ width: size, height: size, depth: 16, channels: 1, samples: Array.from(h, (v) => v * 65535) }));
  console.log(`[land] ${file}: ${size} x ${size}, 16-bit greyscale`);
}
