// The meadow as a layer of a three.js scene (docs/EMBEDDING.md, "three.js"): drawn on the
// WebGLRenderer's own WebGL2 context, with the scene's PerspectiveCamera, into the renderer's
// current target (the canvas or a WebGLRenderTarget) with its depth, so that renderer.render()
// after it draws the scene's objects depth-tested against the hills and the grass.
//
//   import { MeadowLayer } from 'grass-meadow/three';
//   const meadow = await MeadowLayer.create(renderer, { timeOfDay: 10, bladeCount: 200000 });
//   renderer.setAnimationLoop((t) => {
//     meadow.render(camera, t / 1000);  // sky, hills and grass, with depth
//     renderer.render(scene, camera);   // the scene over it (the layer turned autoClear off)
//   });
//
// What it needs of the renderer: WebGL2 (three's only backend of WebGLRenderer now), a depth
// buffer (the default), and the ordinary depth: neither logarithmicDepthBuffer nor
// reversedDepthBuffer. applyLighting(scene) lights the scene's objects as the meadow is lit and
// tone maps them as it does (the renderer's CustomToneMapping becomes the meadow's ACES and gamma).
import { Box3, DirectionalLight, Fog, HemisphereLight, LinearSRGBColorSpace, CustomToneMapping, ShaderChunk, Vector3 } from 'three';
import { createMeadow } from './grass-webgl.js';

// The meadow's tone curve (shaders/sky.glsl's acesFilm, then a 2.2 gamma) as three's custom one.
const MEADOW_TONE_MAPPING = 'vec3 CustomToneMapping( vec3 color ) { color *= toneMappingExposure; ' +
  'color = clamp( ( color * ( 2.51 * color + 0.03 ) ) / ( color * ( 2.43 * color + 0.59 ) + 0.14 ), 0.0, 1.0 ); ' +
  'return pow( color, vec3( 1.0 / 2.2 ) ); }';

const NAME = 'grass-meadow/three';

// The meadow's fog falls off as exp(-extinction d), as real fog does (three's FogExp2 as
// exp(-(density d)^2), which cannot match it both near and far), and is mixed into the light
// before the tone curve (three mixes its fog in after it). three's linear Fog with a far below 0,
// which an ordinary one never has, becomes the meadow's: mixed in before the tone curve at the
// rate -near (MEADOW_FOG), and left out where three mixes its own in. Every other fog on the page
// draws as before.
const MEADOW_FOG = '#if defined( USE_FOG ) && !defined( FOG_EXP2 )\n' +
  'if ( fogFar < 0.0 ) gl_FragColor.rgb = mix( gl_FragColor.rgb, fogColor, 1.0 - exp( fogNear * vFogDepth ) );\n#endif\n';
const FOG_LINEAR = 'float fogFactor = smoothstep( fogNear, fogFar, vFogDepth );';
const FOG_NOT_TWICE = 'float fogFactor = fogFar < 0.0 ? 0.0 : smoothstep( fogNear, fogFar, vFogDepth );';
// Henyey-Greenstein's phase function, as shaders/sky.glsl's phaseHG.
const phaseHG = (mu, g) => {
  const x = Math.max(1 + g * g - 2 * g * mu, 1e-4);
  return (1 - g * g) / (4 * Math.PI * x * Math.sqrt(x));
};

export class MeadowLayer {
  // Creates the layer on `renderer` (a THREE.WebGLRenderer) with the element's settings.
  static async create(renderer, settings = {}) {
    if (!renderer || typeof renderer.getContext !== 'function' || !renderer.capabilities)
      throw new TypeError(`${NAME}: MeadowLayer.create(renderer): expected a THREE.WebGLRenderer`);
    const gl = renderer.getContext();
    if (typeof WebGL2RenderingContext === 'undefined' || !(gl instanceof WebGL2RenderingContext))
      throw new Error(`${NAME}: MeadowLayer.create(renderer): the renderer's context is not WebGL2`);
    const caps = renderer.capabilities;
    if (caps.logarithmicDepthBuffer)
      throw new Error(`${NAME}: MeadowLayer.create(renderer): the renderer writes a logarithmic depth buffer, which the meadow's ` +
        'depth cannot be tested against; create it without logarithmicDepthBuffer');
    if (caps.reversedDepthBuffer || caps.reverseDepthBuffer)
      throw new Error(`${NAME}: MeadowLayer.create(renderer): the renderer's depth is reversed; create it without reversedDepthBuffer`);
    const meadow = await createMeadow(gl, settings);
    renderer.resetState();
    return new MeadowLayer(renderer, meadow);
  }

