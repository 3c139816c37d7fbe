// Grass blades, instanced as the report does it: a 5-vertex blade (position + texture coordinate,
// no normals), per-instance root, rotation about y and height multiplier with attribute divisor 1.
// Each blade bends along a circular arc by its own lean plus the wind; the normal is the "up" vector
// bent the same way (the report's upward grass normal), with the blade's face normal for the frag.
#include "common.glsl"
#include "wind.glsl"

layout(location = LOC_POSITION) in vec3 aPosition;   // x across [-0.5, 0.5], y along [0, 1]
layout(location = LOC_TEXCOORD) in vec2 aTexCoord;
layout(location = LOC_INSTANCE_ROOT) in vec3 iRoot;
layout(location = LOC_INSTANCE_ROTATION) in float iRotation;
layout(location = LOC_INSTANCE_HEIGHT) in float iHeight;

uniform mat4 uViewProj;
uniform float uBladeHeight;
uniform float uBladeWidth;

out vec2 vUV;
out vec3 vUp;
out vec3 vFace;
out vec3 vWorld;
out float vVariation;

void main() {
  float variation = positionHash(iRoot.xz);
  float height = uBladeHeight * iHeight;
  float width = uBladeWidth * (0.75 + 0.5 * variation);

  vec3 side = vec3(cos(iRotation), 0.0, -sin(iRotation));
  vec2 facing = vec2(sin(iRotation), cos(iRotation));

  // Total bend: a static lean along the blade's facing plus the wind.
  vec2 bend = facing * (0.15 + 0.35 * variation) + windBend(iRoot.xz, variation);
  float phi = max(length(bend), 1e-4);
  vec2 dir = bend / phi;

  // Point at fraction t of an arc of length `height` bending by phi in direction dir.
  float t = aPosition.y;
  float a = phi * t;
  float horizontal = height * (1.0 - cos(a)) / phi;
  float vertical = height * sin(a) / phi;
  vec3 world = iRoot + side * (aPosition.x * width) + vec3(dir.x * horizontal, vertical, dir.y * horizontal);

  vec3 tangent = vec3(dir.x * sin(a), cos(a), dir.y * sin(a));
  vUp = tangent;
  vFace = normalize(cross(side, tangent));
  vUV = aTexCoord;
  vWorld = world;
  vVariation = variation;
  gl_Position = uViewProj * vec4(world, 1.0);
}
