// Terrain: a grid mesh with per-vertex normals; used by the G-buffer pass and the shadow pass.
#include "common.glsl"

layout(location = LOC_POSITION) in vec3 aPosition;
layout(location = LOC_TEXCOORD) in vec3 aNormal;

uniform mat4 uViewProj;

out vec3 vWorld;
out vec3 vNormal;

void main() {
  vWorld = aPosition;
  vNormal = aNormal;
  gl_Position = uViewProj * vec4(aPosition, 1.0);
}
