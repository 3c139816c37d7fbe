// Helpers shared by the WebDriver engines (Firefox, WebKit).
import fs from 'node:fs';
import path from 'node:path';

// Runs trigger() and waits for the browser to save one new file in `dir` (the browsers write into
// a partial file first and rename it when done). Resolves {name, data: Buffer}; the file is removed.
export async function waitForDownload(dir, trigger, { timeout = 60000 } = {}) {
  const listing = () => fs.readdirSync(dir).filter((f) => !f.startsWith('.'));
  const before = new Set(listing());
  await trigger();
  const t0 = Date.now();
  for (;;) {
    const fresh = listing().filter((f) => !before.has(f));
    const partial = fresh.some((f) => /\.(part|wkdownload|download)$/.test(f));
    const done = fresh.filter((f) => !/\.(part|wkdownload|download)$/.test(f));
    if (done.length === 1 && !partial) {
      const file = path.join(dir, done[0]);
      // The size settles once the browser has finished writing.
      const size = fs.statSync(file).size;
      await new Promise((r) => setTimeout(r, 100));
      if (size > 0 && fs.statSync(file).size === size) {
        const data = fs.readFileSync(file);
        fs.rmSync(file, { force: true });
        return { name: done[0], data };
      }
    }
    if (Date.now() - t0 > timeout) throw new Error(`no download finished in ${dir} within ${timeout} ms (new: ${fresh.join(', ') || 'none'})`);
    await new Promise((r) => setTimeout(r, 50));
  }
}
