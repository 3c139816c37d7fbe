// Water (Settings::waterLevel) into the G-buffer after the ground: its plane out to the horizon
// (water.vert), depth-tested, so the ground and the blades in front of it stay and it hides the
// ground under it. The lighting pass then shades it as any surface: the
// sky's reflection weighed by Fresnel (nearly a mirror at grazing angles), the sun's glint on the
// ripples, the shadows, the haze and the fog.
//   The surface's normal is the sum of a few deep-water waves round the wind's heading
// (scene/Water.h), their slopes raised where a gust passes (cat's paws). A wave shorter than about
// four pixels is faded out and its slope variance goes into the roughness instead, so the far
// water is a blurred mirror rather than flickering noise.
//   Its colour is what comes up through the water: the bed (wet soil) through the depth the light
// travels down to it and back up to the eye, red absorbed first, deepening to the water's own dark
// teal; the depth is the water's level minus the ground's drawn height (clipmap.glsl), so it
// shallows towards a shore exactly where the ground meets it.
#include "common.glsl"
#include "gbuffer_out.glsl"
#include "clipmap.glsl"
#include "wind.glsl"

uniform mat4 uInvViewProj;    // the G-buffer's (jittered) view-projection, inverted
uniform mat4 uViewProj;
uniform vec3 uCameraPos;      // render space
uniform float uWaterLevel;    // render space (world y)
uniform float uPixelAngle;    // radians a pixel spans
uniform vec2 uInvSize;        // 1 / the G-buffer's size
uniform vec4 uWaves[WAVE_COUNT];  // wave vector (xy), slope (z), phase at the render origin (w)
uniform float uRain;          // 0..1: raindrops roughen the surface

void main() {
  // The point on the plane under this pixel, from its ray (exact at any distance, where the quad's
  // interpolated positions would not be).
  vec2 ndc = gl_FragCoord.xy * uInvSize * 2.0 - 1.0;
  vec4 w = uInvViewProj * vec4(ndc, 1.0, 1.0);
  vec3 dir = normalize(w.xyz / w.w - uCameraPos);
  float above = uCameraPos.y - uWaterLevel;
  float t = -above / (abs(dir.y) > 1e-6 ? dir.y : -1e-6 * sign(above));
  vec3 p = uCameraPos + dir * t;
  // Dry land: the ground stands above the surface here and hides it in the depth test; at the
  // shore's last centimetres the discard spares the two their fight over depth.
  float bed = terrainHeightAnywhere(p.xz, uCameraPos);
  float depth = uWaterLevel - bed;
  if (depth <= 0.0) discard;

  // The ripples. A pixel's footprint on the water: its angle times the distance, stretched by the
  // grazing angle along the view.
  float footprint = uPixelAngle * t / max(abs(dir.y), 0.05);
  float gust = 0.55 + 0.9 * gustAt(p.xz) * uGustiness;
  vec2 slope = vec2(0.0);
  float lost = 0.0;  // slope variance of the waves too short to show
  for (int i = 0; i < WAVE_COUNT; ++i) {
    vec4 wave = uWaves[i];
    float k = length(wave.xy);
    float wavelength = 6.2831853 / k;
    float keep = 1.0 - smoothstep(0.125, 0.25, footprint / wavelength);
    float s = wave.z * gust;
    slope += wave.xy / k * (s * keep * cos(dot(wave.xy, p.xz) + wave.w));
    lost += 0.5 * s * s * (1.0 - keep * keep);
  }
  // The shore calms the water (the waves shoal and break before the last few centimetres).
  slope *= smoothstep(0.0, 0.4, depth);
  vec3 n = normalize(vec3(-slope.x, 1.0, -slope.y));
  if (above < 0.0) n = -n;  // seen from below
  // Roughness: a calm surface's, widened by the filtered waves (GGX alpha^2 ~ 2 x slope variance)
  // and by the rain's drops.
  // The ripples shorter than the shortest wave (capillary waves) roughen it with the wind.
  float alpha = sqrt(0.0025 + 0.0012 * uWindSpeed + 2.0 * lost) + 0.25 * uRain;
  float rough = clamp(sqrt(alpha), 0.05, 1.0);

  // What comes up through the water: the bed through the path down and back, the water's own colour.
  vec3 absorb = vec3(0.45, 0.11, 0.075);  // per metre: red goes first
  float path = depth * (1.0 + 1.0 / max(abs(dir.y), 0.15));
  vec3 through = exp(-absorb * path);
  vec3 bedColor = vec3(0.085, 0.075, 0.055);  // wet silt and sand
  vec3 body = vec3(0.006, 0.022, 0.026);
  vec3 albedo = bedColor * through + body * (1.0 - through);

  outAlbedo = vec4(encodeAlbedo(albedo), 1.0);
  outNormal = encodeNormal(n, 0.0);
  outMaterial = vec4(rough, 1.0, 0.0, 1.0);
}
