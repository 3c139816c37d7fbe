#include "scene/GrassField.h"

#include <algorithm>
#include <limits>

#include "scene/GrassLod.h"
#include "scene/Hash.h"

#include <algorithm>
#include <cmath>

namespace scene {

namespace {
// 2^32 / g and 2^32 / g^2 for the plastic number g = 1.32471795724...: R2's two irrational steps.
constexpr std::uint32_t kR2StepX = 3242174889u;
constexpr std::uint32_t kR2StepZ = 2447445414u;
}  // namespace

int tilesForField(float fieldSize) { return std::max(1, static_cast<int>(std::lround(fieldSize / kTargetTileSize))); }

GrassLayout::GrassLayout(std::int64_t bladeCount, float size, std::uint32_t s)
    : count(std::max<std::int64_t>(bladeCount, 0)), fieldSize(size), seed(s) {
  tilesPerSide = tilesForField(fieldSize);
  tileSize = fieldSize / static_cast<float>(tilesPerSide);
}

Aabb tileBounds(const GrassLayout& layout, const Terrain& terrain, int tile) {
  const glm::vec2 o = layout.tileOrigin(tile);
  const float cell = terrain.cellSize();
  const int i0 = static_cast<int>(std::floor((o.x + terrain.half()) / cell));
  const int j0 = static_cast<int>(std::floor((o.y + terrain.half()) / cell));
  const int n = static_cast<int>(std::ceil(layout.tileSize / cell));
  float lo = 1e30f, hi = -1e30f;
  for (int j = j0; j <= j0 + n; ++j)
    for (int i = i0; i <= i0 + n; ++i) {
      float h = terrain.gridHeight(i, j);
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
  const float tallest = kBladeBaseHeight * 1.4f;
  return {glm::vec3(o.x - tallest, lo, o.y - tallest),
          glm::vec3(o.x + layout.tileSize + tallest, hi + tallest, o.y + layout.tileSize + tallest)};
}

std::vector<TileDraw> planTiles(const GrassLayout& layout, const std::vector<Aabb>& bounds, const Frustum& frustum,
                                const glm::vec3& eye, float maxDistance, int forceLod) {
  std::vector<TileDraw> out;
  for (int t = 0; t < layout.tileCount() && t < static_cast<int>(bounds.size()); ++t) {
    const std::int64_t n = layout.bladesInTile(t);
    if (n == 0) continue;
    // Horizontal distance, as the vertex shader measures it for each blade's density.
    const glm::vec3 level(eye.x, glm::clamp(eye.y, bounds[t].lo.y, bounds[t].hi.y), eye.z);
    const float d = distanceToBox(level, bounds[t]);
    if (d > maxDistance || !frustum.intersects(bounds[t])) continue;
    if (d < kSubCellDistance) {
      // Near: plan each sub-cell, so density and detail follow the distance in 2.5 m steps.
      const glm::vec2 o = layout.tileOrigin(t);
      const float sub = layout.subCellSize(), pad = kBladeBaseHeight * 1.4f;
      for (int c = 0; c < kSubCells; ++c) {
        const std::int64_t nc = bladesInSubCell(n, c);
        if (nc == 0) continue;
        const glm::vec2 a = o + glm::vec2(static_cast<float>(c % kSubCellsPerSide), static_cast<float>(c / kSubCellsPerSide)) * sub;
        const Aabb box{glm::vec3(a.x - pad, bounds[t].lo.y, a.y - pad), glm::vec3(a.x + sub + pad, bounds[t].hi.y, a.y + sub + pad)};
        const float dc = distanceToBox(glm::vec3(eye.x, glm::clamp(eye.y, box.lo.y, box.hi.y), eye.z), box);
        if (dc > maxDistance || !frustum.intersects(box)) continue;
        TileDraw draw;
        draw.tile = t;
        draw.subCell = c;
        draw.lod = forceLod >= 0 ? forceLod : lodForDistance(dc);
        draw.count = bladesToDraw(nc, dc);
        if (draw.count > 0) out.push_back(draw);
      }
      continue;
    }
    TileDraw draw;
    draw.tile = t;
    draw.lod = forceLod >= 0 ? forceLod : lodForDistance(d);
    draw.count = bladesToDraw(n, d);
    if (draw.count > 0) out.push_back(draw);
  }
  return out;
}

std::int64_t GrassLayout::bladesInTile(int tile) const {
  const std::int64_t tiles = tileCount();
  return count / tiles + (tile < count % tiles ? 1 : 0);
}

glm::vec2 GrassLayout::tileOrigin(int tile) const {
  const int tx = tile % tilesPerSide, tz = tile / tilesPerSide;
  return glm::vec2(-fieldSize * 0.5f + tx * tileSize, -fieldSize * 0.5f + tz * tileSize);
}

glm::vec2 r2Point(std::uint32_t tile, std::uint32_t cell, std::uint32_t j, std::uint32_t seed) {
  // Each sub-cell starts its sequence at its own hashed index, so neighbours do not repeat.
  const std::uint32_t start = hash32((tile * kSubCells + cell) * 0x9E3779B9u ^ seed);
  const std::uint32_t n = start + j;
  const std::uint32_t x = n * kR2StepX, z = n * kR2StepZ;  // wraps modulo 2^32: the fractional part
  return glm::vec2(static_cast<float>(x >> 8), static_cast<float>(z >> 8)) * (1.0f / 16777216.0f);
}

BladeInstance bladeAt(const GrassLayout& layout, const Terrain& terrain, int tile, std::uint32_t k) {
  const std::uint32_t cell = k % kSubCells, j = k / kSubCells;
  const float sub = layout.subCellSize();
  const glm::vec2 cellOrigin = layout.tileOrigin(tile) + glm::vec2(static_cast<float>(cell % kSubCellsPerSide),
                                                                    static_cast<float>(cell / kSubCellsPerSide)) * sub;
  const glm::vec2 p = cellOrigin + r2Point(static_cast<std::uint32_t>(tile), cell, j, layout.seed) * sub;
  const std::uint32_t h = hash32(static_cast<std::uint32_t>(tile) * 65537u + k * 2654435761u + layout.seed);
  BladeInstance b;
  b.root = glm::vec3(p.x, terrain.heightAt(p.x, p.y), p.y);
  b.rotation = unitFloat(h) * 6.28318530718f;
  b.height = 0.6f + 0.8f * unitFloat(hash32(h));
  return b;
}

void appendTileBlades(const GrassLayout& layout, const Terrain& terrain, int firstTile, int endTile,
                      std::vector<BladeInstance>& out) {
  for (int t = std::max(firstTile, 0); t < std::min(endTile, layout.tileCount()); ++t) {
    const std::int64_t n = layout.bladesInTile(t);
    for (std::int64_t k = 0; k < n; ++k) out.push_back(bladeAt(layout, terrain, t, static_cast<std::uint32_t>(k)));
  }
}

std::vector<BladeInstance> generateBlades(const GrassLayout& layout, const Terrain& terrain) {
  std::vector<BladeInstance> blades;
  blades.reserve(static_cast<std::size_t>(std::max<std::int64_t>(layout.count, 0)));
  appendTileBlades(layout, terrain, 0, layout.tileCount(), blades);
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
