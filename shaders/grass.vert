// Grass blades. Two ways to know where a blade stands:
//  - reference (the report's): per-instance attributes root, rotation about y and height multiplier,
//    with attribute divisor 1;
//  - GPU_PLACEMENT: nothing per blade. Blade k = gl_InstanceID of a tile stands at the k-th point of
//    the tile's R2 sequence seeded by the tile's hash, its rotation and height from a hash, its root
//    on the terrain read from the clipmap's heights: bit for bit what scene/GrassField.cpp computes
//    on the CPU. Positions are relative to the render origin (scene/WorldOrigin.h), so blades stand
//    as still at 100 km as at the start. Far blades thin out by rank and widen to keep coverage, and
//    fade out before the grass distance (scene/GrassLod.h).
// Either way the blade bends along a circular arc by its own lean plus the wind; the normal is the
// "up" vector bent the same way (the report's upward grass normal), with the face normal for the frag.
#include "common.glsl"
#include "wind.glsl"
#include "trample.glsl"
#ifdef GPU_PLACEMENT
#include "clipmap.glsl"
#endif
#ifndef WIDEN_CAP
#define WIDEN_CAP 1.0
#endif
// Geometric anti-aliasing: the narrowest a blade's base may be on screen, in pixels (a tapering
// blade then covers about a pixel on average).
#define MIN_BLADE_PIXELS 1.5

layout(location = LOC_POSITION) in vec3 aPosition;   // x across [-0.5, 0.5], y along [0, 1]
layout(location = LOC_TEXCOORD) in vec2 aTexCoord;

#ifdef GPU_PLACEMENT
#ifdef MULTI_DRAW
// One multi-draw call covers up to MULTI_DRAW draws; each reads its tile from this table by
// gl_DrawID: (corner x, corner z as float bits, the tile's hash, blades in the tile * 32 + sub-cell + 1).
uniform highp uvec4 uDraws[MULTI_DRAW];
#else
uniform vec2 uTileOrigin;      // the tile's corner, render space
uniform uint uTileHash;
uniform float uTileBlades;     // blades in this tile at full density
uniform int uSubCell;          // -1: instance = blade of the tile; else instance = blade of this sub-cell
#endif
uniform uint uSeed;
uniform vec3 uCameraPos;
uniform vec4 uDensity;         // full-density distance, minimum density, fade band, grass distance
uniform float uGrassFade;      // metres over which blades shrink away before the grass distance
const float kSubCell = 2.5;    // scene::kSubCellSize
#else
layout(location = LOC_INSTANCE_ROOT) in vec3 iRoot;
layout(location = LOC_INSTANCE_ROTATION) in float iRotation;
layout(location = LOC_INSTANCE_HEIGHT) in float iHeight;
#endif

uniform mat4 uViewProj;
uniform float uBladeHeight;
uniform float uBladeWidth;
uniform float uPixelScale;     // metres per pixel at 1 m of view depth; 0: no minimum width (shadow maps)

out vec2 vUV;
out vec3 vUp;
out vec3 vFace;
out vec3 vWorld;
out float vVariation;
out float vCoverage;           // < 1 where the blade was widened to the minimum width
out float vAcross;             // -1 / +1 on the drawn side edges, 0 on the midrib and at the tip
out float vHalfWidth;          // the blade's own half width here, metres
out float vPixel;              // metres per pixel at the blade (0: no soft edges)

