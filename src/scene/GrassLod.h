// Level of detail for the optimized grass path, chosen per tile from its distance to the camera.
//
// Why these choices:
//  - Geometry: a blade is a strip of `segments` quads plus a tip triangle (2 * segments + 1
//    vertices) bent along a circular arc. Near blades (LOD 0, 7 segments, 15 vertices) show the
//    curve; at mid range 3 segments (7 vertices) are indistinguishable; far blades are single
//    triangles (3 vertices), a few pixels tall, where only colour and coverage matter.
//  - Density: the number of blades a pixel covers grows with the square of the distance, so beyond
//    kFullDensityDistance the drawn fraction falls as (kFullDensityDistance / d)^2, down to
//    kMinDensity. Blades stand on an R2 sequence, so drawing a tile's first n blades thins it
//    evenly. Blades keep their width (grass.vert's WIDEN_CAP is 1) but never get narrower on screen
//    than MIN_BLADE_PIXELS, and the terrain under far grass takes on the grass's colour
//    (terrain.frag), as the eye expects. However dense the meadow, the caps of ScreenDensity.h
//    bound what is drawn by what the screen can show.
//  - No popping: each blade compares its own rank in the tile (k / n) with the density at its own
//    distance and shrinks to nothing over a band before it is dropped, so blades fade in and out
//    smoothly while the camera moves; the per-tile instance count only trims blades that are
//    already invisible.
//  - Reach: blades are drawn out to kGrassDistance and shrink away over its last kGrassFadeLength
//    metres; beyond, the ground itself wears the meadow's colour and response (terrain.frag).
//  - Shadows: grass casts into the shadow map only within kGrassShadowDistance of the camera and
//    with the cheapest blade (3 vertices); the terrain casts everywhere.
#pragma once

#include <cstdint>
#include <vector>

namespace scene {

inline constexpr int kLodCount = 3;
inline constexpr int kLodSegments[kLodCount] = {7, 2, 1};
inline constexpr float kLodDistance[kLodCount - 1] = {9.0f, 24.0f};  // metres: LOD 0 below 9 m, ...
inline constexpr float kFullDensityDistance = 10.0f;
inline constexpr float kMinDensity = 0.03f;
inline constexpr float kFadeBand = 0.25f;  // fraction of the density over which a blade shrinks away
inline constexpr float kGrassShadowDistance = 35.0f;
inline constexpr float kGrassDistance = 90.0f;    // metres from the camera that blades are drawn to
inline constexpr float kGrassFadeLength = 20.0f;  // ... shrinking away over the last of them

inline int lodForDistance(float d) {
  int lod = 0;
  while (lod < kLodCount - 1 && d >= kLodDistance[lod]) ++lod;
  return lod;
}

inline float densityAt(float d) {
  if (d <= kFullDensityDistance) return 1.0f;
  float r = kFullDensityDistance / d;
  float v = r * r;
  return v < kMinDensity ? kMinDensity : v;
}

struct BladeVertex2D {
  float x, y;  // x across [-0.5, 0.5], y along [0, 1]
  float u, v;  // texture coordinate
};

// A blade of `segments` quads and a tip (2 * segments + 1 vertices, 3 * (2 * segments - 1) indices).
void makeBlade(int segments, std::vector<BladeVertex2D>& vertices, std::vector<std::uint16_t>& indices);

}  // namespace scene
