#include "scene/Terrain.h"

#include "scene/Hash.h"

#include <glm/gtc/noise.hpp>

#include <algorithm>
#include <cmath>

namespace scene {

namespace {
constexpr int kOctaves = 5;
constexpr float kBaseWavelength = 70.0f;  // metres: the size of the rolling hills
constexpr float kBaseAmplitude = 5.5f;    // metres
}  // namespace

Terrain::Terrain(std::uint32_t seed, float size, int cells) : seed_(seed), size_(size), cells_(std::max(cells, 1)) {
  // The seed picks a far-away window into the noise per octave, so seeds give unrelated hills.
  for (int o = 0; o < kOctaves; ++o) {
    std::uint32_t h = hash32(seed_ * 16u + static_cast<std::uint32_t>(o) + 1u);
    offsets_[o] = glm::vec2(unitFloat(h), unitFloat(hash32(h))) * 997.0f;
  }
  const int n = cells_ + 1;
  heights_.resize(static_cast<std::size_t>(n) * n);
  const float cell = cellSize();
  minHeight_ = 1e30f;
  maxHeight_ = -1e30f;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      float h = noiseHeight(-half() + i * cell, -half() + j * cell);
      heights_[static_cast<std::size_t>(j) * n + i] = h;
      minHeight_ = std::min(minHeight_, h);
      maxHeight_ = std::max(maxHeight_, h);
    }
}

float Terrain::noiseHeight(float x, float z) const {
  float h = 0.0f, amp = kBaseAmplitude, freq = 1.0f / kBaseWavelength;
  for (int o = 0; o < kOctaves; ++o) {
    h += amp * glm::perlin(glm::vec2(x, z) * freq + offsets_[o]);
    amp *= 0.42f;
    freq *= 2.1f;
  }
  return h;
}

float Terrain::gridHeight(int i, int j) const {
  const int n = cells_ + 1;
  i = std::clamp(i, 0, cells_);
  j = std::clamp(j, 0, cells_);
  return heights_[static_cast<std::size_t>(j) * n + i];
}

float Terrain::heightAt(float x, float z) const {
  const float cell = cellSize();
  float gx = std::clamp((x + half()) / cell, 0.0f, static_cast<float>(cells_));
  float gz = std::clamp((z + half()) / cell, 0.0f, static_cast<float>(cells_));
  int i = std::min(static_cast<int>(gx), cells_ - 1);
  int j = std::min(static_cast<int>(gz), cells_ - 1);
  float fx = gx - i, fz = gz - j;
  // Each cell is split along the diagonal from (i, j) to (i+1, j+1), as TerrainMesh triangulates it.
  float h00 = gridHeight(i, j), h10 = gridHeight(i + 1, j), h01 = gridHeight(i, j + 1), h11 = gridHeight(i + 1, j + 1);
  if (fx >= fz) return h00 + fx * (h10 - h00) + fz * (h11 - h10);
  return h00 + fz * (h01 - h00) + fx * (h11 - h01);
}

glm::vec3 Terrain::normalAt(float x, float z) const {
  const float cell = cellSize();
  float gx = std::clamp((x + half()) / cell, 0.0f, static_cast<float>(cells_));
  float gz = std::clamp((z + half()) / cell, 0.0f, static_cast<float>(cells_));
  int i = std::min(static_cast<int>(gx), cells_ - 1);
  int j = std::min(static_cast<int>(gz), cells_ - 1);
  float h00 = gridHeight(i, j), h10 = gridHeight(i + 1, j), h01 = gridHeight(i, j + 1), h11 = gridHeight(i + 1, j + 1);
  float dhdx, dhdz;
  if (gx - i >= gz - j) { dhdx = (h10 - h00) / cell; dhdz = (h11 - h10) / cell; }
  else { dhdx = (h11 - h01) / cell; dhdz = (h01 - h00) / cell; }
  return glm::normalize(glm::vec3(-dhdx, 1.0f, -dhdz));
}

glm::vec3 Terrain::vertexNormal(int i, int j) const {
  const float cell = cellSize();
  float dhdx = (gridHeight(i + 1, j) - gridHeight(i - 1, j)) / (2.0f * cell);
  float dhdz = (gridHeight(i, j + 1) - gridHeight(i, j - 1)) / (2.0f * cell);
  return glm::normalize(glm::vec3(-dhdx, 1.0f, -dhdz));
}

}  // namespace scene
