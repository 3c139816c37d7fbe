// <grass-meadow> (web/grass-meadow.js) in pages that are not the project's: the article example with
// two meadows of different attributes, attributes and properties in step and changed at run time,
// a bad attribute, lazy start below the fold, no frame out of view, four in view at once, twelve
// added and removed in turn, no global names, a browser without WebGL2, and a lost context (restored,
// dropped for good, twice in a row, while loading). In every engine.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, openPage, engine } from '../lib/harness.mjs';
import { differsFraction, greenFraction, lumaStdDev, meanColor } from '../lib/pixels.mjs';
import { bound, steppedSeconds } from '../lib/bounds.mjs';

const env = useBrowser();
const ARTICLE = 'examples/embed-web/article.html';
const DYNAMIC = 'examples/embed-web/dynamic.html';

// The element's capture as {width, height, data: Buffer}.
async function shot(page, selector) {
  const r = await page.evaluate(async (sel) => {
    const c = await document.querySelector(sel).capture();
    let s = '';
    for (let i = 0; i < c.data.length; i += 0x8000) s += String.fromCharCode.apply(null, c.data.subarray(i, i + 0x8000));
    return { width: c.width, height: c.height, b64: btoa(s) };
  }, selector);
  return { width: r.width, height: r.height, data: Buffer.from(r.b64, 'base64') };
}
const loaded = (page, selector, timeout = 120000) =>
  page.waitForFunction((sel) => document.querySelector(sel)?.loaded === true, selector, { timeout });
// A page of the example's origin with nothing on it but what the test adds (dynamic.html's own
// two meadows removed).
async function emptyPage(url, options = {}) {
  const p = await openPage(env.browser, url + DYNAMIC, { width: 640, height: 360, wait: false, ...options });
  await p.page.waitForFunction(() => customElements.get('grass-meadow') && document.getElementById('grid'), null, { timeout: 60000 });
  await p.page.evaluate(() => { document.getElementById('grid').replaceChildren(); });
  return p;
}
// In the page: window.__within(promise, meadow, what, ms) waits at most ms (120 s unless told), and
// fails with the meadow's state (loaded, frame, canvases put in where the test counts them, the
// message in its box) rather than holding the test until the driver's script timeout.
const defineWithin = (page) => page.evaluate(() => {
  window.__within = (promise, m, what, ms = 120000) => Promise.race([promise, new Promise((_, reject) => setTimeout(() => {
    reject(new Error(`${m.id}: ${what} within ${ms / 1000} s (loaded ${m.loaded}, frame ${m.stats().frame}, ` +
      `${m.canvasesAt ? `${m.canvasesAt.length} canvases put in, ` : ''}` +
      `${m.parentElement ? m.parentElement.children.length : 0} in its parent, ` +
      `shows "${m.shadowRoot.querySelector('.message').textContent.slice(0, 160)}")`));
  }, ms))]);
});
const noWarnings = (messages) => assert.deepEqual(messages.filter((m) => !/favicon/.test(m)), []);

