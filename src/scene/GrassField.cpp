#include "scene/GrassField.h"

#include "scene/Hash.h"

#include <algorithm>
#include <cmath>

namespace scene {

namespace {
// 2^32 / g and 2^32 / g^2 for the plastic number g = 1.32471795724...: R2's two irrational steps.
constexpr std::uint32_t kR2StepX = 3242174889u;
constexpr std::uint32_t kR2StepZ = 2447445414u;
constexpr float kTargetTileSize = 10.0f;  // metres
}  // namespace

GrassLayout::GrassLayout(std::int64_t bladeCount, float size, std::uint32_t s)
    : count(std::max<std::int64_t>(bladeCount, 0)), fieldSize(size), seed(s) {
  tilesPerSide = std::max(1, static_cast<int>(std::lround(fieldSize / kTargetTileSize)));
  tileSize = fieldSize / static_cast<float>(tilesPerSide);
}

std::int64_t GrassLayout::bladesInTile(int tile) const {
  const std::int64_t tiles = tileCount();
  return count / tiles + (tile < count % tiles ? 1 : 0);
}

glm::vec2 GrassLayout::tileOrigin(int tile) const {
  const int tx = tile % tilesPerSide, tz = tile / tilesPerSide;
  return glm::vec2(-fieldSize * 0.5f + tx * tileSize, -fieldSize * 0.5f + tz * tileSize);
}

glm::vec2 r2Point(std::uint32_t tile, std::uint32_t k, std::uint32_t seed) {
  // Each tile starts its sequence at its own hashed index, so neighbouring tiles do not repeat.
  const std::uint32_t start = hash32(tile * 0x9E3779B9u ^ seed);
  const std::uint32_t n = start + k;
  const std::uint32_t x = n * kR2StepX, z = n * kR2StepZ;  // wraps modulo 2^32: the fractional part
  return glm::vec2(static_cast<float>(x >> 8), static_cast<float>(z >> 8)) * (1.0f / 16777216.0f);
}

BladeInstance bladeAt(const GrassLayout& layout, const Terrain& terrain, int tile, std::uint32_t k) {
  const glm::vec2 p = layout.tileOrigin(tile) + r2Point(static_cast<std::uint32_t>(tile), k, layout.seed) * layout.tileSize;
  const std::uint32_t h = hash32(static_cast<std::uint32_t>(tile) * 65537u + k * 2654435761u + layout.seed);
  BladeInstance b;
  b.root = glm::vec3(p.x, terrain.heightAt(p.x, p.y), p.y);
  b.rotation = unitFloat(h) * 6.28318530718f;
  b.height = 0.6f + 0.8f * unitFloat(hash32(h));
  return b;
}

std::vector<BladeInstance> generateBlades(const GrassLayout& layout, const Terrain& terrain) {
  std::vector<BladeInstance> blades;
  blades.reserve(static_cast<std::size_t>(layout.count));
  for (int t = 0; t < layout.tileCount(); ++t) {
    const std::int64_t n = layout.bladesInTile(t);
    for (std::int64_t k = 0; k < n; ++k) blades.push_back(bladeAt(layout, terrain, t, static_cast<std::uint32_t>(k)));
  }
  return blades;
}

}  // namespace scene
