// Golden images: compare a capture against tests/goldens/NAME.png. A missing reference fails with
// the command that makes it; references are only written when GRASS_UPDATE_GOLDENS=1 (the
// `npm run goldens` script, which runs every engine), never as a side effect of a normal run.
// Browser goldens are per engine: each engine's WebGL and GLSL compiler rasterise thin blades a
// little differently, so the name web-NAME is web-NAME.png in Chromium and web-ENGINE-NAME.png in
// the others (web-firefox-default.png), all held to the same tolerance.
import fs from 'node:fs';
import path from 'node:path';
import { ROOT, engine } from './harness.mjs';
import { readPng, writePng, compare } from './pixels.mjs';
import { bound } from './bounds.mjs';

export const GOLDEN_DIR = path.join(ROOT, 'tests/goldens');

// Tolerances. Both targets draw through Mesa's llvmpipe, which is deterministic on one machine,
// but its code generation follows the CPU's vector width and the driver's version, which moves
// thin, sub-pixel blade edges by a pixel here and there. So: the mean difference must stay small,
// and only a few percent of pixels may differ clearly (largest channel difference > 40 of 255).
export const TOLERANCE = { meanAbs: 4.0, threshold: 40, fractionOver: 0.04 };

// The file name of a golden in the engine the tests run in.
export function goldenName(name) {
  return engine !== 'chromium' && name.startsWith('web-') ? `web-${engine}-${name.slice(4)}` : name;
}

export function checkGolden(name, img, tolerance = TOLERANCE) {
  name = goldenName(name);
  const file = path.join(GOLDEN_DIR, name + '.png');
  if (process.env.GRASS_UPDATE_GOLDENS === '1') {
    fs.mkdirSync(GOLDEN_DIR, { recursive: true });
    writePng(file, img);
    return { updated: true };
  }
  if (!fs.existsSync(file)) throw new Error(`golden image ${file} is missing: run \`npm run goldens\` and review it`);
  const ref = readPng(file);
  const d = compare(img, ref, tolerance.threshold);
  // The actual picture is saved before either bound can fail, so that a failure leaves it to look at.
  const fails = d.meanAbs > tolerance.meanAbs || d.fractionOver > tolerance.fractionOver;
  if (fails) {
    const out = path.join(ROOT, 'build/test-output');
    fs.mkdirSync(out, { recursive: true });
    writePng(path.join(out, name + '.actual.png'), img);
  }
  const detail = fails ? `actual saved in build/test-output/${name}.actual.png` : '';
  bound(`${name}: mean difference against its golden`, d.meanAbs, '<=', tolerance.meanAbs, detail);
  bound(`${name}: share of pixels over the threshold`, d.fractionOver, '<=', tolerance.fractionOver,
        `largest channel difference > ${tolerance.threshold} of 255${detail ? `; ${detail}` : ''}`);
  return d;
}
