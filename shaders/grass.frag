// Grass G-buffer: albedo along the blade with per-blade tint, its own roughness, AO (dark roots) and
// translucency; the normal mostly "up" (bent with the blade) and a little of the face, so lit blades
// read as round; indirect specular is switched off for grass (normal.w = 1), as the report explains.
#include "common.glsl"
#include "gbuffer_out.glsl"

in vec2 vUV;
in vec3 vUp;
in vec3 vFace;
in vec3 vWorld;
in float vVariation;

uniform sampler2D uGrassAlbedo;
uniform sampler2D uGrassMaterial;

void main() {
  vec4 albedo = texture(uGrassAlbedo, vUV);
  if (albedo.a < 0.5) discard;  // the tapered tip
  vec3 m = texture(uGrassMaterial, vUV).rgb;
  vec3 tint = mix(vec3(0.85, 1.0, 0.75), vec3(1.15, 1.02, 0.8), vVariation);
  vec3 face = gl_FrontFacing ? vFace : -vFace;
  vec3 n = normalize(normalize(vUp) + 0.45 * face);
  outAlbedo = vec4(encodeAlbedo(albedo.rgb * tint), 1.0);
  outNormal = encodeNormal(n, 1.0);
  outMaterial = vec4(m.r, m.g, m.b, 1.0);
}
