// Where the blades stand. The field is cut into square tiles; tile t holds bladesInTile(t) blades,
// and blade k of a tile stands at the k-th point of a per-tile R2 low-discrepancy sequence (Roberts'
// generalised golden ratio), computed in 32-bit fixed point so that the shaders can compute exactly
// the same point from an index. Any prefix of an R2 sequence is evenly spread, so a tile can draw
// only its first blades and still cover its whole area. No GL in here.
#pragma once

#include "scene/Terrain.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace scene {

// The report's per-instance data: root position, rotation about y, height multiplier (20 bytes).
struct BladeInstance {
  glm::vec3 root;
  float rotation;  // radians
  float height;    // multiplier of the base blade height
};
static_assert(sizeof(BladeInstance) == 20, "BladeInstance must match the 20-byte instance format");

inline constexpr float kBladeBaseHeight = 0.55f;  // metres, multiplied by BladeInstance::height
inline constexpr float kBladeBaseWidth = 0.06f;   // metres at the root

struct GrassLayout {
  GrassLayout(std::int64_t bladeCount, float fieldSize, std::uint32_t seed);
  std::int64_t count;
  float fieldSize;
  std::uint32_t seed;
  int tilesPerSide;
  float tileSize;

  int tileCount() const { return tilesPerSide * tilesPerSide; }
  std::int64_t bladesInTile(int tile) const;
  glm::vec2 tileOrigin(int tile) const;  // the tile's minimum (x, z) corner
};

// The fixed-point R2 point k of the sequence of tile `tile` (both in [0, 1)).
glm::vec2 r2Point(std::uint32_t tile, std::uint32_t k, std::uint32_t seed);

// Blade k of tile t, its root on the terrain surface.
BladeInstance bladeAt(const GrassLayout& layout, const Terrain& terrain, int tile, std::uint32_t k);

// Every blade of the layout, tile by tile.
std::vector<BladeInstance> generateBlades(const GrassLayout& layout, const Terrain& terrain);

}  // namespace scene