test('two meadows beside an article: each its own attributes and picture; the one below the fold starts only when near', async () => {
  const p = await openPage(env.browser, env.server.url + ARTICLE, { width: 640, height: 360, wait: false });
  try {
    const { page } = p;
    await loaded(page, '#header');
    await page.evaluate(() => document.getElementById('header').frames(3));
    // Lazy: the second meadow lies over a screen below the viewport: no module, no frame yet.
    const dawn = await page.evaluate(() => {
      const d = document.getElementById('dawn');
      return { loaded: d.loaded, frame: d.stats().frame, memory: d.memory(), top: d.getBoundingClientRect().top, vh: innerHeight };
    });
    bound('lazy meadow: its top, in viewport heights below the top', dawn.top / dawn.vh, '>', 2.2);
    assert.equal(dawn.loaded, false);
    assert.equal(dawn.frame, 0);
    assert.equal(dawn.memory, null, 'no module instance before it comes near');
    const header = await shot(page, '#header');
    await page.evaluate(() => document.getElementById('dawn').scrollIntoView({ block: 'center' }));
    await loaded(page, '#dawn');
    const after = await page.evaluate(async () => {
      const h = document.getElementById('header'), d = document.getElementById('dawn');
      await d.frames(3);
      const a = h.stats().frame;
      await d.frames(8);
      return { header: [a, h.stats().frame], dawnFrames: d.stats().frame, seed: [h.seed, d.seed],
        tod: [h.timeOfDay, d.timeOfDay], controls: [h.controls, d.controls], camera: d.camera(), bladesDrawn: d.stats().bladesDrawn };
    });
    // Out of view, the header draws nothing at all while the other draws 8 frames.
    bound('header out of view: frames drawn while the other drew 8', after.header[1] - after.header[0], '==', 0);
    assert.deepEqual(after.seed, [1337, 4242]);
    assert.deepEqual(after.tod, [17.5, 6.6]);
    assert.deepEqual(after.controls, ['none', 'walk']);
    // camera="12,-30,200,-4": x, z, yaw, pitch (the height follows the ground).
    bound('camera attribute: x', Math.abs(after.camera.x - 12), '<', 0.01);
    bound('camera attribute: z', Math.abs(after.camera.z + 30), '<', 0.01);
    bound('camera attribute: yaw (deg, modulo 360)', Math.abs((((after.camera.yaw - 200) % 360) + 540) % 360 - 180), '<', 0.01);
    const dawnShot = await shot(page, '#dawn');
    for (const [name, img] of [['header', header], ['dawn', dawnShot]]) {
      bound(`${name}: luma standard deviation (not blank)`, lumaStdDev(img), '>', 10);
      const sky = meanColor(img, { y0: 0, y1: 0.12 });
      bound(`${name}: the sky, blue over red`, sky.b, '>', sky.r);
    }
    // Different attributes, different pictures: the late afternoon's sky against dawn's.
    const a = meanColor(header, { y0: 0, y1: 0.3 }), b = meanColor(dawnShot, { y0: 0, y1: 0.3 });
    // Grass, not bare ground: the afternoon's lower third was 8 % grass-green, and 1.5 % since the
    // meter takes in the glow of the low sun (a darker golden hour, seen in a CI run); bare ground's
    // is 0 at every hour (measured with blade-count 0). Dawn's low light leaves no pixel
    // grass-green, so there the meadow's own count of blades in view says it.
    bound('header: grass-green share of the lower third', greenFraction(header, { y0: 0.67 }), '>', 0.004);
    bound('dawn: blades in view', after.bladesDrawn, '>', 5000);
    bound('two meadows: sky colour difference', Math.abs(a.r - b.r) + Math.abs(a.g - b.g) + Math.abs(a.b - b.b), '>', 6);
    noWarnings(p.messages);
  } finally {
    await p.close();
  }
});

test('attributes and properties stay in step, change the picture at run time, and a bad value warns and keeps the last', async () => {
  const p = await emptyPage(env.server.url);
  try {
    const { page } = p;
    await page.evaluate(() => {
      const m = document.createElement('grass-meadow');
      m.id = 'm';
      m.setAttribute('time-of-day', '12');
      m.setAttribute('blade-count', '60000');
      m.setAttribute('wind-speed', '0');
      m.setAttribute('loading', 'eager');
      m.style.cssText = 'width: 480px; height: 270px';
      document.getElementById('grid').append(m);
    });
    await loaded(page, '#m');
    const r = await page.evaluate(async () => {
      const m = document.getElementById('m');
      m.freeze(1);
      await m.frames(2);
      const first = { tod: m.timeOfDay, blades: m.bladeCount, wind: m.windSpeed, settings: m.settings().timeOfDay };
      m.timeOfDay = 19.25;                     // property -> attribute
      const attr = m.getAttribute('time-of-day');
      m.setAttribute('cloud-cover', '0.8');    // attribute -> property
      await m.frames(2);
      return { first, attr, tod: m.timeOfDay, cloud: m.cloudCover, size: [m.stats().width, m.stats().height] };
    });
    assert.deepEqual(r.first, { tod: 12, blades: 60000, wind: 0, settings: 12 });
    assert.equal(r.attr, '19.25');
    assert.equal(r.tod, 19.25);
    assert.equal(r.cloud, 0.8);
    // Sized by its CSS box (and the device pixel ratio, 1 here).
    assert.deepEqual(r.size, [480, 270]);
    const dusk = await shot(page, '#m');
    await page.evaluate(async () => {
      const m = document.getElementById('m');
      m.timeOfDay = 12;
      m.cloudCover = 0;
      await m.frames(2);
    });
    const noon = await shot(page, '#m');
    // Measured: most of the picture changes between noon and an overcast dusk.
    bound('time-of-day and cloud-cover at run time: share of pixels changed', differsFraction(noon, dusk), '>', 0.3);
    bound('noon against dusk: brighter', meanColor(noon).luma, '>', meanColor(dusk).luma + 10);

    // A bad value: a warning naming the element, the attribute and the value; the last value stays.
    const before = p.messages.length;
    const bad = await page.evaluate(() => {
      const m = document.getElementById('m');
      m.setAttribute('time-of-day', 'noon');
      m.setAttribute('controls', 'fly');
      return { tod: m.timeOfDay, controls: m.controls };
    });
    assert.equal(bad.tod, 12);
    assert.equal(bad.controls, 'none');
    const warned = p.messages.slice(before);
    assert.equal(warned.length, 2, warned.join('\n'));
    assert.match(warned[0], /<grass-meadow id="m">.*time-of-day="noon".*\(unchanged\)/);
    assert.match(warned[1], /<grass-meadow id="m">.*controls="fly"/);
    // An out-of-range value is clamped, with a warning that says so.
    const clamped = await page.evaluate(() => {
      const m = document.getElementById('m');
      m.setAttribute('cloud-cover', '7');
      return m.cloudCover;
    });
    assert.equal(clamped, 1);
    assert.equal(p.messages.length, before + 3);
    assert.match(p.messages[before + 2], /cloud-cover="7"/);
    // set() takes camelCase names, as the page's window.grass does.
    const viaSet = await page.evaluate(() => document.getElementById('m').set({ seed: 99, windSpeed: 2 }));
    assert.equal(viaSet.seed, 99);
    assert.equal(viaSet.windSpeed, 2);
    assert.equal(await page.evaluate(() => document.getElementById('m').getAttribute('seed')), '99');
  } finally {
    await p.close();
  }
});

