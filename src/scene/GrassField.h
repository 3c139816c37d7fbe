// Where the blades stand. The field is cut into square tiles, each into 4 x 4 sub-cells; tile t
// holds bladesInTile(t) blades. Blade k of a tile lies in sub-cell k % 16, at point k / 16 of that
// sub-cell's R2 low-discrepancy sequence (Roberts' generalised golden ratio), computed in 32-bit
// fixed point so that the shaders compute exactly the same point from an index. Any prefix of the
// blades is evenly spread over the tile (and any prefix of a sub-cell's over the sub-cell), so a
// tile, or near the camera each of its sub-cells, can draw only its first blades and still cover
// its area. No GL in here.
#pragma once

#include "scene/Culling.h"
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

// Tiles are about kTargetTileSize metres; the terrain grid has kCellsPerTile cells per tile side,
// so terrain and grass share tile boundaries.
inline constexpr float kTargetTileSize = 10.0f;
inline constexpr int kCellsPerTile = 20;
inline constexpr int kSubCellsPerSide = 4;
inline constexpr int kSubCells = kSubCellsPerSide * kSubCellsPerSide;
// Tiles nearer than this are planned sub-cell by sub-cell (finer density and LOD steps).
inline constexpr float kSubCellDistance = 30.0f;
int tilesForField(float fieldSize);

struct GrassLayout {
  GrassLayout(std::int64_t bladeCount, float fieldSize, std::uint32_t seed);
  std::int64_t count;
  float fieldSize;
  std::uint32_t seed;
  int tilesPerSide;
  float tileSize;

  int tileCount() const { return tilesPerSide * tilesPerSide; }
  std::int64_t bladesInTile(int tile) const;
  float subCellSize() const { return tileSize / kSubCellsPerSide; }
  glm::vec2 tileOrigin(int tile) const;  // the tile's minimum (x, z) corner
};

// The fixed-point R2 point j of the sequence of sub-cell `cell` of tile `tile` (both in [0, 1)).
glm::vec2 r2Point(std::uint32_t tile, std::uint32_t cell, std::uint32_t j, std::uint32_t seed);
// Blades of a tile of n blades that fall in sub-cell c (those with k % 16 == c).
inline std::int64_t bladesInSubCell(std::int64_t n, int c) { return n / kSubCells + (c < n % kSubCells ? 1 : 0); }

// Blade k of tile t, its root on the terrain surface.
BladeInstance bladeAt(const GrassLayout& layout, const Terrain& terrain, int tile, std::uint32_t k);

// The box a tile's blades can occupy: the terrain under it, raised by the tallest blade and widened
// by how far a blade can bend over its border.
Aabb tileBounds(const GrassLayout& layout, const Terrain& terrain, int tile);

// What to draw of one tile: instances (the first `count` blades) and the level of detail; with
// subCell >= 0, the first `count` blades of that sub-cell only.
struct TileDraw {
  int tile = 0;
  int subCell = -1;
  int lod = 0;
  std::int64_t count = 0;
};

// The tiles inside `frustum` (and within `maxDistance` of `eye`), with LOD and density-thinned counts;
// `forceLod` >= 0 draws every tile at that level (the shadow pass uses the cheapest).
std::vector<TileDraw> planTiles(const GrassLayout& layout, const std::vector<Aabb>& bounds, const Frustum& frustum,
                                const glm::vec3& eye, float maxDistance, int forceLod);

// Every blade of the layout, tile by tile.
std::vector<BladeInstance> generateBlades(const GrassLayout& layout, const Terrain& terrain);
// Appends the blades of tiles [firstTile, endTile) to `out`: the reference renderer uploads its
// buffer a few tiles at a time, so the CPU never holds the whole field.
void appendTileBlades(const GrassLayout& layout, const Terrain& terrain, int firstTile, int endTile,
                      std::vector<BladeInstance>& out);

// The most GPU memory the reference renderer's per-blade buffer may take (its 20 bytes a blade make
// 16.7 M blades 320 MiB, more than a browser tab reliably gets).
inline constexpr std::uint64_t kMaxReferenceBytes = 256ull << 20;
// Bytes of `count` elements of `elementSize`, computed in 64 bits. False when count is negative,
// the product overflows, or it exceeds `limit`.
bool checkedBytes(std::int64_t count, std::uint64_t elementSize, std::uint64_t limit, std::uint64_t& bytes);

}  // namespace scene