void main() {
#ifdef GPU_PLACEMENT
#ifdef MULTI_DRAW
  uvec4 draw = uDraws[gl_DrawID];
  vec2 uTileOrigin = uintBitsToFloat(draw.xy);
  uint uTileHash = draw.z;
  float uTileBlades = float(draw.w >> 5u);
  int uSubCell = int(draw.w & 31u) - 1;
#endif
  uint k = uSubCell < 0 ? uint(gl_InstanceID) : uint(gl_InstanceID) * 16u + uint(uSubCell);
  uint cell = k % 16u, j = k / 16u;
  uint n = hash32((uTileHash * 16u + cell) * 0x9E3779B9u ^ uSeed) + j;
  vec2 r2 = vec2(float((n * 3242174889u) >> 8), float((n * 2447445414u) >> 8)) * (1.0 / 16777216.0);
  vec2 p = uTileOrigin + (vec2(float(cell % 4u), float(cell / 4u)) * kSubCell + r2 * kSubCell);
  uint h = hash32(uTileHash * 65537u + k * 2654435761u + uSeed);
  vec3 root = vec3(p.x, terrainHeightAt(p, uCameraPos, 2), p.y);
  float rotation = unitFloat(h) * 6.28318530718;
  float heightMul = 0.6 + 0.8 * unitFloat(hash32(h));

  // Thinning with distance: blades ranked past the density at their distance shrink away over the
  // fade band; the survivors widen so the meadow keeps its coverage.
  float dist = distance(root.xz, uCameraPos.xz);
  float density = dist <= uDensity.x ? 1.0 : max(uDensity.x * uDensity.x / (dist * dist), uDensity.y);
  float rank = (float(k) + 0.5) / uTileBlades;
  float keep = clamp((density * (1.0 + uDensity.z) - rank) / (density * uDensity.z), 0.0, 1.0);
  // Coverage needs width * count to stay: widen by 1 / density, up to 3.5 times (wider blades read
  // as cards); the terrain takes on the grass's colour in the distance for the rest.
  float widen = min(1.0 / density, WIDEN_CAP);
  // Before the grass distance every blade shrinks away; the ground beyond wears the meadow's colour.
  keep *= clamp((uDensity.w - dist) / uGrassFade, 0.0, 1.0);
#else
  vec3 root = iRoot;
  float rotation = iRotation;
  float heightMul = iHeight;
  float keep = 1.0;
  float widen = 1.0;
#endif

  // Per-blade variation from the bits of the rotation's hash the rotation hardly uses (the same in
  // both modes, wherever the render origin is).
  float variation = fract(rotation * 5.09295818);
  float height = uBladeHeight * heightMul * keep;
  float width = uBladeWidth * (0.75 + 0.5 * variation) * widen * keep;
  // Below the minimum width on screen the blade keeps that width and fades its coverage instead
  // (dithered in grass.frag), so thin far blades neither shimmer nor vanish between pixels.
  float pixel = uPixelScale * (uViewProj * vec4(root, 1.0)).w;
  float coverage = 1.0;
  if (width < MIN_BLADE_PIXELS * pixel) {
    coverage = width / (MIN_BLADE_PIXELS * pixel);
    width = MIN_BLADE_PIXELS * pixel;
  }

  vec3 side = vec3(cos(rotation), 0.0, -sin(rotation));
  vec2 facing = vec2(sin(rotation), cos(rotation));

  // Total bend: a static lean along the blade's facing plus the wind, plus the walker's push.
  vec2 bend = facing * (0.15 + 0.35 * variation) + windBend(root.xz, variation) + trampleBend(root.xz);
  float phi = clamp(length(bend), 1e-4, 1.5);
  vec2 dir = bend / max(length(bend), 1e-4);

  // Point at fraction t of an arc of length `height` bending by phi in direction dir.
  float t = aPosition.y;
  float a = phi * t;
  float horizontal = height * (1.0 - cos(a)) / phi;
  float vertical = height * sin(a) / phi;
  // Soft edges: the strip is drawn half a pixel wider on each side, and grass.frag turns each
  // pixel's distance to the blade's own edge into coverage (so the blade keeps its width on average).
  float across = aPosition.x * width + sign(aPosition.x) * 0.5 * pixel;
  vec3 world = root + side * across + vec3(dir.x * horizontal, vertical, dir.y * horizontal);

  vec3 tangent = vec3(dir.x * sin(a), cos(a), dir.y * sin(a));
  vUp = tangent;
  vFace = normalize(cross(side, tangent));
  vUV = aTexCoord;
  vWorld = world;
  vVariation = variation;
  vCoverage = coverage;
  vAcross = sign(aPosition.x);
  vHalfWidth = abs(aPosition.x) * width;
  vPixel = pixel;
  gl_Position = uViewProj * vec4(world, 1.0);
}
