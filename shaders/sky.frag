// The sky's pixels: where the G-buffer holds no geometry. The lighting pass draws the lit scene only
// where there is geometry (depth-tested against a copy of the G-buffer's depth), and this cheap pass
// fills the rest with the sky, exactly as the lighting shader's own sky branch would (same view ray,
// reconstructed at the far plane through the same inverse view-projection).
#include "common.glsl"
#include "sky.glsl"
#ifdef FOG
#include "fog.glsl"
#endif

in vec2 vUV;
out vec4 outColor;

uniform mat4 uInvViewProj;

void main() {
  vec4 w = uInvViewProj * vec4(vUV * 2.0 - 1.0, 1.0, 1.0);
  vec3 world = w.xyz / w.w;
  vec3 dir = -normalize(uCameraPos - world);
#ifdef FOG
  // The sky through the fog: a ray towards the horizon crosses the most of it.
  outColor = vec4(pow(acesFilm(fogged(skyRadiance(dir), dir, kSkyFogReach)), vec3(1.0 / 2.2)), 1.0);
#else
  outColor = skyPixel(dir);
#endif
}
