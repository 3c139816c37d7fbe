// Native scene behaviour: the point light (six-face cube shadow) lights the ground around it and its
// shadows darken the blades' surroundings; the sun's hill shadow works as in the browser.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { runNative } from '../lib/native.mjs';
import { meanColor } from '../lib/pixels.mjs';
import { HILL_SHADOW, cameraArg, setArgs } from '../lib/scenes.mjs';
import { bound } from '../lib/bounds.mjs';

const size = { width: 320, height: 180, frames: 2 };
// A lantern 1.2 m above the ground, 5 m in front of the camera.
const lantern = ['--camera', '0,0,1,0,-12', '--time', '1', '--set', 'ui=false', '--set', 'lightType=point',
  '--set', 'pointLightPosition=0,1.2,-4', '--set', 'ambientOcclusion=0.3'];
const aroundLight = { x0: 0.3, y0: 0.55, x1: 0.7, y1: 0.85 };

test('a point light lights the ground around it', async () => {
  const on = await runNative([...lantern, '--set', 'lightIntensity=4'], size);
  const off = await runNative([...lantern, '--set', 'lightIntensity=0'], size);
  assert.equal(on.code, 0, on.stderr);
  const lit = meanColor(on.image, aroundLight).luma, dark = meanColor(off.image, aroundLight).luma;
  bound('point light: mean luma around the light, lit against unlit', lit, '>', dark * 1.5,
    `around the light ${lit.toFixed(1)} vs unlit ${dark.toFixed(1)}`);
  // Light falls off with distance: the region far from it gains much less.
  const farOn = meanColor(on.image, { y0: 0.35, y1: 0.45 }).luma, farOff = meanColor(off.image, { y0: 0.35, y1: 0.45 }).luma;
  bound('point light: luma gained far from the light, against around it', farOn - farOff, '<', (lit - dark) * 0.5,
    `far ${farOn.toFixed(1)} vs ${farOff.toFixed(1)} unlit`);
});

test('the point light casts cube-map shadows (six faces)', async () => {
  const shadowed = await runNative([...lantern, '--set', 'lightIntensity=4', '--set', 'shadows=true'], size);
  const unshadowed = await runNative([...lantern, '--set', 'lightIntensity=4', '--set', 'shadows=false'], size);
  assert.equal(shadowed.code, 0, shadowed.stderr);
  // Blades between the lantern and the ground shade it: less light reaches the region.
  const a = meanColor(shadowed.image, aroundLight).luma, b = meanColor(unshadowed.image, aroundLight).luma;
  bound('point light: mean luma around the light, shadows against none', a, '<', b * 0.97,
    `with shadows ${a.toFixed(1)} vs without ${b.toFixed(1)}`);
  // Six shadow views: terrain and grass drawn into the cube faces on top of the camera's pass: at
  // least one draw per cube face, and blades drawn into the cube faces.
  bound('point light: draw calls, shadows against none', shadowed.stats.drawCalls, '>=', unshadowed.stats.drawCalls + 6);
  bound('point light: instances drawn, shadows against none', shadowed.stats.instancesDrawn, '>', unshadowed.stats.instancesDrawn);
});

test('the sun behind a hill shadows the slope natively too', async () => {
  const args = ['--camera', cameraArg(HILL_SHADOW.camera), '--time', '1', ...setArgs(HILL_SHADOW.settings)];
  const on = await runNative([...args, '--set', 'shadows=true'], size);
  const off = await runNative([...args, '--set', 'shadows=false'], size);
  const a = meanColor(on.image, HILL_SHADOW.region).luma, b = meanColor(off.image, HILL_SHADOW.region).luma;
  bound('hill shadow: mean luma of the slope, shadows against none', a, '<', b * 0.9,
    `shadowed ${a.toFixed(1)} vs lit ${b.toFixed(1)}`);
});
