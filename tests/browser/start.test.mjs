// The progressive start (docs/EMBEDDING.md, "The start"), on the page and in <grass-meadow>: the
// first frame drawn is the start's picture, the sky above and the ground below (no black frame, no
// sky alone); the meadow's own frame follows within 10 s and its blades grow in over a few frames;
// no frame between is blank; `ready` / `load` keep meaning the first frame, and `meadowReady` /
// `meadowready` say when the full meadow is in. Each logged frame is read back in the page
// (startLog=1, the start-log attribute: grass::Meadow::startLogJson).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, openPage } from '../lib/harness.mjs';
import { bound } from '../lib/bounds.mjs';

const env = useBrowser();
const luma = (c) => 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];

// What every start's log must show, whichever door drew it.
function checkLog(name, log) {
  assert.ok(log.length >= 3, `${name}: ${log.length} frames logged`);
  const first = log[0];
  assert.equal(first.kind, 'start', `${name}: the first frame is the start's picture`);
  // The sky above: blue, bright; the ground below: green, darker than the sky, not the sky again.
  bound(`${name}: first frame, sky's blue over its red`, first.top[2] - first.top[0], '>', 25);
  bound(`${name}: first frame, sky's luma`, luma(first.top), '>', 70);
  bound(`${name}: first frame, ground's green over its blue`, first.bottom[1] - first.bottom[2], '>', 25);
  bound(`${name}: first frame, sky's blue over the ground's`, first.top[2] - first.bottom[2], '>', 50);
  // No frame between the first and the meadow is blank or black.
  for (const f of log) {
    bound(`${name}: frame ${f.frame} (${f.kind}), black share`, f.black, '<', 0.01);
    bound(`${name}: frame ${f.frame} (${f.kind}), ground's luma`, luma(f.bottom), '>', 25);
    bound(`${name}: frame ${f.frame} (${f.kind}), sky's luma`, luma(f.top), '>', 70);
  }
  // In order: the start's picture, the blades growing in, the meadow; the growth never goes back.
  const order = { start: 0, growing: 1, meadow: 2 };
  for (let i = 1; i < log.length; ++i) {
    assert.ok(order[log[i].kind] >= order[log[i - 1].kind], `${name}: ${log[i - 1].kind} then ${log[i].kind}`);
    assert.ok(log[i].grow >= log[i - 1].grow, `${name}: grow ${log[i - 1].grow} then ${log[i].grow}`);
  }
  const meadow = log.find((f) => f.kind === 'meadow');
  assert.ok(meadow, `${name}: the meadow came (${log.map((f) => f.kind).join(', ')})`);
  bound(`${name}: the meadow's frame, ms after the start`, meadow.ms, '<', 10000);
  // Grown in, not popped: at least one frame with the blades part grown.
  assert.ok(log.some((f) => f.kind === 'growing' && f.grow > 0 && f.grow < 1),
    `${name}: a frame with the blades part grown (${log.map((f) => f.grow).join(', ')})`);
  // The blades darken the ground's third: the meadow is not the start's picture.
  bound(`${name}: the meadow's ground against the start's, luma change`, Math.abs(luma(meadow.bottom) - luma(first.bottom)), '>', 3);
}

test('the page: the start\'s picture first, then the meadow grows in; ready, then meadowReady', async () => {
  const p = await openPage(env.browser, env.server.url + '?startLog=1', { width: 320, height: 180, wait: false });
  try {
    const { page } = p;
    await page.waitForFunction(() => window.grass && window.grass.ready, null, { timeout: 120000 });
    const order = await page.evaluate(async () => {
      const seen = [];
      window.addEventListener('meadowready', () => seen.push('event'), { once: true });
      await window.grass.ready;
      seen.push('ready');
      await window.grass.meadowReady;
      seen.push('meadowReady');
      await window.grass.frames(4);
      return { seen, timing: window.grass.timing(), stats: window.grass.stats() };
    });
    // (The event may have fired before the listener was added, once the module was up.)
    assert.deepEqual(order.seen.filter((s) => s !== 'event').slice(0, 2), ['ready', 'meadowReady']);
    assert.ok(order.timing.firstFrameMs > 0 && order.timing.meadowMs >= order.timing.firstFrameMs,
      `first frame ${order.timing.firstFrameMs} ms, meadow ${order.timing.meadowMs} ms`);
    bound('page: meadow after the first frame, ms', order.timing.meadowMs - order.timing.firstFrameMs, '<', 10000);
    assert.equal(order.stats.meadowReady, true);
    bound('page: frames of the start\'s picture', order.stats.startFrames, '>=', 1);
    checkLog('page', await page.evaluate(() => window.grass.startLog()));
    assert.deepEqual(p.messages, []);
  } finally {
    await p.close();
  }
});

test('<grass-meadow>: load with the start\'s picture, meadowready with the meadow', async () => {
  const p = await openPage(env.browser, env.server.url + 'examples/embed-web/dynamic.html', { width: 640, height: 360, wait: false });
  try {
    const { page } = p;
    await page.waitForFunction(() => customElements.get('grass-meadow') && document.getElementById('grid'), null, { timeout: 60000 });
    const r = await page.evaluate(() => new Promise((resolve, reject) => {
      document.getElementById('grid').replaceChildren();
      const m = document.createElement('grass-meadow');
      m.setAttribute('start-log', '');
      m.loading = 'eager';
      m.style.cssText = 'width: 320px; height: 180px';
      const seen = [];
      m.addEventListener('load', () => seen.push(['load', m.meadowReady]));
      m.addEventListener('meadowready', async () => {
        seen.push(['meadowready', m.meadowReady]);
        await m.frames(4);
        resolve({ seen, log: m.startLog(), stats: m.stats() });
      });
      m.addEventListener('error', (e) => reject(new Error(e.detail.message)));
      setTimeout(() => reject(new Error(`no meadowready within 120 s (loaded ${m.loaded})`)), 120000);
      document.getElementById('grid').append(m);
    }));
    assert.deepEqual(r.seen, [['load', false], ['meadowready', true]]);
    assert.equal(r.stats.meadowReady, true);
    checkLog('element', r.log);
  } finally {
    await p.close();
  }
});
