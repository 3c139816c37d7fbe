// scratch: node tests/tmp-shot.mjs out.png 'query' 'camera json' time
import fs from 'node:fs';
import { PNG } from 'pngjs';
import { launchBrowser, startServer, openPage, capture } from './lib/harness.mjs';
const [out, q, cam, time = '1.5', w = '320', h = '180'] = process.argv.slice(2);
const browser = await launchBrowser(); const server = await startServer('/');
const p = await openPage(browser, `${server.url}?probe=false&time=${time}&ui=false&${q}`, { width: +w, height: +h });
if (cam) await p.page.evaluate((c) => window.grass.camera(c), JSON.parse(cam));
await p.page.evaluate(() => window.grass.frames(3));
const img = await capture(p.page);
const png = new PNG({ width: img.width, height: img.height }); img.data.copy(png.data); fs.writeFileSync(out, PNG.sync.write(png));
console.log(p.messages); await p.close(); await browser.close(); await server.close();
