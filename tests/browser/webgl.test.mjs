// The plain WebGL2 entry (web/grass-webgl.js) on a page that owns its context, camera and loop
// (examples/embed-web/webgl.html): the meadow drawn with the page's view into its canvas and into a
// framebuffer of its own, the page's own GL after it depth-tested against the meadow (posts whose
// feet the grass hides, a box under the ground hidden), the GL state it leaves as
// docs/EMBEDDING.md writes it down, bad arguments warned about, and ten meadows made and disposed
// on one context with no warning and no GL error. In every engine.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, openPage } from '../lib/harness.mjs';
import { bound } from '../lib/bounds.mjs';

const env = useBrowser();

test('a WebGL2 context of the page\'s: the meadow under the page\'s own draws, depth shared, the GL state as promised', async () => {
  const p = await openPage(env.browser, env.server.url + 'examples/embed-web/webgl.html?still', { width: 600, height: 500, wait: false });
  try {
    const { page, messages } = p;
    await page.waitForFunction(() => window.example, null, { timeout: 120000 });
    const r = await page.evaluate(() => {
      const { gl, meadow, frame, posts, lookAt, perspective, multiply, draw } = window.example;
      const w = gl.canvas.width, h = gl.canvas.height;
      const read = (fb = null) => {
        gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
        const px = new Uint8Array(w * h * 4);
        gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
        gl.bindFramebuffer(gl.FRAMEBUFFER, null);
        return px;
      };
      const yellow = (px) => {
        let n = 0;
        for (let i = 0; i < px.length; i += 4) if (px[i] === 255 && Math.abs(px[i + 1] - 217) <= 1 && px[i + 2] === 0) n++;
        return n;
      };
      const mean = (px, y0, y1) => {  // rows y0..y1 of the picture, from its top (readPixels' rows start at the bottom)
        const s = [0, 0, 0];
        let n = 0;
        for (let y = Math.floor(h * (1 - y1)); y < Math.floor(h * (1 - y0)); y++)
          for (let x = 0; x < w; x++) { const i = (y * w + x) * 4; s[0] += px[i]; s[1] += px[i + 1]; s[2] += px[i + 2]; n++; }
        return s.map((v) => v / n);
      };
      const eye = [0, meadow.heightAt(0, 0) + 1.7, 0];
      const view = lookAt(eye, [0, meadow.heightAt(0, -6) + 0.6, -6]);
      const projection = perspective(Math.PI / 3, w / h, 0.05, 6000);
      const viewProj = multiply(projection, view);
      const out = {};
      // The page's state before: its own program and blending on, a viewport of its own.
      gl.enable(gl.BLEND);
      gl.viewport(3, 4, 50, 60);
      // 1. The meadow and the posts depth-tested against it.
      meadow.render({ view, projection, width: w, height: h, time: 5 });
      out.error = gl.getError();
      out.state = { framebuffer: gl.getParameter(gl.FRAMEBUFFER_BINDING), viewport: Array.from(gl.getParameter(gl.VIEWPORT)),
        blend: gl.isEnabled(gl.BLEND), depthTest: gl.isEnabled(gl.DEPTH_TEST), cull: gl.isEnabled(gl.CULL_FACE),
        scissor: gl.isEnabled(gl.SCISSOR_TEST), depthMask: gl.getParameter(gl.DEPTH_WRITEMASK),
        colorMask: gl.getParameter(gl.COLOR_WRITEMASK), program: gl.getParameter(gl.CURRENT_PROGRAM),
        vertexArray: gl.getParameter(gl.VERTEX_ARRAY_BINDING) };
      const meadowOnly = read();
      out.sky = mean(meadowOnly, 0, 0.15);
      out.ground = mean(meadowOnly, 0.8, 1);
      draw(viewProj, posts());
      out.postsSeen = yellow(read());
      // 2. The same posts over the meadow without its depth (the page clears it first): whole.
      meadow.render({ view, projection, width: w, height: h, time: 5 });
      gl.depthMask(true);
      gl.clear(gl.DEPTH_BUFFER_BIT);
      draw(viewProj, posts());
      out.postsWhole = yellow(read());
      // 3. A box wholly under the ground, 5 m ahead: hidden by the meadow's depth, seen without it.
      const buried = [[0, meadow.heightAt(0, -5) - 2.5, -5, 1.5]];
      meadow.render({ view, projection, width: w, height: h, time: 5 });
      draw(viewProj, buried);
      out.buriedSeen = yellow(read());
      meadow.render({ view, projection, width: w, height: h, time: 5, depth: false });
      gl.depthMask(true);
      gl.clear(gl.DEPTH_BUFFER_BIT);
      draw(viewProj, buried);
      out.buriedWithoutDepth = yellow(read());
      // 4. Into a framebuffer of the page's own (a colour texture and a depth renderbuffer).
      const fb = gl.createFramebuffer(), tex = gl.createTexture(), depth = gl.createRenderbuffer();
      gl.bindTexture(gl.TEXTURE_2D, tex);
      gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, w, h);
      gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
      gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, w, h);
      gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, tex, 0);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
      gl.clearColor(1, 0, 1, 1);
      gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
      meadow.render({ view, projection, framebuffer: fb, width: w, height: h, time: 5 });
      out.fbBound = gl.getParameter(gl.FRAMEBUFFER_BINDING) === fb;
      draw(viewProj, posts());
      const own = read(fb);
      out.fbPostsSeen = yellow(own);
      let magenta = 0;
      for (let i = 0; i < own.length; i += 4) if (own[i] === 255 && own[i + 1] === 0 && own[i + 2] === 255) magenta++;
      out.fbMagenta = magenta;
      out.fbSky = mean(own, 0, 0.15);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      gl.deleteFramebuffer(fb);
      gl.deleteTexture(tex);
      gl.deleteRenderbuffer(depth);
      // 5. Bad arguments: a warning each, nothing drawn.
      out.bad = [meadow.render({ view: [1, 2, 3], projection, width: w, height: h }),
        meadow.render({ view, projection, width: 0, height: h }), meadow.render({ view, projection, framebuffer: 7, width: w, height: h })];
      out.finalError = gl.getError();
      return out;
    });
    assert.equal(r.error, 0, 'no GL error after render()');
    assert.equal(r.finalError, 0, 'no GL error after the page\'s draws');
    // The state render() leaves (docs/EMBEDDING.md): the target bound, the viewport its size, no
    // blending, depth test, culling or scissor, depth writes and every colour channel on, no
    // program or vertex array.
    assert.deepEqual(r.state, { framebuffer: null, viewport: [0, 0, 960, 540], blend: false, depthTest: false, cull: false, scissor: false,
      depthMask: true, colorMask: [true, true, true, true], program: null, vertexArray: null });
    bound('the sky over the meadow: its blue over its red', r.sky[2] - r.sky[0], '>', 30, JSON.stringify(r.sky));
    bound('the ground below: its green over its blue', r.ground[1] - r.ground[2], '>', 10, JSON.stringify(r.ground));
    bound('the posts over the meadow without its depth: pixels', r.postsWhole, '>', 2000);
    bound('the posts in the meadow\'s depth: pixels', r.postsSeen, '>', 500);
    bound('the posts in the meadow\'s depth: share of them the grass leaves', r.postsSeen / r.postsWhole, '<', 0.95);
    assert.equal(r.buriedSeen, 0, 'a box under the ground is hidden');
    bound('the buried box without the meadow\'s depth: pixels', r.buriedWithoutDepth, '>', 500);
    assert.equal(r.fbBound, true, 'the page\'s framebuffer stays bound');
    assert.equal(r.fbMagenta, 0, 'the meadow wrote every pixel of the page\'s framebuffer');
    bound('the page\'s framebuffer: the sky\'s blue over its red', r.fbSky[2] - r.fbSky[0], '>', 30);
    bound('the page\'s framebuffer: posts in the meadow\'s depth', r.fbPostsSeen, '>', 500);
    assert.deepEqual(r.bad, [false, false, false]);
    const warnings = messages.filter((m) => m.startsWith('warning:'));
    assert.ok(warnings.some((w) => /grass-meadow\/webgl: render\(\): view and projection must be 16 finite numbers/.test(w)), JSON.stringify(warnings));
    assert.ok(warnings.some((w) => /render\(\): width and height must be above 0, got 0 x 540/.test(w)), JSON.stringify(warnings));
    assert.ok(warnings.some((w) => /render\(\): framebuffer must be a WebGLFramebuffer or null/.test(w)), JSON.stringify(warnings));

    // The land through this door, with the element's names: a heightmap and a grass map by URL,
    // heights from code, a clearing, the brush, tramplers; a file that is not there warned about.
    const land = await page.evaluate(async () => {
      const { meadow } = window.example;
      const out = { hills: meadow.heightAt(0, 0) };
      meadow.set({ heightmapRange: '300,2150', heightmapSize: 8000, heightmapCenter: '0,0', heightmap: 'valley.png' });
      const l = await meadow.loaded();
      out.land = l && { heightmap: l.heightmap, width: l.width, height: l.height, across: Math.abs(l.east - l.west) };
      out.valley = meadow.heightAt(0, 0);
      out.rim = meadow.heightAt(3900, 0);
      // A grass map from code: full in its left half (the image's left is the land's +x), bare in
      // its right (over the land's 8 km).
      const density = new Float32Array(64 * 64);
      for (let y = 0; y < 64; y++) for (let x = 0; x < 32; x++) density[y * 64 + x] = 1;
      await meadow.setGrassMap(density, 64, 64);
      out.bare = meadow.grassAt(-500, 0).density;
      out.full = meadow.grassAt(500, 0).density;
      const id = meadow.addClearing({ shape: 'circle', x: 500, z: 0, radius: 10 });
      out.cleared = meadow.grassAt(500, 0).density;
      out.removed = meadow.removeClearing(id);
      out.back = meadow.grassAt(500, 0).density;
      meadow.paintGrass(1000, 0, 400, 0);  // the map's cells are 125 m
      out.painted = meadow.grassAt(1000, 0).density;
      await meadow.setHeightmap(new Float32Array([10, 10, 10, 10]), 2, 2);
      out.flat = meadow.heightAt(5, 5);
      out.missing = null;
      meadow.set({ heightmap: 'no-such-land.png' });
      await meadow.loaded();
      out.stillFlat = meadow.heightAt(5, 5);
      try { await meadow.setHeightmap(new Float32Array(3), 2, 2); } catch (e) { out.badArray = e.message; }
      meadow.setTramplers([{ id: 1, x: 0, z: 0 }, { x: 'a' }]);
      meadow.set({ heightmap: '' });
      await meadow.loaded();
      out.hillsAgain = meadow.heightAt(0, 0);
      return out;
    });
    assert.deepEqual(land.land, { heightmap: true, width: 513, height: 513, across: 8000 });
    bound('webgl door: the valley\'s floor (m)', land.valley, '<', 700);
    bound('webgl door: the valley\'s rim (m)', land.rim, '>', 1000);
    assert.equal(land.bare, 0, 'the grass map\'s bare half');
    assert.equal(land.full, 1, 'the grass map\'s full half');
    assert.equal(land.cleared, 0, 'the clearing');
    assert.equal(land.removed, true);
    assert.equal(land.back, 1, 'the clearing removed');
    bound('webgl door: painted bare', land.painted, '<', 0.2);
    // (10 m everywhere, and the land's fine detail on it.)
    bound('webgl door: heights from code: off 10 m by', Math.abs(land.flat - 10), '<', 1);
    assert.equal(land.stillFlat, land.flat, 'a heightmap that cannot be fetched leaves the land as it was');
    assert.match(land.badArray, /grass-meadow\/webgl: setHeightmap\(\): 3 heights do not fill 2 x 2 \(4\)/);
    assert.equal(land.hillsAgain, land.hills, 'heightmap "" goes back to the hills');
    const landWarnings = messages.filter((m) => m.startsWith('warning:')).slice(3);
    assert.ok(landWarnings.some((w) => /set\(\): heightmap="no-such-land.png": the heightmap could not be fetched: the server answered 404/.test(w)), JSON.stringify(landWarnings));
    assert.ok(landWarnings.some((w) => /setTramplers\(\): entry 1 .* left out/.test(w)), JSON.stringify(landWarnings));

    // Ten more meadows made and disposed on the same context: no warning, no error, the context kept.
    const again = await page.evaluate(async () => {
      const { gl, meadow } = window.example;
      const { createMeadow } = await import('../../grass-webgl.js');
      meadow.dispose();
      let drawn = 0;
      for (let i = 0; i < 10; ++i) {
        const m = await createMeadow(gl, { bladeCount: 20000, shadows: i % 2 === 0 });
        const view = new Float64Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -m.heightAt(0, 0) - 1.7, 0, 1]);
        const t = 1 / Math.tan(Math.PI / 6), a = gl.canvas.width / gl.canvas.height;
        const projection = new Float32Array([t / a, 0, 0, 0, 0, t, 0, 0, 0, 0, -1.00001, -1, 0, 0, -0.1, 0]);
        if (m.render({ view, projection, width: gl.canvas.width, height: gl.canvas.height, time: i })) drawn++;
        m.dispose();
      }
      let bad = null;
      try { await createMeadow({}); } catch (e) { bad = `${e.name}: ${e.message}`; }
      return { drawn, error: gl.getError(), lost: gl.isContextLost(), bad };
    });
    assert.equal(again.drawn, 10);
    assert.equal(again.error, 0);
    assert.equal(again.lost, false);
    assert.match(again.bad, /^TypeError: grass-meadow\/webgl: createMeadow\(gl\): expected a WebGL2RenderingContext/);
    const rest = messages.filter((m) => !/favicon|Failed to load resource/.test(m));
    assert.equal(rest.filter((m) => !m.startsWith('warning:')).length, 0, JSON.stringify(rest));
    assert.equal(rest.filter((m) => m.startsWith('warning:')).length, 5, JSON.stringify(rest));
  } finally {
    await p.close();
  }
});