test('four in view at once each draw their own meadow; twelve added and removed in turn leave no context warning', async () => {
  const p = await emptyPage(env.server.url, { width: 640, height: 400 });
  try {
    const { page } = p;
    const four = await page.evaluate(async () => {
      const grid = document.getElementById('grid');
      grid.style.cssText = 'position: fixed; left: 0; top: 0; margin: 0; display: grid; grid-template-columns: 300px 300px; gap: 4px; z-index: 1';
      const els = [6.5, 10, 14, 18].map((hour, i) => {
        const m = document.createElement('grass-meadow');
        m.id = `q${i}`;
        m.timeOfDay = hour;
        m.bladeCount = 40000;
        m.loading = 'eager';
        m.style.cssText = 'width: 300px; height: 160px';
        grid.append(m);
        return m;
      });
      await Promise.all(els.map((m) => new Promise((res) => (m.loaded ? res() : m.addEventListener('load', res, { once: true })))));
      // All loaded: the frames each draws while the first draws 6 (each element asks for its own
      // animation frames, and the browser runs all four in the same ones). The count at the end
      // alone could not fail: frames(n) resolves only after n frames, so a meadow that stopped
      // would time the test out rather than fail it.
      const before = els.map((m) => m.stats().frame);
      await els[0].frames(6);
      return els.map((m, i) => ({ drawn: m.stats().frame - before[i], tod: m.timeOfDay }));
    });
    // Measured 5 or 6 for each in Chromium, Firefox and WebKit, with one core kept busy (the
    // first's frames(6) resolves in its own frame, before the others have drawn theirs). A meadow
    // that stops drawing: 0.
    for (const [i, m] of four.entries()) {
      bound(`four at once: frames drawn by meadow ${i} while the first drew 6`, m.drawn, '>=', 3);
    }
    const shots = [];
    for (let i = 0; i < 4; ++i) shots.push(await shot(page, `#q${i}`));
    for (let i = 0; i < 4; ++i) bound(`four at once: meadow ${i} not blank`, lumaStdDev(shots[i]), '>', 8);
    // Each its own hour: dawn, morning, afternoon, evening skies differ from one another.
    for (let i = 0; i < 3; ++i) {
      const a = meanColor(shots[i], { y0: 0, y1: 0.3 }), b = meanColor(shots[i + 1], { y0: 0, y1: 0.3 });
      bound(`four at once: sky of meadow ${i} against ${i + 1}`, Math.abs(a.r - b.r) + Math.abs(a.g - b.g) + Math.abs(a.b - b.b), '>', 3);
    }
    // Twelve in turn: each added, drawn, then the one before it removed.
    await defineWithin(page);
    const turn = await page.evaluate(async () => {
      const grid = document.getElementById('grid');
      grid.replaceChildren();
      let last = null;
      const firstFrames = [];
      const within = window.__within;
      for (let i = 0; i < 12; ++i) {
        const m = document.createElement('grass-meadow');
        m.id = `t${i}`;
        m.seed = 100 + i;
        m.bladeCount = 40000;
        m.loading = 'eager';
        m.style.cssText = 'width: 320px; height: 180px';
        grid.append(m);
        await within(new Promise((res, rej) => {
          m.addEventListener('load', res, { once: true });
          m.addEventListener('error', (e) => rej(new Error(e.detail.message)), { once: true });
        }), m, 'no load');
        await within(m.frames(2), m, 'not 2 frames');
        firstFrames.push(m.stats().frame);
        if (last) last.remove();
        last = m;
      }
      const f0 = last.stats().frame;
      await within(last.frames(5), last, 'not 5 frames');
      return { firstFrames, drawing: last.stats().frame - f0, left: grid.children.length };
    });
    assert.equal(turn.left, 1);
    for (const [i, f] of turn.firstFrames.entries()) bound(`twelve in turn: frames drawn by meadow ${i}`, f, '>=', 2);
    bound('twelve in turn: the last one still drawing (frames over 5 waited)', turn.drawing, '>=', 5);
    const last = await shot(page, '#t11');
    bound('twelve in turn: the last one not blank', lumaStdDev(last), '>', 8);
    // Measured 5 %; bare ground (blade-count 0) 0.
    bound('twelve in turn: the last one, grass-green share of the lower third', greenFraction(last, { y0: 0.67 }), '>', 0.01);
    // No 'Too many active WebGL contexts' (Chromium's warning as contexts are dropped) nor any other.
    noWarnings(p.messages);
  } finally {
    await p.close();
  }
});

