// The endless terrain: one level of the clipmap (scene/Clipmap.h). The grid vertex (0..N on each
// axis) is placed at its level's window, its height read from the level's texture, and, with
// distance, morphed towards the next coarser grid: an odd vertex slides onto its even neighbour and
// takes its height and the coarser level's normal, so at the window's border it is exactly the
// coarser level's vertex and the two levels meet without a crack or a seam in the lighting.
#include "common.glsl"
#include "clipmap.glsl"

layout(location = LOC_POSITION) in vec2 aGrid;

uniform int uLevel;
uniform mat4 uViewProj;
uniform vec3 uCameraPos;   // render space

out vec3 vWorld;
out vec3 vNormal;

vec3 slopeNormal(vec4 v) { return vec3(-v.y, 1.0, -v.z); }

void main() {
  ivec2 g = ivec2(aGrid);
  ivec2 rel = uLevels[uLevel].xy + g;
  float s = levelSpacing(uLevel);
  vec2 p = vec2(rel) * s;
  float a = levelMorph(uLevel, max(abs(p.x - uCameraPos.x), abs(p.y - uCameraPos.z)));
  // The window's corner is even, so g's parity is the world grid's.
  ivec2 odd = g & 1;
  ivec2 evenRel = rel - odd;
  vec4 v = levelVertex(uLevel, rel);
  float h = v.x;
  vec3 n = slopeNormal(v);
  if (a > 0.0) {
    float he = levelVertex(uLevel, evenRel).x;
    h = a >= 1.0 ? he : h + (he - h) * a;
    // The coarser level's normal at the even neighbour (its own vertex there).
    vec3 nc = slopeNormal(levelVertex(uLevel + 1, evenRel / 2));
    n = a >= 1.0 ? nc : mix(n, nc, a);
  }
  vec2 xz = (vec2(uLevels[uLevel].xy) + vec2(g) - vec2(odd) * a) * s;
  vWorld = vec3(xz.x, h, xz.y);
  vNormal = normalize(n);
  gl_Position = uViewProj * vec4(vWorld, 1.0);
}