  constructor(renderer, meadow) {
    this.renderer = renderer;
    this.meadow = meadow;
    // The meadow writes every pixel and the depth first; the scene draws over it.
    renderer.autoClear = false;
    this._tramplers = new Map();  // Object3D -> {id, radius}
    this._tramplerSerial = 0;
    // The context's loss and return: three.js hears of them on its canvas, and so does the meadow
    // (after three has made its own state again, its listeners being the first).
    const canvas = renderer.domElement;
    this._onLost = () => { if (this.meadow) this.meadow.contextLost(); };
    this._onRestored = () => {
      if (!this.meadow) return;
      this.meadow.contextRestored();
      renderer.resetState();
    };
    if (canvas && canvas.addEventListener) {
      canvas.addEventListener('webglcontextlost', this._onLost);
      canvas.addEventListener('webglcontextrestored', this._onRestored);
    }
  }

  // Draws the meadow from `camera` (a PerspectiveCamera) into the renderer's current target, at
  // the caller's clock `time` (seconds). Returns false when nothing was drawn.
  render(camera, time = performance.now() / 1000) {
    if (!this.meadow) return false;
    if (!camera || !camera.isPerspectiveCamera) {
      console.warn(`${NAME}: render(camera): expected a THREE.PerspectiveCamera`);
      return false;
    }
    const r = this.renderer;
    camera.updateMatrixWorld();
    if (camera.parent === null) camera.matrixWorldInverse.copy(camera.matrixWorld).invert();
    const target = r.getRenderTarget();
    let framebuffer = null, width, height;
    if (target) {
      let props = r.properties.get(target);
      if (!props.__webglFramebuffer) {  // a target three has not drawn into yet: it makes it now
        r.setRenderTarget(target);
        props = r.properties.get(target);
      }
      framebuffer = Array.isArray(props.__webglFramebuffer) ? props.__webglFramebuffer[0] : props.__webglFramebuffer;
      if (props.__webglMultisampledFramebuffer) framebuffer = props.__webglMultisampledFramebuffer;
      width = target.width;
      height = target.height;
    } else {
      const gl = r.getContext();
      width = gl.drawingBufferWidth;
      height = gl.drawingBufferHeight;
    }
    this._updateObjects();
    this._updateTramplers();
    const ok = this.meadow.render({ view: camera.matrixWorldInverse.elements, projection: camera.projectionMatrix.elements,
      framebuffer, width, height, time });
    // three.js caches the GL state; the meadow changed it.
    r.resetState();
    this._updateLights(camera);
    if (target) r.setRenderTarget(target);
    return ok;
  }

  // Adds a DirectionalLight (the sun, or the moon) and a HemisphereLight (the sky above, the lit
  // meadow below) to `scene` and gives it the meadow's fog (scene.fog: as thick as the meadow's
  // height fog at the camera and of its colour towards where the camera looks; none in clear
  // weather), kept as the meadow's are by every render(), and tone maps the renderer's output as
  // the meadow does: a MeshStandardMaterial of the meadow's albedo then looks as the meadow's own
  // meshes. Returns {sun, sky, fog}.
  applyLighting(scene) {
    if (!scene || !scene.isObject3D) {
      console.warn(`${NAME}: applyLighting(scene): expected a THREE.Scene`);
      return null;
    }
    if (!this._lights) {
      const sun = new DirectionalLight(0xffffff, 1);
      sun.name = 'grass-meadow sun';
      const sky = new HemisphereLight(0xffffff, 0xffffff, 1);
      sky.name = 'grass-meadow sky';
      const fog = new Fog(0xffffff, 0, -1);  // the meadow's (MEADOW_FOG)
      fog.name = 'grass-meadow fog';
      this._lights = { sun, sky, fog, scene };
    }
    scene.add(this._lights.sun, this._lights.sun.target, this._lights.sky);
    this._lights.scene = scene;
    scene.fog = this._lights.fog;
    const r = this.renderer;
    if (!ShaderChunk.tonemapping_pars_fragment.includes(MEADOW_TONE_MAPPING))
      ShaderChunk.tonemapping_pars_fragment = ShaderChunk.tonemapping_pars_fragment.replace(
        /vec3 CustomToneMapping\( vec3 color \) \{ return color; \}/, MEADOW_TONE_MAPPING);
    if (!ShaderChunk.tonemapping_fragment.includes(MEADOW_FOG)) {
      ShaderChunk.tonemapping_fragment = MEADOW_FOG + ShaderChunk.tonemapping_fragment;
      ShaderChunk.fog_fragment = ShaderChunk.fog_fragment.replace(FOG_LINEAR, FOG_NOT_TWICE);
    }
    r.toneMapping = CustomToneMapping;
    r.toneMappingExposure = 1;  // the lights come exposed
    r.outputColorSpace = LinearSRGBColorSpace;  // the tone curve ends with the meadow's gamma
    this._updateLights();
    return { sun: this._lights.sun, sky: this._lights.sky, fog: this._lights.fog };
  }

