// The multiple-scattering LUT (32 x 32), after Hillaire 2020: for a point (its altitude, y) lit by
// a unit sun (its cosine to the zenith, x), the light that reaches it after two or more bounces in
// the air, as the geometric series of the second order's isotropic share. The sky-view pass adds it
// to single scattering, so the sky's blue deepens and twilight stays lit without path tracing.
#include "common.glsl"
#include "atmosphere.glsl"

in vec2 vUV;
out vec4 outColor;

uniform sampler2D uTransmittance;

vec3 transmittanceTo(float r, float mu) {
  if (hitsGround(r, mu)) return vec3(0.0);
  return decodeLut(texture(uTransmittance, transmittanceUv(r, mu)).rgb);
}

void main() {
  float muS = vUV.x * 2.0 - 1.0;
  float r = uRadii.x + clamp(vUV.y, 0.0, 1.0) * (uRadii.y - uRadii.x) + 0.01;
  vec3 sun = vec3(sqrt(max(1.0 - muS * muS, 0.0)), muS, 0.0);
  vec3 second = vec3(0.0), transfer = vec3(0.0);
  const int kDirs = 8;  // 8 x 8 directions over the sphere
  const int kSteps = 20;
  for (int i = 0; i < kDirs; ++i)
    for (int j = 0; j < kDirs; ++j) {
      float cosTheta = 1.0 - 2.0 * (float(i) + 0.5) / float(kDirs);
      float sinTheta = sqrt(max(1.0 - cosTheta * cosTheta, 0.0));
      float phi = 2.0 * PI * (float(j) + 0.5) / float(kDirs);
      vec3 dir = vec3(sinTheta * cos(phi), cosTheta, sinTheta * sin(phi));
      float ground = hitsGround(r, dir.y) ? raySphere(r, dir.y, uRadii.x) : -1.0;
      float len = ground > 0.0 ? ground : max(raySphere(r, dir.y, uRadii.y), 0.0);
      float dt = len / float(kSteps);
      vec3 T = vec3(1.0), L = vec3(0.0), F = vec3(0.0);
      for (int k = 0; k < kSteps; ++k) {
        vec3 p = vec3(0.0, r, 0.0) + dir * ((float(k) + 0.5) * dt);
        float rp = length(p);
        Medium m = mediumAt(rp);
        vec3 scatter = m.scatterRayleigh + vec3(m.scatterMie);
        vec3 stepT = exp(-m.extinction * dt);
        vec3 integral = (1.0 - stepT) / max(m.extinction, vec3(1e-7));
        vec3 sunT = transmittanceTo(rp, dot(p / rp, sun));
        L += T * integral * scatter * sunT / (4.0 * PI);
        F += T * integral * scatter;
        T *= stepT;
      }
      if (ground > 0.0) {
        vec3 p = vec3(0.0, r, 0.0) + dir * ground;
        vec3 up = normalize(p);
        float c = dot(up, sun);
        L += T * transmittanceTo(uRadii.x, c) * max(c, 0.0) * uGroundAlbedo / PI;
      }
      // Each direction carries 1 / 64 of the sphere; isotropic phase (1 / 4pi) over 4pi sr.
      second += L / float(kDirs * kDirs);
      transfer += F / float(kDirs * kDirs);
    }
  vec3 psi = second / max(1.0 - transfer, vec3(1e-3));
  outColor = encodeLut(psi);
}
