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