  _updateLights(camera) {
    if (!this._lights || !this.meadow) return;
    const l = this.meadow.lighting();
    const { sun, sky } = this._lights;
    sun.position.set(l.direction[0] * 100, l.direction[1] * 100, l.direction[2] * 100);
    sun.target.position.set(0, 0, 0);
    sun.color.setRGB(l.color[0], l.color[1], l.color[2], LinearSRGBColorSpace);
    sun.intensity = 1;
    // three divides a hemisphere's light by pi as the meadow's sky term does not.
    const k = Math.PI * l.ambientOcclusion;
    sky.color.setRGB(l.sky[0] * k, l.sky[1] * k, l.sky[2] * k, LinearSRGBColorSpace);
    sky.groundColor.setRGB(l.ground[0] * k, l.ground[1] * k, l.ground[2] * k, LinearSRGBColorSpace);
    sky.intensity = 1;
    // The fog: its rate (MEADOW_FOG's near), its light towards where the camera looks (the light's
    // glow strongest looking towards it), exposed and linear as the lights are.
    const fog = this._lights.fog;
    fog.near = -(l.fogExtinction || 0);
    fog.far = -1;
    let mu = 0;
    if (camera) {
      const e = camera.matrixWorld.elements;  // the camera looks down its -z
      const len = Math.hypot(e[8], e[9], e[10]) || 1;
      mu = -(e[8] * l.direction[0] + e[9] * l.direction[1] + e[10] * l.direction[2]) / len;
    }
    const glow = phaseHG(mu, 0.55), c = l.fogColor || [0, 0, 0], g = l.fogGlow || [0, 0, 0];
    fog.color.setRGB(c[0] + g[0] * glow, c[1] + g[1] * glow, c[2] + g[2] * glow, LinearSRGBColorSpace);
  }

  // The meadow takes `object` (a Mesh, or an Object3D whose meshes it takes) as a shadow caster:
  // three draws it, the meadow lays its shadow on the ground and the grass and clears the grass
  // under its footprint, following its world matrix at every render(). Returns the meshes' ids.
  addObject(object) {
    if (!this.meadow || !object || !object.isObject3D) {
      if (this.meadow) console.warn(`${NAME}: addObject(object): expected a THREE.Object3D`);
      return [];
    }
    if (!this._objects) this._objects = new Map();
    const ids = [];
    object.traverse((m) => {
      if (!m.isMesh || this._objects.has(m) || !m.geometry || !m.geometry.attributes.position) return;
      const g = m.geometry;
      const pos = g.attributes.position;
      if (!g.attributes.normal) g.computeVertexNormals();
      const positions = new Float32Array(pos.count * 3), normals = new Float32Array(pos.count * 3);
      for (let i = 0; i < pos.count; i++) {
        positions.set([pos.getX(i), pos.getY(i), pos.getZ(i)], i * 3);
        normals.set([g.attributes.normal.getX(i), g.attributes.normal.getY(i), g.attributes.normal.getZ(i)], i * 3);
      }
      const id = this.meadow.addMesh({ positions, normals, indices: g.index ? g.index.array : null, drawn: false });
      if (!id) return;
      this._objects.set(m, id);
      ids.push(id);
    });
    this._updateObjects();
    return ids;
  }

  // The meadow lets go of `object`'s meshes (their shadows and footprints).
  removeObject(object) {
    if (!this._objects || !object || !object.isObject3D) return;
    object.traverse((m) => {
      const id = this._objects.get(m);
      if (id === undefined) return;
      if (this.meadow) this.meadow.removeMesh(id);
      this._objects.delete(m);
    });
  }

  _updateObjects() {
    if (!this._objects || !this.meadow) return;
    for (const [m, id] of this._objects) {
      m.updateWorldMatrix(true, false);
      this.meadow.setMeshTransform(id, m.matrixWorld.elements);
      let shown = m.visible;
      for (let o = m.parent; shown && o; o = o.parent) shown = o.visible;
      this.meadow.setMeshVisible(id, shown);
    }
  }

