// A mesh of the embedding program in the G-buffer: one albedo and roughness a mesh, full ambient
// occlusion, no translucency, indirect specular on (it is not grass). The lighting pass then lights
// and shadows it like the ground.
#include "common.glsl"
#include "gbuffer_out.glsl"

in vec3 vWorld;
in vec3 vNormal;

uniform vec3 uAlbedo;     // linear
uniform float uRoughness;

void main() {
  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;  // seen from inside (an open mesh): light the side in view
  outAlbedo = vec4(encodeAlbedo(uAlbedo), 1.0);
  outNormal = encodeNormal(n, 0.0);
  outMaterial = vec4(clamp(uRoughness, 0.04, 1.0), 1.0, 0.0, 1.0);
}
