// The meadow around the walker: the grass tiles within reach of the camera, each with the box its
// blades can occupy, relative to the render origin. A tile's height range is sampled once from the
// terrain on a 1 m grid, widened by what the finer grid can add between those samples, and kept in
// a bounded cache. Walking into new ground samples at most kTilesPerFrame new tiles a frame; a tile
// not sampled yet gets the terrain's global height bound (looser culling for a frame or two, the
// same picture), so crossing tile boundaries never costs a frame a hitch. Nothing per blade is
// stored anywhere. No GL in here.
#pragma once

#include "scene/GrassField.h"
#include "scene/Terrain.h"

#include <cstdint>
#include <unordered_map>
#include <vector>

namespace scene {

class Meadow {
 public:
  static constexpr std::size_t kMaxCached = 4096;  // tiles; a 90 m reach needs about 260
  static constexpr int kTilesPerFrame = 8;          // new height ranges sampled per call of around()
  static constexpr float kRangePad = 0.15f;         // metres the 0.5 m grid can reach past the 1 m samples

  // Forgets every cached range (the terrain changed).
  void reset();
  // The tiles whose square lies within `reach` metres of world (x, z), boxes relative to `origin`.
  // `budget` new ranges are sampled (kTilesPerFrame; unlimited when negative).
  const std::vector<MeadowTile>& around(const Terrain& terrain, double x, double z, double reach, const glm::dvec3& origin,
                                        int budget = kTilesPerFrame);
  // The min and max terrain height under a tile (cached; sampled now if `sample`, else the global bound).
  glm::vec2 heightRange(const Terrain& terrain, TileKey key, bool sample = true);
  std::size_t cached() const { return ranges_.size(); }

 private:
  MeadowTile make(const Terrain& terrain, TileKey key, const glm::dvec3& origin, int& budget);
  static std::uint64_t pack(TileKey k) {
    return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.x)) << 32) | static_cast<std::uint32_t>(k.z);
  }
  std::unordered_map<std::uint64_t, glm::vec2> ranges_;
  std::vector<MeadowTile> tiles_;
  struct Pending {
    double d2;
    TileKey key;
  };
  std::vector<Pending> pending_;
  TileKey lastCentre_;
};

// The reference field's tiles (all of them, render origin 0), their ranges read from its grid.
std::vector<MeadowTile> fieldTiles(const GrassLayout& layout, const HeightGrid& grid);

}  // namespace scene
