// Grass blades. Two ways to know where a blade stands:
//  - reference (the report's): per-instance attributes root, rotation about y and height multiplier,
//    with attribute divisor 1;
//  - GPU_PLACEMENT: nothing per blade. Blade k = gl_InstanceID of tile uTile stands at the k-th point
//    of the tile's R2 sequence, its rotation and height from a hash, its root on the terrain read
//    from the height texture: bit for bit what scene/GrassField.cpp computes on the CPU. Far blades
//    thin out by rank and widen to keep coverage (scene/GrassLod.h).
// Either way the blade bends along a circular arc by its own lean plus the wind; the normal is the
// "up" vector bent the same way (the report's upward grass normal), with the face normal for the frag.
#include "common.glsl"
#include "wind.glsl"
#include "trample.glsl"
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
// gl_DrawID: (origin x, origin z, blades in the tile, tile * 17 + sub-cell + 1).
uniform vec4 uDraws[MULTI_DRAW];
#else
uniform vec2 uTileOrigin;
uniform uint uTile;
uniform float uTileBlades;     // blades in this tile at full density
uniform int uSubCell;          // -1: instance = blade of the tile; else instance = blade of this sub-cell
#endif
uniform float uTileSize;
uniform uint uSeed;
uniform highp sampler2D uHeightMap;  // RGBA32F, cells^2: each cell's corner heights h00, h10, h01, h11
uniform vec2 uFieldMin;
uniform float uCellSize;
uniform int uCells;
uniform vec3 uCameraPos;
uniform vec3 uDensity;         // full-density distance, minimum density, fade band

// The drawn terrain surface at p, interpolated on the same triangles as scene::Terrain::heightAt.
float terrainHeight(vec2 p) {
  vec2 g = clamp((p - uFieldMin) / uCellSize, vec2(0.0), vec2(float(uCells)));
  ivec2 c = min(ivec2(g), ivec2(uCells - 1));
  vec2 f = g - vec2(c);
  vec4 h = texelFetch(uHeightMap, c, 0);
  float h00 = h.x, h10 = h.y, h01 = h.z, h11 = h.w;
  return f.x >= f.y ? h00 + f.x * (h10 - h00) + f.y * (h11 - h10) : h00 + f.y * (h01 - h00) + f.x * (h11 - h01);
}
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
  vec4 draw = uDraws[gl_DrawID];
  vec2 uTileOrigin = draw.xy;
  float uTileBlades = draw.z;
  uint packed = uint(draw.w);
  uint uTile = packed / 17u;
  int uSubCell = int(packed % 17u) - 1;
#endif
  uint k = uSubCell < 0 ? uint(gl_InstanceID) : uint(gl_InstanceID) * 16u + uint(uSubCell);
  uint cell = k % 16u, j = k / 16u;
  uint n = hash32((uTile * 16u + cell) * 0x9E3779B9u ^ uSeed) + j;
  vec2 r2 = vec2(float((n * 3242174889u) >> 8), float((n * 2447445414u) >> 8)) * (1.0 / 16777216.0);
  float sub = uTileSize / 4.0;
  vec2 p = uTileOrigin + vec2(float(cell % 4u), float(cell / 4u)) * sub + r2 * sub;
  uint h = hash32(uTile * 65537u + k * 2654435761u + uSeed);
  vec3 root = vec3(p.x, terrainHeight(p), p.y);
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
#else
  vec3 root = iRoot;
  float rotation = iRotation;
  float heightMul = iHeight;
  float keep = 1.0;
  float widen = 1.0;
#endif

  float variation = positionHash(root.xz);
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
