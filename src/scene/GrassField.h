// Where the blades stand. The world is cut into square tiles of kTileSize metres keyed by integer
// coordinates (tile (x, z) covers [10x, 10x + 10) x [10z, 10z + 10)), each into 4 x 4 sub-cells; the
// tile's hash (of its key and the seed) fixes everything about its blades, so the same spot always
// grows the same blades, wherever the walker comes from and however far from the origin it is.
// Blade k of a tile lies in sub-cell k % 16, at point k / 16 of that sub-cell's R2 low-discrepancy
// sequence (Roberts' generalised golden ratio), computed in 32-bit fixed point so that the shaders
// compute exactly the same point from an index. Any prefix of the blades is evenly spread over the
// tile (and any prefix of a sub-cell's over the sub-cell), so a tile, or near the camera each of its
// sub-cells, can draw only its first blades and still cover its area.
//
// bladeCount keeps the report's meaning: the blades in a terrainSize x terrainSize square, so the
// density is bladeCount / terrainSize^2 everywhere. Reference mode draws the report's finite field:
// the square of tiles around the origin (fieldTiles). No GL in here.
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
inline constexpr float kBladeReach = kBladeBaseHeight * 1.4f;  // how far a blade can reach from its root

inline constexpr float kTileSize = 10.0f;
inline constexpr int kSubCellsPerSide = 4;
inline constexpr int kSubCells = kSubCellsPerSide * kSubCellsPerSide;
inline constexpr float kSubCellSize = kTileSize / kSubCellsPerSide;
// Tiles nearer than this are planned sub-cell by sub-cell (finer density and LOD steps).
inline constexpr float kSubCellDistance = 30.0f;

struct TileKey {
  int x = 0, z = 0;
  bool operator==(const TileKey& o) const { return x == o.x && z == o.z; }
  bool operator!=(const TileKey& o) const { return !(*this == o); }
};
// The tile holding world point (x, z).
inline TileKey tileAt(double x, double z) {
  return {static_cast<int>(std::floor(x / kTileSize)), static_cast<int>(std::floor(z / kTileSize))};
}
// The hash that seeds a tile's blades (bit-identical in shaders/grass.vert's callers: it is a uniform).
std::uint32_t tileHash(TileKey key, std::uint32_t seed);

struct GrassLayout {
  GrassLayout(std::int64_t bladeCount, float fieldSize, std::uint32_t seed);
  std::int64_t count;  // blades in a fieldSize x fieldSize square
  float fieldSize;
  std::uint32_t seed;
  // The reference field: tiles [firstTile, firstTile + tilesPerSide)^2 around the origin.
  int tilesPerSide;
  int firstTile;

  double density() const { return static_cast<double>(count) / (static_cast<double>(fieldSize) * fieldSize); }
  // Blades of a tile: the density times its area, the fraction rounded by the tile's own hash (so the
  // meadow's mean density is exact and every tile's count is fixed).
  std::int64_t bladesInTile(TileKey key) const;
  static glm::dvec2 tileOrigin(TileKey key) { return glm::dvec2(key.x, key.z) * static_cast<double>(kTileSize); }

  int fieldTileCount() const { return tilesPerSide * tilesPerSide; }
  TileKey fieldTile(int index) const { return {firstTile + index % tilesPerSide, firstTile + index / tilesPerSide}; }
  double fieldMin() const { return firstTile * static_cast<double>(kTileSize); }
  double fieldSide() const { return tilesPerSide * static_cast<double>(kTileSize); }
  std::int64_t fieldBlades() const;  // blades in all the field's tiles
};

// The fixed-point R2 point j of the sequence of sub-cell `cell` of the tile with hash `tile` (both in [0, 1)).
glm::vec2 r2Point(std::uint32_t tile, std::uint32_t cell, std::uint32_t j, std::uint32_t seed);
// Blades of a tile of n blades that fall in sub-cell c (those with k % 16 == c).
inline std::int64_t bladesInSubCell(std::int64_t n, int c) { return n / kSubCells + (c < n % kSubCells ? 1 : 0); }

// Blade k of a tile, its root in world space on the terrain surface (float: for the finite field and
// for tests; the optimized path computes roots relative to the render origin on the GPU).
BladeInstance bladeAt(const GrassLayout& layout, const Terrain& terrain, TileKey key, std::uint32_t k);
// ... its position within the tile, metres from the tile's corner (what the shader adds to the corner).
glm::vec2 bladeOffset(std::uint32_t tileHashValue, std::uint32_t k, std::uint32_t seed);

// A tile near the camera and the box its blades can occupy, relative to the render origin.
struct MeadowTile {
  TileKey key;
  Aabb box;
};

// What to draw of one tile: instances (the first `count` blades) and the level of detail; with
// subCell >= 0, the first `count` blades of that sub-cell only. `origin` is the tile's corner
// relative to the render origin.
struct TileDraw {
  TileKey key;
  glm::vec2 origin{0.0f};
  std::int64_t tileBlades = 0;
  int subCell = -1;
  int lod = 0;
  std::int64_t count = 0;
};

struct ScreenDensity;  // scene/ScreenDensity.h

// The tiles inside `frustum` (and within `maxDistance` of `eye`, both in render space), with LOD and
// counts thinned by distance and capped by `screen`; `forceLod` >= 0 draws every tile at that level
// (the shadow pass uses the cheapest).
std::vector<TileDraw> planTiles(const GrassLayout& layout, const std::vector<MeadowTile>& tiles, const glm::dvec3& origin,
                                const Frustum& frustum, const glm::vec3& eye, float maxDistance, int forceLod,
                                const ScreenDensity& screen);

// Orders draws nearest first (by the centre of the tile or sub-cell, horizontally from `eye`): the
// camera pass draws them so, and a blade's fragments behind nearer blades fail the depth test
// before they are shaded.
void sortNearFirst(std::vector<TileDraw>& draws, const glm::vec3& eye);

// Appends the blades of field tiles [firstTile, endTile) to `out`: the reference renderer uploads its
// buffer a few tiles at a time, so the CPU never holds the whole field.
void appendTileBlades(const GrassLayout& layout, const Terrain& terrain, int firstTile, int endTile,
                      std::vector<BladeInstance>& out);
// Every blade of the reference field, tile by tile.
std::vector<BladeInstance> generateBlades(const GrassLayout& layout, const Terrain& terrain);

// The most GPU memory the reference renderer's per-blade buffer may take (its 20 bytes a blade make
// 16.7 M blades 320 MiB, more than a browser tab reliably gets).
inline constexpr std::uint64_t kMaxReferenceBytes = 256ull << 20;
// Bytes of `count` elements of `elementSize`, computed in 64 bits. False when count is negative,
// the product overflows, or it exceeds `limit`.
bool checkedBytes(std::int64_t count, std::uint64_t elementSize, std::uint64_t limit, std::uint64_t& bytes);

}  // namespace scene
