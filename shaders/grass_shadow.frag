// Shadow pass for grass: the blade outline (tapered tip) cuts out of the shadow as it does on screen.
#include "common.glsl"

in vec2 vUV;
in vec3 vWorld;

uniform sampler2D uGrassAlbedo;
#ifdef POINT_SHADOW
uniform vec3 uLightPos;
uniform float uLightFar;
#endif

void main() {
  if (texture(uGrassAlbedo, vUV).a < 0.5) discard;
#ifdef POINT_SHADOW
  gl_FragDepth = clamp(length(vWorld - uLightPos) / uLightFar, 0.0, 1.0);
#endif
}
