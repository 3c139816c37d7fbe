// Helpers shared by the WebDriver engines (Firefox, WebKit).
import fs from 'node:fs';
import path from 'node:path';

// Runs trigger() and waits for the browser to save one new file in `dir`. Browsers write into a
// partial file first, and Firefox may also write under a scratch name and rename it, so a file
// counts as saved only once the folder's new entries (names and sizes) have held still for 300 ms
// with exactly one of them, not partial. Resolves {name, data: Buffer}; the file is removed.
export async function waitForDownload(dir, trigger, { timeout = 60000 } = {}) {
  const listing = () => fs.readdirSync(dir).filter((f) => !f.startsWith('.'));
  const before = new Set(listing());
  const isPartial = (f) => /\.(part|wkdownload|download)$/.test(f);
  // The new entries with their sizes, as one string; an entry renamed or removed mid-listing
  // simply shows up in the next one.
  const snapshot = () => listing().filter((f) => !before.has(f)).map((f) => {
    try { return `${f}:${fs.statSync(path.join(dir, f)).size}`; } catch (e) { if (e.code === 'ENOENT') return null; throw e; }
  }).filter(Boolean).sort().join('/');
  await trigger();
  const t0 = Date.now();
  let last = '';
  let since = Date.now();
  for (;;) {
    const now = snapshot();
    if (now !== last) { last = now; since = Date.now(); }
    const entries = now ? now.split('/') : [];
    if (entries.length === 1 && Date.now() - since >= 300) {
      const [name, size] = [entries[0].slice(0, entries[0].lastIndexOf(':')), Number(entries[0].slice(entries[0].lastIndexOf(':') + 1))];
      if (!isPartial(name) && size > 0) {
        const file = path.join(dir, name);
        try {
          const data = fs.readFileSync(file);
          fs.rmSync(file, { force: true });
          return { name, data };
        } catch (e) {
          if (e.code !== 'ENOENT') throw e;
        }
      }
    }
    if (Date.now() - t0 > timeout) throw new Error(`no download finished in ${dir} within ${timeout} ms (new: ${now || 'none'})`);
    await new Promise((r) => setTimeout(r, 50));
  }
}
