// The ground, defined for every (x, z): fractal Perlin noise (GLM's glm::perlin in double precision,
// several octaves, offset by the seed), or a land from a heightmap (scene/Land.h) with those hills
// past its edge. What is drawn is that surface sampled on a
// world-aligned grid of kGridSpacing metres and interpolated on the grid's triangles (each cell split
// along the diagonal from (i, j) to (i + 1, j + 1)); heightAt() is exactly that surface, so the walker
// and the blade roots stand on what the finest terrain level draws. Coarser terrain levels sample the
// same function at every 2^l-th grid point. Double precision keeps the hills the same shape and the
// samples exact at any distance from the origin (the world reaches +-1,000,000 m). No GL in here.
#pragma once

#include "scene/Land.h"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace scene {

inline constexpr double kGridSpacing = 0.5;       // metres between samples of the finest grid
inline constexpr float kMaxTerrainHeight = 9.5f;  // the hills' |height| never exceeds this (sum of the octaves' amplitudes)
inline constexpr double kWorldLimit = 1000000.0;  // the walker stays within +-this in x and z

class Terrain {
 public:
  // The procedural hills of `seed`, or `land` with those hills past its edge (LandEdge::Hills).
  explicit Terrain(std::uint32_t seed, std::shared_ptr<const Land> land = nullptr);

  // The procedural hills (metres).
  double noiseHeight(double x, double z) const;
  // The continuous surface the grid samples: the hills, or the land.
  double surfaceHeight(double x, double z) const;
  // The sample at grid point (i, j), i.e. at (i, j) * kGridSpacing, as the GPU stores it.
  float gridHeight(std::int64_t i, std::int64_t j) const {
    return static_cast<float>(surfaceHeight(static_cast<double>(i) * kGridSpacing, static_cast<double>(j) * kGridSpacing));
  }
  // The height of the drawn surface at (x, z): the finest grid's triangles.
  float heightAt(double x, double z) const;
  // The surface normal of the drawn triangle at (x, z).
  glm::vec3 normalAt(double x, double z) const;
  // The smooth normal at grid point (i, j) from central differences over `step` grid points.
  glm::vec3 gridNormal(std::int64_t i, std::int64_t j, int step = 1) const;

  std::uint32_t seed() const { return seed_; }
  const Land* land() const { return land_.get(); }
  const std::shared_ptr<const Land>& sharedLand() const { return land_; }
  // Bounds of every height the surface takes, anywhere.
  float minHeight() const { return minHeight_; }
  float maxHeight() const { return maxHeight_; }
  // Bounds of the heights within the square of half side `radius` round (x, z): the hills' whole
  // range, or for a land its samples there padded by what lies between them (the sun's shadow map
  // fits what is near, not the land's highest summit).
  glm::vec2 rangeAround(double x, double z, double radius) const;

 private:
  std::uint32_t seed_;
  glm::dvec2 offsets_[5];
  std::shared_ptr<const Land> land_;
  float minHeight_ = -kMaxTerrainHeight, maxHeight_ = kMaxTerrainHeight;
  // rangeAround's last answers (the sun's map and the air ask every frame from nearly the same place).
  struct RangeEntry {
    glm::dvec3 key{1e300, 0.0, 0.0};
    glm::vec2 range{0.0f};
  };
  mutable std::array<RangeEntry, 6> ranges_{};
  mutable std::size_t nextRange_ = 0;
};

// The report's finite field (reference mode): the terrain's grid over a square [lo, lo + size]^2
// whose corner lies on the grid, sampled once into memory for one mesh.
class HeightGrid {
 public:
  HeightGrid(const Terrain& terrain, double lo, double size);
  int cells() const { return cells_; }       // per side
  float cellSize() const { return static_cast<float>(kGridSpacing); }
  float lo() const { return static_cast<float>(lo_); }
  float size() const { return static_cast<float>(cells_ * kGridSpacing); }
  float height(int i, int j) const;          // sample (i, j) of the grid, clamped indices
  glm::vec3 normal(int i, int j) const;      // central differences, clamped at the border
  float minHeight() const { return minHeight_; }
  float maxHeight() const { return maxHeight_; }

 private:
  double lo_;
  int cells_;
  std::vector<float> heights_;
  float minHeight_ = 0, maxHeight_ = 0;
};

}  // namespace scene
