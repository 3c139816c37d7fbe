// The start's sky (render/PreviewPass.h): shown for the first frames while the meadow's own
// programs compile. A gradient from the horizon's colour to the zenith's with the sun's glow and
// disc, in the colours the CPU works out from the same sky model (scene/Sky.h), tone-mapped as the
// frame is. Small on purpose: it compiles and draws in a few milliseconds on any GPU.
#include "common.glsl"

in vec2 vUV;
out vec4 outColor;

uniform mat4 uInvViewProj;
uniform vec3 uEye;        // render space
uniform vec3 uZenith;     // exposed radiance straight up
uniform vec3 uHorizon;    // ... at the horizon
uniform vec3 uGlow;       // the light's glow through the air (exposed), 0 below the horizon
uniform vec3 uSunDir;     // towards the light
uniform vec3 uSunDisc;    // the disc's radiance (exposed), 0 when it is down

vec3 acesFilm(vec3 x) { return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0); }

void main() {
  vec4 w = uInvViewProj * vec4(vUV * 2.0 - 1.0, 1.0, 1.0);
  vec3 dir = normalize(w.xyz / w.w - uEye);
  float up = max(dir.y, 0.0);
  vec3 sky = mix(uHorizon, uZenith, pow(up, 0.45));
  float mu = dot(dir, uSunDir);
  float g = 0.76, g2 = g * g;
  float x = max(1.0 + g2 - 2.0 * g * mu, 1e-4);
  sky += uGlow * ((1.0 - g2) / (4.0 * PI * x * sqrt(x))) * 0.02 * (1.0 - 0.7 * up);
  sky += uSunDisc * smoothstep(0.99993, 0.99997, mu);
  outColor = vec4(pow(acesFilm(sky), vec3(1.0 / 2.2)), 1.0);
}
