// The transmittance LUT (256 x 64): the share of light that crosses the air from a point (its
// radius, y) along a direction (its cosine to the zenith, x) to space. Computed once for the air
// the settings give (skyColor tints it); every other atmosphere pass reads it.
#include "common.glsl"
#include "atmosphere.glsl"

in vec2 vUV;
out vec4 outColor;

void main() {
  float r, mu;
  transmittanceRMu(vUV, r, mu);
  float len = max(raySphere(r, mu, uRadii.y), 0.0);
  vec3 depth = vec3(0.0);
  const int kSteps = 40;
  for (int i = 0; i < kSteps; ++i) {
    float t = len * (float(i) + 0.5) / float(kSteps);
    float ri = sqrt(r * r + t * t + 2.0 * r * mu * t);
    depth += mediumAt(ri).extinction * (len / float(kSteps));
  }
  outColor = encodeLut(exp(-depth));
}
