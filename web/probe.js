// The start-up probe: picks the starting quality level on a first visit. It times `high` (each frame
// drawn and waited for), steps down a level at a time while frames take more than the budget, or
// tries `ultra` when they take less than half of it, then turns renderScale=auto on. A slow machine
// so keeps a dense meadow and gives up resolution and shadow detail instead of blades.
export const PROBE_SETTINGS = ['quality', 'renderScale', 'bladeCount', 'shadowMapSize', 'shadowCascades', 'antiAliasing',
  'contactShadows'];

// `grass`: window.grass; `call(name, types, args)`: the module's C functions; `frameCount()`: the
// frames drawn so far; `fakeMs`: every frame read as taking this long (tests), or null;
// `onSet()`: called after each level the probe sets (what it set is not stored as the visitor's).
// Resolves {ran, reason?, quality?, medianMs?, frames?, bladeCount?, tried?}.
export async function runProbe({ grass, call, frameCount, fakeMs, onSet }) {
  if (document.hidden) return { ran: false, reason: 'hidden' };
  const budgetMs = 12;  // of a 16.7 ms frame: the rest for the browser and the compositor

  // The median cost of the next frames: about `count`, on a slow machine at least 3, within `maxMs`
  // at most (then at least `least`). Milliseconds, or null.
  async function measureFrames(count, maxMs, least, warm) {
    await grass.frames(warm);  // shaders compiled, buffers uploaded (after a change of level too)
    call('grass_probe', ['number'], [1]);
    const start = performance.now();
    const first = frameCount();
    const enough = () => {
      const n = frameCount() - first, t = performance.now() - start;
      return n >= count || (n >= 3 && t > maxMs / 4) || t > maxMs;
    };
    while (!enough()) await grass.frames(1);
    const times = JSON.parse(call('grass_probe', ['number'], [0])).filter(Number.isFinite).sort((a, b) => a - b);
    if (times.length < least) return null;
    return { medianMs: fakeMs ?? times[Math.floor(times.length / 2)], frames: times.length };
  }

  const names = grass.qualityLevels().map((l) => l.name);
  let index = names.indexOf('high');
  const tried = [];
  let setByProbe = grass.settings();
  // Sets a level (at its fixed scale while measuring), unless the visitor changed a setting meanwhile.
  const apply = (patch) => {
    const now = grass.settings();
    if (PROBE_SETTINGS.some((n) => JSON.stringify(now[n]) !== JSON.stringify(setByProbe[n]))) return false;
    setByProbe = grass.set(patch);
    onSet();
    return true;
  };
  const measure = async (i, count, maxMs, least, warm) => {
    if (names[i] !== grass.settings().quality && !apply({ quality: names[i] })) return null;
    const m = await measureFrames(count, maxMs, least, warm);
    if (m) tried.push({ quality: names[i], medianMs: m.medianMs, frames: m.frames });
    return m;
  };
  // A slow machine may draw only a frame or two of a level in its time: enough to compare levels.
  const first = await measure(index, 20, 6000, 1, 3);
  if (!first) return { ran: false, reason: 'too few frames' };
  let medianMs = first.medianMs;
  if (medianMs > budgetMs) {
    while (index > 0 && medianMs > budgetMs) {
      const m = await measure(index - 1, 10, 4000, 1, 2);
      if (!m) break;
      index -= 1;
      medianMs = m.medianMs;
    }
  } else if (medianMs < budgetMs / 2 && index + 1 < names.length) {
    const m = await measure(index + 1, 10, 4000, 1, 2);
    if (m && m.medianMs <= budgetMs) {
      index += 1;
      medianMs = m.medianMs;
    }
  }
  const quality = names[index];
  if (!apply({ quality, renderScale: 'auto' })) return { ran: true, reason: 'changed by the visitor', tried };
  return { ran: true, quality, medianMs, frames: first.frames, bladeCount: setByProbe.bladeCount, tried };
}
