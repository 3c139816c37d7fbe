// The sky-view LUT (192 x 108): the sky's radiance seen from the ground in every direction, single
// scattering of the sun and the moon (each with its phase and its transmittance) plus multiple
// scattering from its LUT, marched along each view ray. Exposed (scene/Sky.h's exposure), so one
// half-float range holds noon and moonlight. Recomputed only when the sun, the air or the exposure
// change; sky.glsl reads it for the sky's pixels, the indirect light and the far hills' haze.
#include "common.glsl"
#include "atmosphere.glsl"

in vec2 vUV;
out vec4 outColor;

uniform sampler2D uTransmittance;
uniform sampler2D uMultiScatter;
uniform vec3 uSunDir;      // towards the sun
uniform vec3 uSunTop;      // the sun above the air, exposed
uniform vec3 uMoonDir;
uniform vec3 uMoonTop;     // the moon above the air, exposed
uniform vec3 uNightGlow;   // the night sky's own light (airglow, starlight), exposed

vec3 transmittanceTo(float r, float mu) {
  if (hitsGround(r, mu)) return vec3(0.0);
  return decodeLut(texture(uTransmittance, transmittanceUv(r, mu)).rgb);
}
vec3 multiScatter(float r, float muS) {
  vec2 uv = vec2(muS * 0.5 + 0.5, (r - uRadii.x) / (uRadii.y - uRadii.x));
  return decodeLut(texture(uMultiScatter, uv).rgb);
}

void main() {
  float viewZenithCos, azimuthCos;
  skyViewDirection(vUV, viewZenithCos, azimuthCos);
  float s = sqrt(max(1.0 - viewZenithCos * viewZenithCos, 0.0));
  float sa = sqrt(max(1.0 - azimuthCos * azimuthCos, 0.0));
  // The sun lies in the x-y plane (azimuth 0); the moon opposite it in azimuth.
  vec3 dir = vec3(s * azimuthCos, viewZenithCos, s * sa);
  vec3 sun = normalize(vec3(sqrt(max(1.0 - uSunDir.y * uSunDir.y, 0.0)), uSunDir.y, 0.0));
  vec3 moon = normalize(vec3(-sqrt(max(1.0 - uMoonDir.y * uMoonDir.y, 0.0)), uMoonDir.y, 0.0));

  float r = uRadii.x + kViewAltitude;
  // Every row looks above the horizon (atmosphere.glsl: skyViewUv): the ray leaves through the top.
  float len = min(max(raySphere(r, dir.y, uRadii.y), 0.0), 600.0);
  float cSun = dot(dir, sun), cMoon = dot(dir, moon);
  float phaseRS = rayleighPhase(cSun), phaseMS = miePhase(cSun);
  float phaseRM = rayleighPhase(cMoon), phaseMM = miePhase(cMoon);
  const int kSteps = 30;
  vec3 T = vec3(1.0), L = vec3(0.0);
  float t0 = 0.0;
  for (int i = 0; i < kSteps; ++i) {
    // Steps crowd near the viewer, where the air is densest.
    float t1 = len * pow((float(i) + 1.0) / float(kSteps), 2.0);
    float dt = t1 - t0;
    vec3 p = vec3(0.0, r, 0.0) + dir * (0.5 * (t0 + t1));
    t0 = t1;
    float rp = length(p);
    vec3 up = p / rp;
    Medium m = mediumAt(rp);
    vec3 scatter = m.scatterRayleigh + vec3(m.scatterMie);
    float muSun = dot(up, sun), muMoon = dot(up, moon);
    vec3 light = uSunTop * (transmittanceTo(rp, muSun) * (m.scatterRayleigh * phaseRS + m.scatterMie * phaseMS) +
                            multiScatter(rp, muSun) * scatter);
    light += uMoonTop * (transmittanceTo(rp, muMoon) * (m.scatterRayleigh * phaseRM + m.scatterMie * phaseMM) +
                         multiScatter(rp, muMoon) * scatter);
    vec3 stepT = exp(-m.extinction * dt);
    L += T * light * (1.0 - stepT) / max(m.extinction, vec3(1e-7));
    T *= stepT;
  }
  // The night's own glow, strongest towards the horizon (a longer path through the glowing layer).
  L += uNightGlow * (1.0 + 2.0 * (1.0 - abs(dir.y)));
  outColor = encodeLut(L);
}
