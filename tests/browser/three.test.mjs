// The meadow as a layer of a three.js scene (web/grass-three.js) against the real `three` package
// (node_modules, copied to build/web/vendor/three by the web build), through an import map
// (examples/embed-three/index.html): three's objects depth-tested against the meadow both ways
// (a box's foot hidden in the grass, a buried box hidden), three's own render target pass after the
// meadow, the meadow drawn into a WebGLRenderTarget, the scene lit by the meadow's sun
// (applyLighting: its sunlit side brighter than its shaded one), a box's shadow on the grass and
// its footprint cleared (addObject), a box lit by the layer's lights looking as the same box the
// meadow draws itself (in clear weather and in fog), a ball trampling the grass (addTrampler), the
// context lost and restored, no GL error, a renderer the layer cannot work with refused with why,
// and ten layers made and disposed with no warning.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { useBrowser, openPage } from '../lib/harness.mjs';
import { bound } from '../lib/bounds.mjs';

const env = useBrowser();

test('three.js: its objects in the meadow\'s depth, its render target pass after it, its light from it', async () => {
  const p = await openPage(env.browser, env.server.url + 'examples/embed-three/index.html?still', { width: 600, height: 500, wait: false });
  try {
    const { page, messages } = p;
    await page.waitForFunction(() => window.example, null, { timeout: 120000 });
    const r = await page.evaluate(() => {
      const { THREE, renderer, camera, meadow, place } = window.example;
      const gl = renderer.getContext();
      const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
      const scene = new THREE.Scene();
      // Unlit magenta, not tone mapped: exactly (255, 0, 255) wherever it shows.
      const flat = new THREE.MeshBasicMaterial({ color: 0xff00ff, toneMapped: false });
      const ground = (x, z) => meadow.heightAt(x, z);
      const post = new THREE.Mesh(new THREE.BoxGeometry(0.5, 1.4, 0.5), flat);
      post.position.set(0, ground(0, -4) + 0.7 - 0.3, -4);  // its foot 0.3 m in the ground
      scene.add(post);
      const count = () => {
        const px = new Uint8Array(w * h * 4);
        gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
        let n = 0;
        for (let i = 0; i < px.length; i += 4) if (px[i] === 255 && px[i + 1] === 0 && px[i + 2] === 255) n++;
        return n;
      };
      place(5);
      const out = {};
      meadow.render(camera, 5);
      renderer.render(scene, camera);
      out.postSeen = count();
      meadow.render(camera, 5);
      renderer.clearDepth();
      renderer.render(scene, camera);
      out.postWhole = count();
      post.position.y = ground(0, -4) - 2;  // wholly under the ground
      meadow.render(camera, 5);
      renderer.render(scene, camera);
      out.buriedSeen = count();
      out.error = gl.getError();
      // three's own render target pass after the meadow: a red box on blue, read back.
      const rt = new THREE.WebGLRenderTarget(64, 64);
      const other = new THREE.Scene();
      other.background = new THREE.Color(0x0000ff);
      const red = new THREE.Mesh(new THREE.BoxGeometry(1, 1, 1), new THREE.MeshBasicMaterial({ color: 0xff0000, toneMapped: false }));
      red.position.z = -3;
      other.add(red);
      const cam = new THREE.PerspectiveCamera(45, 1, 0.1, 10);
      renderer.setRenderTarget(rt);
      renderer.clear();
      renderer.render(other, cam);
      const px = new Uint8Array(64 * 64 * 4);
      renderer.readRenderTargetPixels(rt, 0, 0, 64, 64, px);
      out.rtCentre = Array.from(px.subarray((32 * 64 + 32) * 4, (32 * 64 + 32) * 4 + 4));
      out.rtCorner = Array.from(px.subarray(0, 4));
      // The meadow into a render target of three's: the sky over the ground.
      const big = new THREE.WebGLRenderTarget(w, h, { depthBuffer: true });
      renderer.setRenderTarget(big);
      meadow.render(camera, 5);
      const all = new Uint8Array(w * h * 4);
      renderer.readRenderTargetPixels(big, 0, 0, w, h, all);
      const rowMean = (y) => { const s = [0, 0, 0]; for (let x = 0; x < w; x++) for (let c = 0; c < 3; c++) s[c] += all[(y * w + x) * 4 + c] / w; return s; };
      out.rtSky = rowMean(h - 3);      // readRenderTargetPixels' rows start at the bottom
      out.rtGround = rowMean(5);
      renderer.setRenderTarget(null);
      rt.dispose();
      big.dispose();
      // The meadow's sun on a white sphere (MeshStandardMaterial): its sunlit side against the other.
      const lit = new THREE.Scene();
      meadow.applyLighting(lit);
      const ball = new THREE.Mesh(new THREE.SphereGeometry(0.6, 48, 24), new THREE.MeshStandardMaterial({ color: 0xcccccc, roughness: 1 }));
      ball.position.set(0, ground(0, -4) + 1.0, -4);
      lit.add(ball);
      meadow.render(camera, 5);
      renderer.render(lit, camera);
      const l = meadow.lighting();
      // The sphere's points facing towards and away from the sun, on the screen.
      const at = (sign) => {
        const v = new THREE.Vector3(l.direction[0], l.direction[1], l.direction[2]).multiplyScalar(0.45 * sign).add(ball.position).project(camera);
        const x = Math.round((v.x * 0.5 + 0.5) * (w - 1)), y = Math.round((v.y * 0.5 + 0.5) * (h - 1));
        const q = new Uint8Array(4);
        gl.readPixels(x, y, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, q);
        return (q[0] + q[1] + q[2]) / 3;
      };
      out.sunSide = at(1);
      out.shadeSide = at(-1);
      out.sunDir = l.direction;
      // The box as a shadow caster (addObject): the meadow's own picture gains its shadow and loses
      // the grass under its footprint; three has not drawn it here at all.
      const caster = new THREE.Mesh(new THREE.BoxGeometry(1.2, 1.2, 1.2), new THREE.MeshStandardMaterial());
      // (Beside the example's own objects, which are casters too: the crate at (0.8, -4), the ball.)
      caster.position.set(-1.2, ground(-1.2, -4.5) + 0.6, -4.5);
      const shot = () => {
        meadow.render(camera, 5);
        const px = new Uint8Array(w * h * 4);
        gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
        return px;
      };
      out.grassBefore = meadow.grassAt(-1.2, -4.5).density;
      const plain = shot();
      out.casterIds = meadow.addObject(caster).length;
      const shaded = shot();
      out.grassUnder = meadow.grassAt(-1.2, -4.5).density;
      let darker = 0;
      for (let i = 0; i < plain.length; i += 4) {
        const a = plain[i] + plain[i + 1] + plain[i + 2], b = shaded[i] + shaded[i + 1] + shaded[i + 2];
        if (b < 0.75 * a) darker++;
      }
      out.darkerShare = darker / (w * h);
      meadow.removeObject(caster);
      const after = shot();
      let back = 0;
      for (let i = 0; i < plain.length; i += 4) if (Math.abs(plain[i] - after[i]) > 24) back++;
      out.afterRemovedShare = back / (w * h);
      out.grassAfter = meadow.grassAt(-1.2, -4.5).density;
      // A box of three's (MeshStandardMaterial) lit by applyLighting's lights beside the same box
      // drawn by the meadow itself (addMesh, drawn), 12 m off: their sunlit (+x) faces and their
      // shaded fronts, in clear air and in the fog (scene.fog), 5 x 5 pixels each.
      place(20);  // the ball out of the way, and the example's house and tower (the meadow's casters)
      meadow.removeObject(window.example.objects.house);
      meadow.removeObject(window.example.objects.tower);
      meadow.set({ cloudCover: 0 });
      const side = new THREE.Scene();
      meadow.applyLighting(side);
      const geo = new THREE.BoxGeometry(1, 1, 1);
      const albedo = [0.55, 0.5, 0.45];
      const threeBox = new THREE.Mesh(geo, new THREE.MeshStandardMaterial({ roughness: 0.6, metalness: 0 }));
      threeBox.material.color.setRGB(albedo[0], albedo[1], albedo[2], THREE.SRGBColorSpace);
      threeBox.position.set(-2.2, ground(-2.2, -12) + 0.9, -12);
      side.add(threeBox);
      const ownAt = new THREE.Vector3(-4.2, ground(-4.2, -12) + 0.9, -12);
      const own = meadow.meadow.addMesh({ positions: geo.attributes.position.array, normals: geo.attributes.normal.array,
        indices: geo.index.array, albedo, roughness: 0.6, clearsGrass: false, drawn: true });
      meadow.meadow.setMeshTransform(own, new THREE.Matrix4().makeTranslation(ownAt.x, ownAt.y, ownAt.z).elements);
      const patch = (p, face) => {
        const v = new THREE.Vector3(p.x + (face === 'side' ? 0.5 : 0), p.y + 0.1, p.z + (face === 'side' ? 0 : 0.5)).project(camera);
        const x = Math.round((v.x * 0.5 + 0.5) * (w - 1)), y = Math.round((v.y * 0.5 + 0.5) * (h - 1));
        const q = new Uint8Array(5 * 5 * 4);
        gl.readPixels(x - 2, y - 2, 5, 5, gl.RGBA, gl.UNSIGNED_BYTE, q);
        const m = [0, 0, 0];
        for (let i = 0; i < 25; i++) for (let c = 0; c < 3; c++) m[c] += q[i * 4 + c] / 25;
        return m;
      };
      const boxes = () => {
        meadow.render(camera, 5);
        renderer.render(side, camera);
        return { three: patch(threeBox.position, 'side'), meadow: patch(ownAt, 'side'),
          threeFront: patch(threeBox.position, 'front'), meadowFront: patch(ownAt, 'front') };
      };
      meadow.render(camera, 5);  // the sky's light read back from the GPU for lighting()
      out.clearBoxes = boxes();
      meadow.set({ fog: 1 });
      meadow.render(camera, 5);
      out.fogBoxes = boxes();
      out.fogRate = -side.fog.near;
      meadow.set({ fog: 0, cloudCover: 0.2 });
      meadow.meadow.removeMesh(own);
      // The ball as a trampler (the example's addTrampler): rolled across 2.5 m in front of the
      // camera, it leaves the grass pushed over on its line and nowhere else; once removed, nothing.
      const rolling = window.example.objects.ball;
      const roll = (z, t0) => {
        for (let i = 0; i <= 8; i++) {
          const x = -1.5 + (3 * i) / 8;
          rolling.position.set(x, ground(x, z) + 0.35, z);
          meadow.render(camera, t0 + i * 0.05);
        }
      };
      roll(-2.5, 6);
      out.trampledOn = meadow.grassAt(0, -2.5).trampled;
      out.trampledOff = meadow.grassAt(0, -1.0).trampled;
      meadow.removeTrampler(rolling);
      roll(-1.0, 6.5);
      out.trampledAfterRemoved = meadow.grassAt(0, -1.0).trampled;
      meadow.addTrampler(rolling);
      out.finalError = gl.getError();
      return out;
    });
    assert.equal(r.error, 0);
    assert.equal(r.finalError, 0);
    bound('three: the post without the meadow\'s depth: pixels', r.postWhole, '>', 2000);
    bound('three: the post in the meadow\'s depth: pixels', r.postSeen, '>', 500);
    bound('three: the post in the meadow\'s depth: share the grass leaves', r.postSeen / r.postWhole, '<', 0.95);
    assert.equal(r.buriedSeen, 0, 'a box under the ground is hidden');
    assert.deepEqual(r.rtCentre, [255, 0, 0, 255], 'three\'s render target pass after the meadow: the red box');
    assert.deepEqual(r.rtCorner, [0, 0, 255, 255], 'three\'s render target pass after the meadow: the blue background');
    bound('the meadow in three\'s render target: the sky\'s blue over its red', r.rtSky[2] - r.rtSky[0], '>', 30, JSON.stringify(r.rtSky));
    bound('the meadow in three\'s render target: the ground\'s green over its blue', r.rtGround[1] - r.rtGround[2], '>', 5, JSON.stringify(r.rtGround));
    bound('applyLighting: the sphere\'s sunlit side over its shaded side', r.sunSide - r.shadeSide, '>', 40, `${r.sunSide} against ${r.shadeSide}`);
    // addObject: the box's shadow on the grass and the ground, its footprint cleared, both gone with it.
    assert.equal(r.casterIds, 1);
    assert.equal(r.grassBefore, 1);
    assert.equal(r.grassUnder, 0, 'no grass under the box');
    assert.equal(r.grassAfter, 1, 'the grass back once the box is removed');
    bound('addObject: share of the picture darker by a quarter (its shadow, its bare footprint)', r.darkerShare, '>', 0.01);
    bound('removeObject: share of the picture still unlike before', r.afterRemovedShare, '<', 0.005);
    // One light: three's box as the meadow's own, channel by channel (levels of 255).
    const apart = (a, b) => Math.max(...a.map((v, i) => Math.abs(v - b[i])));
    const boxes = JSON.stringify({ clear: r.clearBoxes, fog: r.fogBoxes });
    bound('one light: three\'s box and the meadow\'s, sunlit faces, clear air: levels apart', apart(r.clearBoxes.three, r.clearBoxes.meadow), '<', 12, boxes);
    bound('one light: ... in the fog: levels apart', apart(r.fogBoxes.three, r.fogBoxes.meadow), '<', 12, boxes);
    bound('one light: ... shaded fronts, clear air: levels apart', apart(r.clearBoxes.threeFront, r.clearBoxes.meadowFront), '<', 15, boxes);
    bound('one light: ... shaded fronts in the fog: levels apart', apart(r.fogBoxes.threeFront, r.fogBoxes.meadowFront), '<', 15, boxes);
    bound('the fog on three\'s front: brighter than in clear air by', r.fogBoxes.threeFront[2] - r.clearBoxes.threeFront[2], '>', 30, boxes);
    bound('the scene\'s fog rate (per metre)', r.fogRate, '>', 0.005);
    // addTrampler: pushed over on the ball's line, not 1.5 m beside it, nothing once removed.
    bound('addTrampler: trampled on the ball\'s line', r.trampledOn, '>', 0.3);
    bound('addTrampler: trampled 1.5 m beside it', r.trampledOff, '<', 0.05);
    bound('removeTrampler: trampled where it rolled after', r.trampledAfterRemoved, '<', 0.05);

    // Ten layers made and disposed on the renderer; a renderer it cannot work with refused.
    const again = await page.evaluate(async () => {
      const { THREE, renderer, meadow, MeadowLayer, camera } = window.example;
      // The context lost and restored (WEBGL_lose_context): three and the layer hear it on the
      // canvas; the meadow draws again after, the sky above the ground.
      const gl = renderer.getContext();
      const lose = gl.getExtension('WEBGL_lose_context');
      const event = (name) => new Promise((res, rej) => {
        renderer.domElement.addEventListener(name, res, { once: true });
        setTimeout(() => rej(new Error(`no ${name} event within 10 s`)), 10000);
      });
      const lost = event('webglcontextlost');
      lose.loseContext();
      await lost;
      // (The browser allows a restore once the event has been dispatched, after its listeners.)
      await new Promise((res) => setTimeout(res, 50));
      const drawnLost = meadow.render(camera, 7);
      const restored = event('webglcontextrestored');
      lose.restoreContext();
      await restored;
      const drawnRestored = meadow.render(camera, 7);
      const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
      const px = new Uint8Array(w * h * 4);
      gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
      const rowMean = (y) => { const s = [0, 0, 0]; for (let x = 0; x < w; x++) for (let c = 0; c < 3; c++) s[c] += px[(y * w + x) * 4 + c] / w; return s; };
      const restoredPicture = { sky: rowMean(h - 3), ground: rowMean(5), error: gl.getError() };
      meadow.dispose();
      let drawn = 0;
      for (let i = 0; i < 10; ++i) {
        const m = await MeadowLayer.create(renderer, { bladeCount: 20000 });
        if (m.render(camera, i)) drawn++;
        m.dispose();
      }
      const canvas = document.createElement('canvas');
      const log = new THREE.WebGLRenderer({ canvas, logarithmicDepthBuffer: true });
      let refused = null;
      try { await MeadowLayer.create(log); } catch (e) { refused = e.message; }
      log.dispose();
      return { drawn, error: renderer.getContext().getError(), lost: renderer.getContext().isContextLost(), refused,
        drawnLost, drawnRestored, restoredPicture };
    });
    assert.equal(again.drawnLost, false, 'nothing drawn while the context is lost');
    assert.equal(again.drawnRestored, true, 'drawn again on the restored context');
    assert.equal(again.restoredPicture.error, 0);
    bound('restored: the sky\'s blue over its red', again.restoredPicture.sky[2] - again.restoredPicture.sky[0], '>', 30, JSON.stringify(again.restoredPicture));
    bound('restored: the ground\'s green over its blue', again.restoredPicture.ground[1] - again.restoredPicture.ground[2], '>', 5, JSON.stringify(again.restoredPicture));
    assert.equal(again.drawn, 10);
    assert.equal(again.error, 0);
    assert.equal(again.lost, false);
    assert.match(again.refused, /grass-meadow\/three: MeadowLayer\.create\(renderer\): the renderer writes a logarithmic depth buffer/);
    const rest = messages.filter((m) => !/favicon|Failed to load resource/.test(m));
    assert.deepEqual(rest, []);
  } finally {
    await p.close();
  }
});
