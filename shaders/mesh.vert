// The embedding program's meshes (grass::MeshDesc, render/Meshes.h): object-space positions and
// normals moved into render space by uModel. Drawn by the G-buffer pass (mesh.frag) and, depth
// only, by the shadow pass (shadow.frag).
#include "common.glsl"

layout(location = LOC_POSITION) in vec3 aPosition;
layout(location = LOC_TEXCOORD) in vec3 aNormal;

uniform mat4 uModel;         // object -> render space
uniform mat3 uNormalMatrix;  // its inverse transpose
uniform mat4 uViewProj;

out vec3 vWorld;
out vec3 vNormal;

void main() {
  vec4 p = uModel * vec4(aPosition, 1.0);
  vWorld = p.xyz;
  vNormal = uNormalMatrix * aNormal;
  gl_Position = uViewProj * p;
}