  // `object` (any Object3D: a character, a ball, a wheel) bends the grass where it goes, within
  // `radius` metres of its world position (by default half its footprint's width, from its
  // bounding box), followed at every render(). Only those within 10 m of the camera leave a trail;
  // the setting trampling turns it off.
  addTrampler(object, radius) {
    if (!this.meadow) return;
    if (!object || !object.isObject3D) {
      console.warn(`${NAME}: addTrampler(object): expected a THREE.Object3D`);
      return;
    }
    let r = radius === undefined ? NaN : Number(radius);
    if (radius !== undefined && !(r > 0 && Number.isFinite(r))) {
      console.warn(`${NAME}: addTrampler(object, ${radius}): the radius must be a number of metres above 0; it is taken from the object's size`);
      r = NaN;
    }
    if (!Number.isFinite(r)) {
      const size = new Box3().setFromObject(object).getSize(new Vector3());
      r = Number.isFinite(size.x) && Number.isFinite(size.z) ? Math.min(Math.max(Math.max(size.x, size.z) / 2, 0.1), 3) : 0.5;
    }
    const was = this._tramplers.get(object);
    this._tramplers.set(object, { id: was ? was.id : ++this._tramplerSerial, radius: r });
  }
  removeTrampler(object) { this._tramplers.delete(object); }

  _updateTramplers() {
    const list = [];
    const p = new Vector3();
    for (const [o, t] of this._tramplers) {
      let shown = o.visible;
      for (let q = o.parent; shown && q; q = q.parent) shown = q.visible;
      if (!shown) continue;
      o.getWorldPosition(p);
      list.push({ id: t.id, x: p.x, z: p.z, radius: t.radius });
    }
    this.meadow.setTramplers(list);
  }

  // What the grass is at a world point: {density, height, trampled}.
  grassAt(x, z) { return this.meadow ? this.meadow.grassAt(x, z) : null; }

  // The meadow's light now (createMeadow's lighting()).
  lighting() { return this.meadow ? this.meadow.lighting() : null; }

  heightAt(x, z) { return this.meadow ? this.meadow.heightAt(x, z) : 0; }
  // The land, as on the element and the WebGL2 entry: set({heightmap: URL, grassMap: URL}) and
  // loaded() once they are in; heights or densities from code; clearings; the brush.
  loaded() { return this.meadow ? this.meadow.loaded() : Promise.resolve(null); }
  land() { return this.meadow ? this.meadow.land() : null; }
  setHeightmap(heights, width, height) { return this.meadow ? this.meadow.setHeightmap(heights, width, height) : Promise.reject(new Error(`${NAME}: setHeightmap(): the layer was disposed`)); }
  setGrassMap(density, width, height) { return this.meadow ? this.meadow.setGrassMap(density, width, height) : Promise.reject(new Error(`${NAME}: setGrassMap(): the layer was disposed`)); }
  addClearing(shape) { return this.meadow ? this.meadow.addClearing(shape) : 0; }
  removeClearing(id) { return this.meadow ? this.meadow.removeClearing(id) : false; }
  paintGrass(x, z, radius, density) { if (this.meadow) this.meadow.paintGrass(x, z, radius, density); }
  set(values) { return this.meadow ? this.meadow.set(values) : null; }
  settings() { return this.meadow ? this.meadow.settings() : null; }
  contextLost() { if (this.meadow) this.meadow.contextLost(); }
  contextRestored() { return this.meadow ? this.meadow.contextRestored() : false; }

  // Frees every GL object the meadow made, and nothing of three.js's.
  dispose() {
    if (!this.meadow) return;
    this._objects = null;
    this._tramplers.clear();
    const canvas = this.renderer.domElement;
    if (canvas && canvas.removeEventListener) {
      canvas.removeEventListener('webglcontextlost', this._onLost);
      canvas.removeEventListener('webglcontextrestored', this._onRestored);
    }
    this.meadow.dispose();
    this.meadow = null;
    if (this._lights) {
      for (const l of [this._lights.sun, this._lights.sun.target, this._lights.sky]) l.removeFromParent();
      if (this._lights.scene.fog === this._lights.fog) this._lights.scene.fog = null;
      this._lights.sun.dispose();
      this._lights.sky.dispose();
      this._lights = null;
    }
    this.renderer.resetState();
  }
}
