// The procedural ground: fractal Perlin noise (GLM's glm::perlin, several octaves, offset by the seed)
// sampled on a regular grid. heightAt() interpolates that grid exactly as the rendered triangles do,
// so blade roots and the walking camera sit on the surface that is drawn. No GL in here.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace scene {

class Terrain {
 public:
  // A square field of side `size` metres centred on the origin, `cells` grid cells per side.
  Terrain(std::uint32_t seed, float size, int cells);

  // The continuous noise function the grid samples (metres).
  float noiseHeight(float x, float z) const;
  // The height of the drawn surface at (x, z): the grid's triangles, clamped at the border.
  float heightAt(float x, float z) const;
  // The surface normal of the drawn triangle at (x, z).
  glm::vec3 normalAt(float x, float z) const;
  // The smooth normal at grid vertex (i, j), from central differences (used for the mesh).
  glm::vec3 vertexNormal(int i, int j) const;

  float size() const { return size_; }
  float half() const { return size_ * 0.5f; }
  int cells() const { return cells_; }
  float cellSize() const { return size_ / static_cast<float>(cells_); }
  std::uint32_t seed() const { return seed_; }
  float gridHeight(int i, int j) const;  // (cells+1)^2 samples, clamped indices
  float minHeight() const { return minHeight_; }
  float maxHeight() const { return maxHeight_; }
  const std::vector<float>& heights() const { return heights_; }

 private:
  std::uint32_t seed_;
  float size_;
  int cells_;
  glm::vec2 offsets_[6];
  std::vector<float> heights_;
  float minHeight_ = 0, maxHeight_ = 0;
};

}  // namespace scene