test('a good guest: no global names, the wheel scrolls the page, keys only while focused', async () => {
  // The window's own names before any script of the page has run.
  const init = () => { window.__namesBefore = Object.getOwnPropertyNames(window); };
  const p = await emptyPage(env.server.url, { init });
  try {
    const { page } = p;
    const r = await page.evaluate(async () => {
      const grid = document.getElementById('grid');
      const spacer = document.createElement('div');
      spacer.style.height = '2000px';
      const m = document.createElement('grass-meadow');
      m.id = 'g';
      m.controls = 'walk';
      m.loading = 'eager';
      m.bladeCount = 30000;
      m.style.cssText = 'width: 400px; height: 220px';
      grid.append(m, spacer);
      await new Promise((res) => m.addEventListener('load', res, { once: true }));
      await m.frames(2);
      const before = new Set(window.__namesBefore);
      // Less the bindings Firefox's driver (puppeteer) adds to every page it queries.
      const added = Object.getOwnPropertyNames(window).filter((n) => !before.has(n) && n !== '__namesBefore' && !/^__ariaQuerySelector/.test(n));
      const box = m.getBoundingClientRect();
      return { added, box: { x: box.x + box.width / 2, y: box.y + box.height / 2 }, stored: localStorage.length + sessionStorage.length };
    });
    assert.deepEqual(r.added, [], 'names the element left on window');
    assert.equal(r.stored, 0, 'nothing stored');
    // A wheel over the meadow scrolls the page.
    await page.mouse.move(r.box.x, r.box.y);
    await page.mouse.wheel(0, 300);
    await page.waitForFunction(() => scrollY > 0, null, { timeout: 10000 });
    const scrolled = await page.evaluate(() => scrollY);
    bound('wheel over the meadow: page scrolled (px)', scrolled, '>', 50);
    await page.evaluate(() => scrollTo(0, 0));
    // Keys without focus: nothing walks; focused (walk controls): W walks.
    const cam0 = await page.evaluate(() => document.getElementById('g').camera());
    await page.keyboard.down('KeyW');
    await page.evaluate(() => document.getElementById('g').frames(6));
    await page.keyboard.up('KeyW');
    const cam1 = await page.evaluate(() => document.getElementById('g').camera());
    bound('W without focus: metres walked', Math.hypot(cam1.x - cam0.x, cam1.z - cam0.z), '<', 1e-6);
    await page.evaluate(() => document.getElementById('g').focus());
    await page.keyboard.down('KeyW');
    // As the page's W test (scene.test.mjs): the key is down from the frame before the timed ones
    // on, and the camera and the frames' times are read in one call at each end, so the metres
    // belong to exactly the frames timed. A speed, not a distance: the metres grow with the frames'
    // wall time (1.0 to 3.9 m over 6 frames in five runs of each engine, beside other work).
    await page.evaluate(() => document.getElementById('g').frames(1));
    const w = await page.evaluate(async () => {
      const g = document.getElementById('g');
      g.frameTimes();
      const a = g.camera();
      await g.frames(6);
      return { a, b: g.camera(), times: g.frameTimes() };
    });
    await page.keyboard.up('KeyW');
    // Each step clamped to 0.25 s, as the element clamps it; the walk is Walker::kWalkSpeed (4 m/s)
    // times each step, so the ratio is 1 but for rounding. Keys that do not reach a focused
    // element give 0; a run (3x) lands outside.
    const seconds = steppedSeconds(w.times);
    const metres = Math.hypot(w.b.x - w.a.x, w.b.z - w.a.z);
    const detail = `${metres.toFixed(3)} m in ${seconds.toFixed(3)} s over ${w.times.length} frames`;
    bound('W with focus: frames timed', w.times.length, '==', 6, detail);
    bound('W with focus: walking speed over the documented (low)', metres / seconds / 4, '>', 0.9, detail);
    bound('W with focus: walking speed over the documented (high)', metres / seconds / 4, '<', 1.1, detail);
    noWarnings(p.messages);
  } finally {
    await p.close();
  }
});

