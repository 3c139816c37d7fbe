// Pixel statistics and PNG helpers shared by the browser and native tests.
import fs from 'node:fs';
import { PNG } from 'pngjs';

export function readPng(file) {
  const png = PNG.sync.read(fs.readFileSync(file));
  return { width: png.width, height: png.height, data: png.data };
}

export function writePng(file, img) {
  const png = new PNG({ width: img.width, height: img.height });
  img.data.copy ? img.data.copy(png.data) : png.data.set(img.data);
  fs.writeFileSync(file, PNG.sync.write(png));
}

// Mean colour (0..255 per channel) over a rectangle given in fractions of the image.
export function meanColor(img, { x0 = 0, y0 = 0, x1 = 1, y1 = 1 } = {}) {
  const ax = Math.floor(x0 * img.width), bx = Math.ceil(x1 * img.width);
  const ay = Math.floor(y0 * img.height), by = Math.ceil(y1 * img.height);
  let r = 0, g = 0, b = 0, n = 0;
  for (let y = ay; y < by; ++y)
    for (let x = ax; x < bx; ++x) {
      const i = (y * img.width + x) * 4;
      r += img.data[i]; g += img.data[i + 1]; b += img.data[i + 2]; ++n;
    }
  return { r: r / n, g: g / n, b: b / n, luma: (0.2126 * r + 0.7152 * g + 0.0722 * b) / n };
}

// Standard deviation of luma: a blank or flat frame has almost none.
export function lumaStdDev(img) {
  let s = 0, s2 = 0;
  const n = img.width * img.height;
  for (let i = 0; i < n; ++i) {
    const l = 0.2126 * img.data[i * 4] + 0.7152 * img.data[i * 4 + 1] + 0.0722 * img.data[i * 4 + 2];
    s += l; s2 += l * l;
  }
  const m = s / n;
  return Math.sqrt(Math.max(s2 / n - m * m, 0));
}

// Fraction of pixels in a region whose colour is "grass-like": green more than 25/255 above both
// red and blue. The mossy soil stays below that (measured: 0 % of bare ground, 34 % with 200,000
// blades in the near third of the default view).
export function greenFraction(img, region = {}) {
  const { x0 = 0, y0 = 0, x1 = 1, y1 = 1 } = region;
  let g = 0, n = 0;
  for (let y = Math.floor(y0 * img.height); y < Math.ceil(y1 * img.height); ++y)
    for (let x = Math.floor(x0 * img.width); x < Math.ceil(x1 * img.width); ++x) {
      const i = (y * img.width + x) * 4;
      const [r, gg, b] = [img.data[i], img.data[i + 1], img.data[i + 2]];
      if (gg - Math.max(r, b) > 25) ++g;
      ++n;
    }
  return g / n;
}

// Per-pixel comparison: mean absolute difference (0..255) and the fraction of pixels whose largest
// channel difference exceeds `threshold`.
export function compare(a, b, threshold = 24) {
  if (a.width !== b.width || a.height !== b.height) throw new Error(`size ${a.width}x${a.height} vs ${b.width}x${b.height}`);
  let sum = 0, over = 0;
  const n = a.width * a.height;
  for (let i = 0; i < n; ++i) {
    let m = 0;
    for (let c = 0; c < 3; ++c) {
      const d = Math.abs(a.data[i * 4 + c] - b.data[i * 4 + c]);
      sum += d;
      if (d > m) m = d;
    }
    if (m > threshold) ++over;
  }
  return { meanAbs: sum / (n * 3), fractionOver: over / n };
}

// The fraction of a region's pixels whose largest channel differs from `b`'s by more than
// `threshold` (e.g. where blades cover the bare ground of the same view).
export function differsFraction(a, b, { x0 = 0, y0 = 0, x1 = 1, y1 = 1 } = {}, threshold = 24) {
  if (a.width !== b.width || a.height !== b.height) throw new Error(`size ${a.width}x${a.height} vs ${b.width}x${b.height}`);
  const xa = Math.floor(x0 * a.width), xb = Math.ceil(x1 * a.width);
  const ya = Math.floor(y0 * a.height), yb = Math.ceil(y1 * a.height);
  let over = 0;
  for (let y = ya; y < yb; ++y) {
    for (let x = xa; x < xb; ++x) {
      const i = (y * a.width + x) * 4;
      let m = 0;
      for (let c = 0; c < 3; ++c) m = Math.max(m, Math.abs(a.data[i + c] - b.data[i + c]));
      if (m > threshold) ++over;
    }
  }
  return over / Math.max(1, (xb - xa) * (yb - ya));
}

// High-frequency energy of luma in a region: the mean |4 L(x,y) - L of the 4 neighbours| (a
// discrete Laplacian). Aliased edges, stair steps and dither noise raise it; anti-aliasing lowers it.
export function laplacianEnergy(img, { x0 = 0, y0 = 0, x1 = 1, y1 = 1 } = {}) {
  const L = (x, y) => {
    const i = (y * img.width + x) * 4;
    return 0.2126 * img.data[i] + 0.7152 * img.data[i + 1] + 0.0722 * img.data[i + 2];
  };
  let s = 0, n = 0;
  for (let y = Math.max(1, Math.floor(y0 * img.height)); y < Math.min(img.height - 1, Math.ceil(y1 * img.height)); ++y)
    for (let x = Math.max(1, Math.floor(x0 * img.width)); x < Math.min(img.width - 1, Math.ceil(x1 * img.width)); ++x) {
      s += Math.abs(4 * L(x, y) - L(x - 1, y) - L(x + 1, y) - L(x, y - 1) - L(x, y + 1));
      ++n;
    }
  return s / n;
}

// The image averaged over blocks of `block` x `block` pixels: what is left at low frequencies.
export function blockAverage(img, block) {
  const w = Math.floor(img.width / block), h = Math.floor(img.height / block);
  const data = Buffer.alloc(w * h * 4);
  for (let by = 0; by < h; ++by)
    for (let bx = 0; bx < w; ++bx)
      for (let c = 0; c < 4; ++c) {
        let s = 0;
        for (let y = 0; y < block; ++y)
          for (let x = 0; x < block; ++x) s += img.data[((by * block + y) * img.width + bx * block + x) * 4 + c];
        data[(by * w + bx) * 4 + c] = Math.round(s / (block * block));
      }
  return { width: w, height: h, data };
}

// Fraction of a region's pixels that are a partial blend of two colours `a` and `b` ({r, g, b}):
// the pixel lies within `tolerance` of the segment between them, at a mix of 20..80 %.
export function blendFraction(img, a, b, region = {}, tolerance = 12) {
  const { x0 = 0, y0 = 0, x1 = 1, y1 = 1 } = region;
  const d = [b.r - a.r, b.g - a.g, b.b - a.b];
  const dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  let hits = 0, n = 0;
  for (let y = Math.floor(y0 * img.height); y < Math.ceil(y1 * img.height); ++y)
    for (let x = Math.floor(x0 * img.width); x < Math.ceil(x1 * img.width); ++x) {
      const i = (y * img.width + x) * 4;
      const p = [img.data[i] - a.r, img.data[i + 1] - a.g, img.data[i + 2] - a.b];
      const t = (p[0] * d[0] + p[1] * d[1] + p[2] * d[2]) / dd;
      const off = Math.hypot(p[0] - t * d[0], p[1] - t * d[1], p[2] - t * d[2]);
      if (t > 0.2 && t < 0.8 && off < tolerance) ++hits;
      ++n;
    }
  return hits / n;
}
