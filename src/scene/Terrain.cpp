#include "scene/Terrain.h"

#include "scene/Hash.h"

#include <glm/gtc/noise.hpp>

#include <algorithm>
#include <cmath>

namespace scene {

namespace {
constexpr int kOctaves = 5;
constexpr double kBaseWavelength = 70.0;  // metres: the size of the rolling hills
constexpr double kBaseAmplitude = 5.5;    // metres; the octaves' amplitudes sum to under kMaxTerrainHeight
constexpr double kGain = 0.42, kLacunarity = 2.1;
}  // namespace

Terrain::Terrain(std::uint32_t seed, std::shared_ptr<const Land> land) : seed_(seed), land_(std::move(land)) {
  if (land_) {
    const bool hills = land_->placement().edge == LandEdge::Hills;
    minHeight_ = land_->minHeight() - (hills ? kMaxTerrainHeight : 0.0f);
    maxHeight_ = land_->maxHeight() + (hills ? kMaxTerrainHeight : 0.0f);
  }
  // The seed picks a far-away window into the noise per octave, so seeds give unrelated hills.
  for (int o = 0; o < kOctaves; ++o) {
    std::uint32_t h = hash32(seed_ * 16u + static_cast<std::uint32_t>(o) + 1u);
    offsets_[o] = glm::dvec2(unitFloat(h), unitFloat(hash32(h))) * 997.0;
  }
}

double Terrain::noiseHeight(double x, double z) const {
  double h = 0.0, amp = kBaseAmplitude, freq = 1.0 / kBaseWavelength;
  for (int o = 0; o < kOctaves; ++o) {
    h += amp * glm::perlin(glm::dvec2(x, z) * freq + offsets_[o]);
    amp *= kGain;
    freq *= kLacunarity;
  }
  return h;
}

double Terrain::surfaceHeight(double x, double z) const {
  if (!land_) return noiseHeight(x, z);
  const double w = land_->hillsWeight(x, z);
  const double h = land_->mapHeight(x, z);
  return w > 0.0 ? h + w * noiseHeight(x, z) : h;
}

glm::vec2 Terrain::rangeAround(double x, double z, double radius) const {
  if (!land_) return glm::vec2(minHeight_, maxHeight_);
  // The answer belongs to the cell of an eighth of the square that holds (x, z), padded for the
  // whole cell, so it stays the same while the asker moves within it (the sun's kept terrain map
  // is fitted with it and is drawn again only when it changes). A few cells are remembered: the
  // sun's map and the air ask with different radii every frame.
  const double slack = std::max(radius * 0.125, 1.0);
  const double cx = (std::floor(x / slack) + 0.5) * slack, cz = (std::floor(z / slack) + 0.5) * slack;
  for (const RangeEntry& e : ranges_)
    if (e.key == glm::dvec3(cx, cz, radius)) return e.range;
  x = cx;
  z = cz;
  constexpr int kSamples = 24;
  const double r = radius + slack, step = 2.0 * r / kSamples;
  float lo = 1e30f, hi = -1e30f, steepest = 0.0f;
  std::vector<float> row(kSamples + 1), prev;
  for (int j = 0; j <= kSamples; ++j) {
    for (int i = 0; i <= kSamples; ++i) {
      const float h = static_cast<float>(surfaceHeight(x - r + i * step, z - r + j * step));
      row[i] = h;
      lo = std::min(lo, h);
      hi = std::max(hi, h);
      if (i > 0) steepest = std::max(steepest, std::abs(h - row[i - 1]));
      if (!prev.empty()) steepest = std::max(steepest, std::abs(h - prev[i]));
    }
    prev = row;
  }
  // Between samples the ground may rise above them by about half the steepest step seen, and the
  // detail and the grid's triangles add a little.
  const float pad = 0.5f * steepest + 2.0f + land_->detailAmplitude();
  const glm::vec2 out(std::max(lo - pad, minHeight_), std::min(hi + pad, maxHeight_));
  ranges_[nextRange_] = RangeEntry{glm::dvec3(x, z, radius), out};
  nextRange_ = (nextRange_ + 1) % ranges_.size();
  return out;
}

float Terrain::heightAt(double x, double z) const {
  const double gx = x / kGridSpacing, gz = z / kGridSpacing;
  const double fi = std::floor(gx), fj = std::floor(gz);
  const auto i = static_cast<std::int64_t>(fi), j = static_cast<std::int64_t>(fj);
  const float fx = static_cast<float>(gx - fi), fz = static_cast<float>(gz - fj);
  const float h00 = gridHeight(i, j), h10 = gridHeight(i + 1, j), h01 = gridHeight(i, j + 1), h11 = gridHeight(i + 1, j + 1);
  // The same expression as the shaders' triangle interpolation (shaders/clipmap.glsl).
  if (fx >= fz) return h00 + fx * (h10 - h00) + fz * (h11 - h10);
  return h00 + fz * (h01 - h00) + fx * (h11 - h01);
}

glm::vec3 Terrain::normalAt(double x, double z) const {
  const double gx = x / kGridSpacing, gz = z / kGridSpacing;
  const double fi = std::floor(gx), fj = std::floor(gz);
  const auto i = static_cast<std::int64_t>(fi), j = static_cast<std::int64_t>(fj);
  const float h00 = gridHeight(i, j), h10 = gridHeight(i + 1, j), h01 = gridHeight(i, j + 1), h11 = gridHeight(i + 1, j + 1);
  const float cell = static_cast<float>(kGridSpacing);
  float dhdx, dhdz;
  if (gx - fi >= gz - fj) { dhdx = (h10 - h00) / cell; dhdz = (h11 - h10) / cell; }
  else { dhdx = (h11 - h01) / cell; dhdz = (h01 - h00) / cell; }
  return glm::normalize(glm::vec3(-dhdx, 1.0f, -dhdz));
}

glm::vec3 Terrain::gridNormal(std::int64_t i, std::int64_t j, int step) const {
  const float span = static_cast<float>(2.0 * step * kGridSpacing);
  const float dhdx = (gridHeight(i + step, j) - gridHeight(i - step, j)) / span;
  const float dhdz = (gridHeight(i, j + step) - gridHeight(i, j - step)) / span;
  return glm::normalize(glm::vec3(-dhdx, 1.0f, -dhdz));
}

HeightGrid::HeightGrid(const Terrain& terrain, double lo, double size)
    : lo_(std::round(lo / kGridSpacing) * kGridSpacing),
      cells_(std::max(1, static_cast<int>(std::lround(size / kGridSpacing)))) {
  const int n = cells_ + 1;
  const auto i0 = static_cast<std::int64_t>(std::llround(lo_ / kGridSpacing));
  heights_.resize(static_cast<std::size_t>(n) * n);
  minHeight_ = 1e30f;
  maxHeight_ = -1e30f;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const float h = terrain.gridHeight(i0 + i, i0 + j);
      heights_[static_cast<std::size_t>(j) * n + i] = h;
      minHeight_ = std::min(minHeight_, h);
      maxHeight_ = std::max(maxHeight_, h);
    }
}

float HeightGrid::height(int i, int j) const {
  i = std::clamp(i, 0, cells_);
  j = std::clamp(j, 0, cells_);
  return heights_[static_cast<std::size_t>(j) * (cells_ + 1) + i];
}

glm::vec3 HeightGrid::normal(int i, int j) const {
  const float span = 2.0f * cellSize();
  const float dhdx = (height(i + 1, j) - height(i - 1, j)) / span;
  const float dhdz = (height(i, j + 1) - height(i, j - 1)) / span;
  return glm::normalize(glm::vec3(-dhdx, 1.0f, -dhdz));
}

}  // namespace scene
