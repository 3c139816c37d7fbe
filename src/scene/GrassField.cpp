#include "scene/GrassField.h"

#include "scene/GrassLod.h"
#include "scene/Hash.h"
#include "scene/ScreenDensity.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scene {

namespace {
// 2^32 / g and 2^32 / g^2 for the plastic number g = 1.32471795724...: R2's two irrational steps.
constexpr std::uint32_t kR2StepX = 3242174889u;
constexpr std::uint32_t kR2StepZ = 2447445414u;
}  // namespace

std::uint32_t tileHash(TileKey key, std::uint32_t seed) {
  // Two rounds of the hash over the key's 32-bit patterns: neighbouring keys (and keys 2^k apart)
  // give unrelated hashes, so no pattern repeats anywhere in the +-100,000 tiles of the world.
  return hash32(static_cast<std::uint32_t>(key.x) * 0x8DA6B343u ^ hash32(static_cast<std::uint32_t>(key.z) * 0xD8163841u ^ seed));
}

GrassLayout::GrassLayout(std::int64_t bladeCount, float size, std::uint32_t s)
    : count(std::max<std::int64_t>(bladeCount, 0)), fieldSize(std::max(size, 1.0f)), seed(s) {
  tilesPerSide = std::max(1, static_cast<int>(std::lround(fieldSize / kTileSize)));
  firstTile = -(tilesPerSide / 2);
}

std::int64_t GrassLayout::bladesInTile(TileKey key) const {
  const double expected = density() * static_cast<double>(kTileSize) * kTileSize;
  const double u = static_cast<double>(unitFloat(hash32(tileHash(key, seed) ^ 0x5BD1E995u)));
  return static_cast<std::int64_t>(std::floor(expected + u));
}

std::int64_t GrassLayout::fieldBlades() const {
  std::int64_t total = 0;
  for (int t = 0; t < fieldTileCount(); ++t) total += bladesInTile(fieldTile(t));
  return total;
}

glm::vec2 r2Point(std::uint32_t tile, std::uint32_t cell, std::uint32_t j, std::uint32_t seed) {
  // Each sub-cell starts its sequence at its own hashed index, so neighbours do not repeat.
  const std::uint32_t start = hash32((tile * kSubCells + cell) * 0x9E3779B9u ^ seed);
  const std::uint32_t n = start + j;
  const std::uint32_t x = n * kR2StepX, z = n * kR2StepZ;  // wraps modulo 2^32: the fractional part
  return glm::vec2(static_cast<float>(x >> 8), static_cast<float>(z >> 8)) * (1.0f / 16777216.0f);
}

glm::vec2 bladeOffset(std::uint32_t th, std::uint32_t k, std::uint32_t seed) {
  const std::uint32_t cell = k % kSubCells, j = k / kSubCells;
  const glm::vec2 corner(static_cast<float>(cell % kSubCellsPerSide), static_cast<float>(cell / kSubCellsPerSide));
  return corner * kSubCellSize + r2Point(th, cell, j, seed) * kSubCellSize;
}

BladeInstance bladeAt(const GrassLayout& layout, const Terrain& terrain, TileKey key, std::uint32_t k) {
  const std::uint32_t th = tileHash(key, layout.seed);
  const glm::vec2 o = glm::vec2(GrassLayout::tileOrigin(key));
  const glm::vec2 p = o + bladeOffset(th, k, layout.seed);
  const std::uint32_t h = hash32(th * 65537u + k * 2654435761u + layout.seed);
  BladeInstance b;
  b.root = glm::vec3(p.x, terrain.heightAt(p.x, p.y), p.y);
  b.rotation = unitFloat(h) * 6.28318530718f;
  b.height = 0.6f + 0.8f * unitFloat(hash32(h));
  return b;
}

