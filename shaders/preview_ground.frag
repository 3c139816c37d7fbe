// The start's ground (render/PreviewPass.h): the clipmap's terrain (clipmap.vert) lit by the sun and
// the sky in the meadow's colours, its floor and far meadow, a land's steep rock, and the air's haze
// towards the horizon's colour, tone-mapped as the frame is. No maps, no shadows: it stands in for
// the meadow for the first frames, while the meadow's own programs compile.
#include "common.glsl"

in vec3 vWorld;
in vec3 vNormal;
out vec4 outColor;

uniform vec3 uEye;        // render space
uniform vec3 uSun;        // the light's radiance at the ground, exposed
uniform vec3 uSunDir;
uniform vec3 uSky;        // the sky's light on a level surface / pi, exposed
uniform vec3 uHorizon;    // the haze's colour (exposed)
uniform vec2 uAir;        // per metre: the clear air's haze, the fog's
uniform vec2 uFade;       // metres from the camera: where the drawn terrain's last stretch fades into the haze
uniform float uCover;     // 0..1: the meadow's floor under the blades (groundCover x tint)
uniform float uTint;      // 0..1: the far ground's meadow colour
uniform float uRock;      // 1 on a land (its steep slopes are rock)
uniform float uAmbient;   // the ambientOcclusion setting

vec3 acesFilm(vec3 x) { return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0); }

void main() {
  vec3 n = normalize(vNormal);
  vec3 toEye = uEye - vWorld;
  float d = length(toEye);
  // terrain.frag's colours: the soil, the floor under the blades, the far meadow, the rock.
  vec3 albedo = mix(vec3(0.11, 0.085, 0.06), vec3(0.05, 0.16, 0.012), uCover);
  albedo = mix(albedo, vec3(0.085, 0.16, 0.03), smoothstep(14.0, 45.0, d) * uTint);
  float slopeTan = length(n.xz) / max(n.y, 0.05);
  albedo = mix(albedo, vec3(0.17, 0.16, 0.145) * (0.8 + 0.35 * n.y), uRock * smoothstep(0.84, 1.19, slopeTan));
  float sun = max(dot(n, uSunDir), 0.0);
  vec3 ground = uSky + uSun * max(uSunDir.y, 0.0) / PI;
  vec3 hemi = mix(ground * vec3(0.16, 0.18, 0.08), uSky, n.y * 0.5 + 0.5);
  vec3 color = albedo / PI * uSun * sun + albedo * hemi * 0.7 * uAmbient;
  float through = exp(-d * (uAir.x + uAir.y)) * (1.0 - smoothstep(uFade.x, uFade.y, d));
  color = color * through + uHorizon * (1.0 - through);
  outColor = vec4(pow(acesFilm(color), vec3(1.0 / 2.2)), 1.0);
}
