#include "scene/Clipmap.h"

#include <algorithm>
#include <cmath>

namespace scene {

SampleRect Clipmap::held(int level) const {
  const glm::i64vec2 o = origin(level);
  return {level, o.x - kClipmapMargin, o.y - kClipmapMargin, o.x + kClipmapQuads + 1 + kClipmapMargin,
          o.y + kClipmapQuads + 1 + kClipmapMargin};
}

void Clipmap::setLevels(int levels) {
  levels = std::clamp(levels, 1, kClipmapLevels);
  if (levels == levels_) return;
  levels_ = levels;
  valid_ = false;
}

double Clipmap::horizon() const { return levelSpacing(levels_ - 1) * (kClipmapQuads / 2); }

void Clipmap::update(double x, double z, std::vector<SampleRect>& dirty) {
  for (int l = 0; l < levels_; ++l) {
    const glm::i64vec2 next(windowOrigin(x, l), windowOrigin(z, l));
    const SampleRect before = held(l);
    const bool moved = !valid_ || next != origin_[static_cast<std::size_t>(l)];
    origin_[static_cast<std::size_t>(l)] = next;
    if (!moved) continue;
    const SampleRect now = held(l);
    const std::int64_t side = now.x1 - now.x0;
    if (!valid_ || std::abs(now.x0 - before.x0) >= side || std::abs(now.z0 - before.z0) >= side) {
      dirty.push_back(now);
      continue;
    }
    // Columns the window moved onto (all rows), then rows it moved onto (the columns kept).
    const std::int64_t keepX0 = std::max(now.x0, before.x0), keepX1 = std::min(now.x1, before.x1);
    if (now.x0 < keepX0) dirty.push_back({l, now.x0, now.z0, keepX0, now.z1});
    if (keepX1 < now.x1) dirty.push_back({l, keepX1, now.z0, now.x1, now.z1});
    if (now.z0 < before.z0) dirty.push_back({l, keepX0, now.z0, keepX1, before.z0});
    if (before.z1 < now.z1) dirty.push_back({l, keepX0, before.z1, keepX1, now.z1});
  }
  valid_ = true;
}

glm::ivec2 Clipmap::holeOffset(int level) const {
  if (level <= 0) return glm::ivec2(0);
  const glm::i64vec2 inner = origin(level - 1), outer = origin(level);
  return glm::ivec2(static_cast<int>(inner.x / 2 - outer.x), static_cast<int>(inner.y / 2 - outer.y));
}

int Clipmap::holeVariant(int level) const {
  const glm::ivec2 h = holeOffset(level) - glm::ivec2(kClipmapQuads / 4 - 1);
  return std::clamp(h.x, 0, 2) + 3 * std::clamp(h.y, 0, 2);
}

std::vector<glm::ivec2> ringQuads(int variant) {
  std::vector<glm::ivec2> quads;
  const int n = kClipmapQuads, half = kClipmapQuads / 2;
  const int hx = variant < 0 ? n : kClipmapQuads / 4 - 1 + variant % 3;
  const int hz = variant < 0 ? n : kClipmapQuads / 4 - 1 + variant / 3;
  quads.reserve(static_cast<std::size_t>(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const bool inHole = i >= hx && i < hx + half && j >= hz && j < hz + half;
      if (!inHole) quads.emplace_back(i, j);
    }
  return quads;
}

namespace {
float levelSample(const Terrain& t, int level, std::int64_t i, std::int64_t j) {
  const std::int64_t step = std::int64_t{1} << level;  // i * 2^level: i may be negative
  return t.gridHeight(i * step, j * step);
}
}  // namespace

float levelHeight(const Terrain& terrain, int level, double x, double z) {
  const double s = levelSpacing(level);
  const double gx = x / s, gz = z / s;
  const double fi = std::floor(gx), fj = std::floor(gz);
  const auto i = static_cast<std::int64_t>(fi), j = static_cast<std::int64_t>(fj);
  const float fx = static_cast<float>(gx - fi), fz = static_cast<float>(gz - fj);
  const float h00 = levelSample(terrain, level, i, j), h10 = levelSample(terrain, level, i + 1, j);
  const float h01 = levelSample(terrain, level, i, j + 1), h11 = levelSample(terrain, level, i + 1, j + 1);
  if (fx >= fz) return h00 + fx * (h10 - h00) + fz * (h11 - h10);
  return h00 + fz * (h01 - h00) + fx * (h11 - h01);
}

float morphedVertexHeight(const Terrain& terrain, int level, std::int64_t i, std::int64_t j, double eyeX, double eyeZ,
                          glm::dvec2* morphedXZ) {
  const double s = levelSpacing(level);
  const float d = static_cast<float>(std::max(std::abs(i * s - eyeX), std::abs(j * s - eyeZ)));
  const float a = morphFactor(d, static_cast<float>(s));
  const std::int64_t ei = i - (i & 1), ej = j - (j & 1);
  const float h = levelSample(terrain, level, i, j), he = levelSample(terrain, level, ei, ej);
  if (morphedXZ) *morphedXZ = glm::dvec2(i - (i & 1) * a, j - (j & 1) * a) * s;
  // Exactly the even neighbour's sample at full morph (the coarse level's vertex), as the shader does.
  return a >= 1.0f ? he : h + (he - h) * a;
}

}  // namespace scene