test('without WebGL2 the meadow says so in its own box and fires error; the page goes on', async () => {
  const init = () => {
    delete window.WebGL2RenderingContext;
    const get = HTMLCanvasElement.prototype.getContext;
    HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
      return type === 'webgl2' ? null : get.call(this, type, ...rest);
    };
  };
  const p = await emptyPage(env.server.url, { init });
  try {
    const r = await p.page.evaluate(async () => {
      const m = document.createElement('grass-meadow');
      m.loading = 'eager';
      const error = new Promise((res) => m.addEventListener('error', (e) => res(e.detail.message), { once: true }));
      document.getElementById('grid').append(m);
      const message = await error;
      const box = m.shadowRoot.querySelector('.message');
      // The rest of the page still works: its script adds another element and its buttons run.
      document.getElementById('add').click();
      return { message, shown: !box.hidden, text: box.textContent, loaded: m.loaded,
        count: document.getElementById('grid').children.length };
    });
    assert.match(r.message, /WebGL2/);
    assert.equal(r.shown, true);
    assert.match(r.text, /WebGL2/);
    assert.equal(r.loaded, false);
    assert.equal(r.count, 2);
    // Each element warns once, naming itself; nothing else.
    const other = p.messages.filter((m) => !/grass-meadow.*WebGL2/.test(m) && !/favicon/.test(m));
    assert.deepEqual(other, []);
  } finally {
    await p.close();
  }
});

test('the element lists every setting the meadow has', { skip: engine !== 'chromium' ? 'one engine suffices: the list is the module\'s' : false }, async () => {
  const p = await emptyPage(env.server.url);
  try {
    const r = await p.page.evaluate(async () => {
      const { SETTINGS } = await import('/grass-meadow.js');
      const m = document.createElement('grass-meadow');
      m.loading = 'eager';
      m.bladeCount = 20000;
      document.getElementById('grid').append(m);
      await new Promise((res) => m.addEventListener('load', res, { once: true }));
      const defaults = m.defaults();
      const typeOf = (v) => (typeof v === 'string' ? 'string' : typeof v);
      return { listed: Object.keys(SETTINGS).sort(), module: Object.keys(defaults).sort(),
        wrongType: Object.keys(defaults).filter((k) => SETTINGS[k] && !SETTINGS[k][0].split('|').includes(typeOf(defaults[k]))) };
    });
    assert.deepEqual(r.listed, r.module);
    assert.deepEqual(r.wrongType, []);
  } finally {
    await p.close();
  }
});

