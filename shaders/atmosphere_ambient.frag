// The sky's light on the scene (1 x 1): the sky-view LUT integrated over the upper hemisphere,
// cosine-weighted (16 azimuths x 8 elevations), as the radiance of a uniform sky that gives a level
// surface the same light (irradiance / pi). The lighting pass reads it for the indirect light and
// the blades' translucency, so both follow the sky at every hour.
#include "common.glsl"
#include "atmosphere.glsl"

out vec4 outColor;

uniform sampler2D uSkyView;

void main() {
  vec3 sum = vec3(0.0);
  const int kEl = 8, kAz = 16;
  for (int e = 0; e < kEl; ++e) {
    // Uniform in cos^2 of the zenith angle: cosine-weighted samples, so the mean is E / pi.
    float c = sqrt((float(e) + 0.5) / float(kEl));
    for (int a = 0; a < kAz; ++a) {
      float az = cos(PI * (float(a) + 0.5) / float(kAz));
      sum += decodeLut(texture(uSkyView, skyViewUv(c, az)).rgb);
    }
  }
  outColor = encodeLut(sum / float(kEl * kAz));
}
