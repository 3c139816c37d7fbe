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
import { DirectionalLight, HemisphereLight, LinearSRGBColorSpace, CustomToneMapping, ShaderChunk } from 'three';
import { createMeadow } from './grass-webgl.js';

// The meadow's tone curve (shaders/sky.glsl's acesFilm, then a 2.2 gamma) as three's custom one.
const MEADOW_TONE_MAPPING = 'vec3 CustomToneMapping( vec3 color ) { color *= toneMappingExposure; ' +
  'color = clamp( ( color * ( 2.51 * color + 0.03 ) ) / ( color * ( 2.43 * color + 0.59 ) + 0.14 ), 0.0, 1.0 ); ' +
  'return pow( color, vec3( 1.0 / 2.2 ) ); }';

const NAME = 'grass-meadow/three';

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
    const ok = this.meadow.render({ view: camera.matrixWorldInverse.elements, projection: camera.projectionMatrix.elements,
      framebuffer, width, height, time });
    // three.js caches the GL state; the meadow changed it.
    r.resetState();
    this._updateLights();
    if (target) r.setRenderTarget(target);
    return ok;
  }

  // Adds a DirectionalLight (the sun, or the moon) and a HemisphereLight (the sky above, the lit
  // meadow below) to `scene`, kept as the meadow's light is by every render(), and tone maps the
  // renderer's output as the meadow does: a MeshStandardMaterial of the meadow's albedo then looks
  // as the meadow's own meshes. Returns the two lights.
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
      this._lights = { sun, sky };
    }
    scene.add(this._lights.sun, this._lights.sun.target, this._lights.sky);
    const r = this.renderer;
    if (!ShaderChunk.tonemapping_pars_fragment.includes(MEADOW_TONE_MAPPING))
      ShaderChunk.tonemapping_pars_fragment = ShaderChunk.tonemapping_pars_fragment.replace(
        /vec3 CustomToneMapping\( vec3 color \) \{ return color; \}/, MEADOW_TONE_MAPPING);
    r.toneMapping = CustomToneMapping;
    r.toneMappingExposure = 1;  // the lights come exposed
    r.outputColorSpace = LinearSRGBColorSpace;  // the tone curve ends with the meadow's gamma
    this._updateLights();
    return this._lights;
  }

  _updateLights() {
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

  // What the grass is at a world point: {density, height, trampled}.
  grassAt(x, z) { return this.meadow ? this.meadow.grassAt(x, z) : null; }

  // The meadow's light now (createMeadow's lighting()).
  lighting() { return this.meadow ? this.meadow.lighting() : null; }

  heightAt(x, z) { return this.meadow ? this.meadow.heightAt(x, z) : 0; }
  set(values) { return this.meadow ? this.meadow.set(values) : null; }
  settings() { return this.meadow ? this.meadow.settings() : null; }
  contextLost() { if (this.meadow) this.meadow.contextLost(); }
  contextRestored() { return this.meadow ? this.meadow.contextRestored() : false; }

  // Frees every GL object the meadow made, and nothing of three.js's.
  dispose() {
    if (!this.meadow) return;
    this._objects = null;
    this.meadow.dispose();
    this.meadow = null;
    if (this._lights) {
      for (const l of [this._lights.sun, this._lights.sun.target, this._lights.sky]) l.removeFromParent();
      this._lights.sun.dispose();
      this._lights.sky.dispose();
      this._lights = null;
    }
    this.renderer.resetState();
  }
}