test('more meadows than the browser keeps contexts: one dropped out of view starts again when scrolled back', async () => {
  const p = await emptyPage(env.server.url, { width: 640, height: 360 });
  try {
    const { page } = p;
    // Eighteen in a column, each added once the one before has drawn; Chromium keeps 16 WebGL
    // contexts and drops the oldest (measured: the 17th drops the first, the 18th the second).
    const r = await page.evaluate(async () => {
      const grid = document.getElementById('grid');
      grid.style.cssText = 'display: block';
      const els = [];
      for (let i = 0; i < 18; ++i) {
        const m = document.createElement('grass-meadow');
        m.id = `c${i}`;
        m.bladeCount = 5000;
        m.loading = 'eager';
        m.style.cssText = 'width: 200px; height: 110px; margin-bottom: 300px';
        grid.append(m);
        els.push(m);
        m.scrollIntoView();
        await new Promise((res, rej) => {
          m.addEventListener('load', res, { once: true });
          m.addEventListener('error', (e) => rej(new Error(e.detail.message)), { once: true });
        });
        await m.frames(1);
      }
      await new Promise((res) => setTimeout(res, 500));
      const lost = els.filter((m) => m.shadowRoot.querySelector('canvas').getContext('webgl2').isContextLost()).map((m) => m.id);
      const first = els[0];
      first.scrollIntoView();
      // Started over on a new canvas (its lost one stays in until then) and drawing: counted from
      // there, as frames(n) counts the frames of the new start.
      const t0 = performance.now();
      while (first.shadowRoot.querySelector('canvas').getContext('webgl2').isContextLost() || !first.loaded) {
        if (performance.now() - t0 > 60000) throw new Error(`c0: not started over within 60 s of being scrolled back (loaded ${first.loaded})`);
        await new Promise((res) => setTimeout(res, 20));
      }
      const f0 = first.stats().frame;
      await first.frames(3);
      return { lost, drew: first.stats().frame - f0, message: first.shadowRoot.querySelector('.message').hidden };
    });
    console.log(`contexts dropped by the browser: ${r.lost.join(' ') || 'none'}`);
    bound('the first meadow, scrolled back: frames drawn over 3 waited', r.drew, '>=', 3);
    assert.equal(r.message, true, 'no message left over it');
    const img = await shot(page, '#c0');
    bound('the first meadow, scrolled back: not blank', lumaStdDev(img), '>', 8);
    // The browser's own warning as it drops a context is expected here; nothing else.
    noWarnings(p.messages.filter((m) => !/Too many active WebGL contexts/.test(m) && !/graphics context was lost/.test(m)));
  } finally {
    await p.close();
  }
});

