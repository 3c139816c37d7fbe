// The pictures of docs/SKY.md and docs/WEATHER.md, from the web build in headless Chromium at
// 640x360 (probe=false, ui=false, the clock frozen at 1.5 s unless a picture says otherwise), from
// the start view turned where a picture says, every other setting at its default:
//   xvfb-run -a node scripts/pictures.mjs [name ...]     (all of them without names)
// Writes docs/images/<name>.png. Look at them before committing them.
import fs from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';
import { launchBrowser, startServer, openPage, capture, ROOT } from '../tests/lib/harness.mjs';

// name, settings, camera (over the start view), clock, and a frame drawn first (its settings and
// clock: a rain before the picture, whose wetness the picture's clock then dries)
const PICTURES = [
  ['sky-dawn', { timeOfDay: 6.5 }, { yaw: -90 }],
  ['sky-morning', {}, {}],
  ['sky-noon', { timeOfDay: 12, cloudCover: 0 }, {}],
  ['sky-sunset', { timeOfDay: 17.7 }, { yaw: 90 }],
  ['sky-night', { timeOfDay: 0 }, {}],
  ['sky-clouds', { cloudCover: 0.75 }, {}],
  ['sky-red', { timeOfDay: 12, skyColor: '#ff4020' }, {}],
  ['sky-zenith', { timeOfDay: 12 }, { pitch: 89 }],
  ['weather-shadows', { cloudCover: 0.5, windSpeed: 5 }, { x: 232, z: 37, yaw: 90, pitch: -4 }],
  ['weather-shadows-30s', { cloudCover: 0.5, windSpeed: 5 }, { x: 232, z: 37, yaw: 90, pitch: -4 }, 31.5],
  ['weather-dawn-mist', { timeOfDay: 6.6, fog: 0.8, cloudCover: 0.2 }, { yaw: -70, pitch: -2 }],
  ['weather-fog', { fog: 0.6 }, { pitch: -3 }],
  ['weather-twilight', { timeOfDay: 19, cloudCover: 0 }, { yaw: 60, pitch: 25 }],
  ['weather-rain', { rain: 1, windSpeed: 4 }, { pitch: -3 }, 61.5],
  ['weather-shower', { rain: 0.15, windSpeed: 4 }, { pitch: 8 }, 61.5],
  ['weather-after-rain', { cloudCover: 0.2, timeOfDay: 15 }, { yaw: 150, pitch: -10 }, 91.5, [{ rain: 1, cloudCover: 0.2, timeOfDay: 15 }, 61.5]],
  ['season-spring', { dayOfYear: 110, cloudCover: 0 }, {}],
  ['season-summer', { dayOfYear: 165, cloudCover: 0 }, {}],
  ['season-late-summer', { dayOfYear: 230, cloudCover: 0 }, {}],
  ['season-autumn', { dayOfYear: 295, cloudCover: 0 }, {}],
  ['season-winter', { dayOfYear: 15, cloudCover: 0 }, {}],
];

const wanted = process.argv.slice(2);
const unknown = wanted.filter((w) => !PICTURES.some(([name]) => name === w));
if (unknown.length) {
  console.error(`[pictures] no picture called ${unknown.join(', ')}; there are: ${PICTURES.map(([n]) => n).join(' ')}`);
  process.exit(2);
}
const browser = await launchBrowser();
const server = await startServer('/');
const p = await openPage(browser, `${server.url}?probe=false&time=1.5&ui=false`, { width: 640, height: 360 });
try {
  const start = await p.page.evaluate(() => window.grass.camera());
  // The defaults less the sun's pitch and yaw, which the clock sets.
  const defaults = await p.page.evaluate(() => window.grass.defaults());
  delete defaults.lightPitch;
  delete defaults.lightYaw;
  for (const [name, settings, camera, time = 1.5, before = null] of PICTURES) {
    if (wanted.length && !wanted.includes(name)) continue;
    // The clock back at 0 without rain first: the meadow's wetness starts over, dry.
    const steps = [...(before ? [[before[0], before[1]]] : []), [settings, time]];
    await p.page.evaluate(async ({ steps, camera }) => {
      window.grass.set({ rain: 0 });
      window.grass.freeze(0);
      await window.grass.frames(1);
      for (const [all, time] of steps) {
        window.grass.set(all);
        window.grass.camera(camera);
        window.grass.freeze(time);
        await window.grass.frames(4);
      }
    }, { steps: steps.map(([s, t]) => [{ ...defaults, ui: false, ...s }, t]), camera: { ...start, ...camera } });
    const img = await capture(p.page);
    const png = new PNG({ width: img.width, height: img.height });
    img.data.copy(png.data);
    const out = path.join(ROOT, 'docs/images', `${name}.png`);
    fs.writeFileSync(out, PNG.sync.write(png));
    console.log(`[pictures] ${path.relative(ROOT, out)}`);
  }
  if (p.messages.length) console.log(`[pictures] the page said:\n${p.messages.join('\n')}`);
} finally {
  await p.close();
  await browser.close();
  await server.close();
}