std::vector<TileDraw> planTiles(const GrassLayout& layout, const std::vector<MeadowTile>& tiles, const glm::dvec3& origin,
                                const Frustum& frustum, const glm::vec3& eye, float maxDistance, int forceLod,
                                const ScreenDensity& screen) {
  std::vector<TileDraw> out;
  for (const MeadowTile& tile : tiles) {
    const std::int64_t n = layout.bladesInTile(tile.key);
    if (n == 0) continue;
    const Aabb& box = tile.box;
    // Horizontal distance, as the vertex shader measures it for each blade's density.
    const glm::vec3 level(eye.x, glm::clamp(eye.y, box.lo.y, box.hi.y), eye.z);
    const float d = distanceToBox(level, box);
    if (d > maxDistance || !frustum.intersects(box)) continue;
    TileDraw draw;
    draw.key = tile.key;
    draw.origin = glm::vec2(GrassLayout::tileOrigin(tile.key) - glm::dvec2(origin.x, origin.z));
    draw.tileBlades = n;
    if (d < kSubCellDistance) {
      // Near: plan each sub-cell, so density and detail follow the distance in 2.5 m steps.
      const float pad = kBladeReach;
      for (int c = 0; c < kSubCells; ++c) {
        const std::int64_t nc = bladesInSubCell(n, c);
        if (nc == 0) continue;
        const glm::vec2 a = draw.origin + glm::vec2(static_cast<float>(c % kSubCellsPerSide),
                                                    static_cast<float>(c / kSubCellsPerSide)) * kSubCellSize;
        const Aabb sub{glm::vec3(a.x - pad, box.lo.y, a.y - pad), glm::vec3(a.x + kSubCellSize + pad, box.hi.y, a.y + kSubCellSize + pad)};
        const float dc = distanceToBox(glm::vec3(eye.x, glm::clamp(eye.y, sub.lo.y, sub.hi.y), eye.z), sub);
        if (dc > maxDistance || !frustum.intersects(sub)) continue;
        TileDraw cell = draw;
        cell.subCell = c;
        cell.lod = forceLod >= 0 ? forceLod : lodForDistance(dc);
        cell.count = bladesToDraw(nc, dc, screen);
        if (cell.count > 0) out.push_back(cell);
      }
      continue;
    }
    draw.lod = forceLod >= 0 ? forceLod : lodForDistance(d);
    draw.count = bladesToDraw(n, d, screen);
    if (draw.count > 0) out.push_back(draw);
  }
  return out;
}

void sortNearFirst(std::vector<TileDraw>& draws, const glm::vec3& eye) {
  const auto distance2 = [&](const TileDraw& t) {
    const glm::vec2 centre = t.subCell < 0 ? t.origin + glm::vec2(kTileSize * 0.5f)
                                           : t.origin + (glm::vec2(static_cast<float>(t.subCell % kSubCellsPerSide),
                                                                   static_cast<float>(t.subCell / kSubCellsPerSide)) + 0.5f) * kSubCellSize;
    const glm::vec2 d = centre - glm::vec2(eye.x, eye.z);
    return glm::dot(d, d);
  };
  std::vector<std::pair<float, std::size_t>> order;
  order.reserve(draws.size());
  for (std::size_t i = 0; i < draws.size(); ++i) order.emplace_back(distance2(draws[i]), i);
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<TileDraw> sorted;
  sorted.reserve(draws.size());
  for (const auto& [d, i] : order) sorted.push_back(draws[i]);
  draws.swap(sorted);
}

void appendTileBlades(const GrassLayout& layout, const Terrain& terrain, int firstTile, int endTile,
                      std::vector<BladeInstance>& out) {
  for (int t = std::max(firstTile, 0); t < std::min(endTile, layout.fieldTileCount()); ++t) {
    const TileKey key = layout.fieldTile(t);
    const std::int64_t n = layout.bladesInTile(key);
    for (std::int64_t k = 0; k < n; ++k) out.push_back(bladeAt(layout, terrain, key, static_cast<std::uint32_t>(k)));
  }
}

std::vector<BladeInstance> generateBlades(const GrassLayout& layout, const Terrain& terrain) {
  std::vector<BladeInstance> blades;
  blades.reserve(static_cast<std::size_t>(std::max<std::int64_t>(layout.fieldBlades(), 0)));
  appendTileBlades(layout, terrain, 0, layout.fieldTileCount(), blades);
  return blades;
}

bool checkedBytes(std::int64_t count, std::uint64_t elementSize, std::uint64_t limit, std::uint64_t& bytes) {
  if (count < 0) return false;
  const auto n = static_cast<std::uint64_t>(count);
  if (elementSize != 0 && n > std::numeric_limits<std::uint64_t>::max() / elementSize) return false;
  bytes = n * elementSize;
  return bytes <= limit;
}

}  // namespace scene