test('a lost context: restored, the meadow draws on; dropped for good, it starts over, again when dropped twice in a row, and when dropped while it loads', async () => {
  const p = await emptyPage(env.server.url, { width: 640, height: 360 });
  try {
    const { page } = p;
    await defineWithin(page);
    const r = await page.evaluate(async () => {
      const grid = document.getElementById('grid');
      // Every wait bounded (60 s unless told): a meadow that never comes back fails with its state.
      const within = (promise, m, what, ms = 60000) => window.__within(promise, m, what, ms);
      const loadOf = (m) => new Promise((res, rej) => {
        if (m.loaded) { res(); return; }
        m.addEventListener('load', res, { once: true });
        m.addEventListener('error', (e) => rej(new Error(e.detail.message)), { once: true });
      });
      const add = (id) => {
        const m = document.createElement('grass-meadow');
        m.id = id;
        m.bladeCount = 20000;
        m.loading = 'eager';
        m.style.cssText = 'width: 320px; height: 180px';
        // The time each canvas is put in (the meadow starts on a new canvas each time it starts
        // over), the first one too: it is put in as the element is added.
        m.canvasesAt = [];
        new MutationObserver((records) => {
          for (const rec of records) for (const n of rec.addedNodes) if (n.localName === 'canvas') m.canvasesAt.push(performance.now());
        }).observe(m.shadowRoot, { childList: true });
        grid.replaceChildren(m);
        return m;
      };
      const canvas = (m) => m.shadowRoot.querySelector('canvas');
      const lose = (m) => {
        const ext = canvas(m).getContext('webgl2').getExtension('WEBGL_lose_context');
        ext.loseContext();
        return ext;
      };
      const messageShown = (m) => !m.shadowRoot.querySelector('.message').hidden;
      const out = {};

      // Restored by the browser before the meadow gives up on it: the same canvas draws on.
      let m = add('restored');
      await within(loadOf(m), m, 'no load');
      await within(m.frames(2), m, 'not 2 frames');
      const first = canvas(m);
      const ext = lose(m);
      await within(new Promise((res) => first.addEventListener('webglcontextlost', res, { once: true })), m, 'no lost event', 10000);
      await new Promise((res) => setTimeout(res, 50));
      out.restoredMessageWhileLost = messageShown(m);
      ext.restoreContext();
      await within(m.frames(3), m, 'not 3 frames after its context was restored');
      out.restoredSameCanvas = canvas(m) === first && m.shadowRoot.querySelectorAll('canvas').length === 1;
      out.restoredMessageAfter = messageShown(m);

      // Dropped for good twice in a row: it starts over after a moment, then after the spacing
      // from that start; the camera it had goes with it.
      m = add('dropped');
      await within(loadOf(m), m, 'no load');
      await within(m.frames(2), m, 'not 2 frames');
      m.camera({ x: 12.5, z: -7.25, yaw: 40, pitch: -5 });
      const camera = m.camera();
      const waiting = m.frames(4);  // asked before the loss: counted over the new start's frames
      const lost1 = performance.now();
      lose(m);
      await within(new Promise((res) => { if (m.canvasesAt.length >= 2) res(); else new MutationObserver(() => m.canvasesAt.length >= 2 && res()).observe(m.shadowRoot, { childList: true }); }), m, 'no new canvas after the first loss', 30000);
      await within(loadOf(m), m, 'no load after the first loss');
      // frames(n) resolves with the frame it reached: counted from the new start, 4 at most.
      out.waitedTo = await within(waiting, m, 'the frames asked for before the loss never came');
      out.firstRestartAfter = (m.canvasesAt[1] - lost1) / 1000;
      const afterFirst = m.camera();
      out.cameraKept = ['x', 'z', 'yaw', 'pitch'].map((k) => Math.abs(afterFirst[k] - camera[k]));
      lose(m);
      await within(new Promise((res) => { if (m.canvasesAt.length >= 3) res(); else new MutationObserver(() => m.canvasesAt.length >= 3 && res()).observe(m.shadowRoot, { childList: true }); }), m, 'no new canvas after the second loss');
      await within(loadOf(m), m, 'no load after the second loss');
      // Drawing again (a meadow that stopped fails this wait with its state).
      await within(m.frames(3), m, 'not 3 frames after the second start');
      out.secondRestartSpacing = (m.canvasesAt[2] - m.canvasesAt[1]) / 1000;
      out.droppedMessageAfter = messageShown(m);

      // Dropped while its module loads (before it has a context to tell): it starts over too.
      m = add('early');
      lose(m);
      await within(loadOf(m), m, 'no load after its context was dropped while it loaded');
      await within(m.frames(3), m, 'not 3 frames');
      out.earlyCanvases = m.canvasesAt.length;
      out.earlyMessageAfter = messageShown(m);
      return out;
    });
    console.log(JSON.stringify(r));
    assert.equal(r.restoredMessageWhileLost, true, 'the lost context is said in the box');
    assert.equal(r.restoredSameCanvas, true, 'restored: drawn on the same canvas');
    assert.equal(r.restoredMessageAfter, false, 'restored: no message left');
    // The timers (2 s, then 10 s from the start before; measured 2.01-2.33 and 10.00-10.14 in the
    // three engines, a timer fires late, never early): a meadow that starts over at once each time
    // would read about 0 here.
    bound('dropped: seconds from the first loss to the new start', r.firstRestartAfter, '>', 1);
    bound('dropped: seconds between the two new starts', r.secondRestartSpacing, '>', 8);
    // Counted on from the frames before the loss (3 or more by then), it would read 7 or more.
    bound('dropped: the frame frames(4), asked before the loss, resolved at', r.waitedTo, '<=', 4);
    for (const [i, d] of r.cameraKept.entries()) bound(`dropped: camera kept over the new start (${['x', 'z', 'yaw', 'pitch'][i]})`, d, '<', 1e-3);
    assert.equal(r.droppedMessageAfter, false, 'dropped: no message left');
    bound('dropped while loading: canvases it started on', r.earlyCanvases, '>=', 2);
    assert.equal(r.earlyMessageAfter, false, 'dropped while loading: no message left');
    const img = await shot(page, '#early');
    bound('dropped while loading: not blank', lumaStdDev(img), '>', 8);
    noWarnings(p.messages.filter((m) => !/graphics context was lost/.test(m)));
  } finally {
    await p.close();
  }
});
