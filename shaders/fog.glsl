// Height fog (the fog setting, docs/WEATHER.md): mist whose density falls off exponentially with
// height above a base near the valley floors, so it pools in the valleys and the hilltops stand
// above it, plus a thin even part that lowers the far hills' contrast. Lit by the same sun (or
// moon) and sky as everything else: the sky's light from all round and the light's forward glow
// around its direction. The optical depth along a straight ray through such a medium has a closed
// form (no marching). Needs sky.glsl (skyAmbient, phaseHG). Compiled in with FOG only.
uniform vec3 uFog;        // per metre at the base: the mist, the haze; the base's height (render space)
uniform vec3 uFogLight;   // the shadow-casting light's radiance at the ground, exposed (uLightColor)
uniform vec3 uFogLightDir;
const float kFogHeight = 3.0;     // metres: the mist's density falls by a factor e every this much higher
const float kHazeHeight = 120.0;  // ... and the haze's
#define kSkyFogReach uAir.z  // metres of fog in front of the sky: as far as the terrain is drawn

// The optical depth of a layer of density `density` at height h0 above its base falling off with
// `scale`, along `dist` metres of a ray climbing `dirY` a metre: density e^(-h/scale) integrated,
// dist times the falloff's mean over the ray, (1 - e^-k) / k (no division by 0 when level; a ray
// steeply down is held at k = -30, beyond any ray from the camera to the ground).
float layerDepth(float density, float scale, float h0, float dirY, float dist) {
  float k = max(dirY * dist / scale, -30.0);
  float mean = abs(k) > 1e-3 ? (1.0 - exp(-k)) / k : 1.0 - 0.5 * k;
  return density * exp(-h0 / scale) * dist * mean;
}

// The fog's optical depth from `from` along the unit direction `dir` for `dist` metres.
float fogDepth(vec3 from, vec3 dir, float dist) {
  float h0 = from.y - uFog.z;
  return layerDepth(uFog.x, kFogHeight, h0, dir.y, dist) + layerDepth(uFog.y, kHazeHeight, h0, dir.y, dist);
}

// `color` (exposed radiance) seen through the fog from the camera along `dir` over `dist` metres.
vec3 fogged(vec3 color, vec3 dir, float dist) {
  float through = exp(-min(fogDepth(uCameraPos, dir, dist), 60.0));
  vec3 light = skyAmbient() + uFogLight * (0.03 + 1.0 * phaseHG(dot(dir, uFogLightDir), 0.55)) * step(0.0, uFogLightDir.y);
  return color * through + light * (1.0 - through);
}
