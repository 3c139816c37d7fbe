#include "scene/Meadow.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace scene {

void Meadow::reset() { ranges_.clear(); }

glm::vec2 Meadow::heightRange(const Terrain& terrain, TileKey key, bool sample) {
  const std::uint64_t k = pack(key);
  auto it = ranges_.find(k);
  if (it != ranges_.end()) return it->second;
  if (!sample) return glm::vec2(terrain.minHeight(), terrain.maxHeight());
  if (ranges_.size() >= kMaxCached) {
    // Drop the half farthest from where the walker was last: the cache never grows past its bound.
    for (auto i = ranges_.begin(); i != ranges_.end();) {
      const int kx = static_cast<int>(static_cast<std::int32_t>(i->first >> 32));
      const int kz = static_cast<int>(static_cast<std::int32_t>(i->first & 0xFFFFFFFFu));
      if (std::max(std::abs(kx - lastCentre_.x), std::abs(kz - lastCentre_.z)) > 16) i = ranges_.erase(i);
      else ++i;
    }
    if (ranges_.size() >= kMaxCached) ranges_.clear();
  }
  // Every other finest-grid sample (1 m) under the tile and a blade's reach beyond it.
  const auto step = static_cast<std::int64_t>(std::llround(kTileSize / kGridSpacing));
  const std::int64_t i0 = static_cast<std::int64_t>(key.x) * step - 2, j0 = static_cast<std::int64_t>(key.z) * step - 2;
  float lo = 1e30f, hi = -1e30f;
  for (std::int64_t j = j0; j <= j0 + step + 4; j += 2)
    for (std::int64_t i = i0; i <= i0 + step + 4; i += 2) {
      const float h = terrain.gridHeight(i, j);
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
  const glm::vec2 r(lo - kRangePad, hi + kRangePad);
  ranges_.emplace(k, r);
  return r;
}

MeadowTile Meadow::make(const Terrain& terrain, TileKey key, const glm::dvec3& origin, int& budget) {
  const bool known = ranges_.count(pack(key)) != 0;
  const glm::vec2 r = heightRange(terrain, key, known || budget != 0);
  if (!known && budget > 0) --budget;
  const glm::vec2 o = glm::vec2(GrassLayout::tileOrigin(key) - glm::dvec2(origin.x, origin.z));
  const float pad = kBladeReach;
  return {key, {glm::vec3(o.x - pad, r.x, o.y - pad), glm::vec3(o.x + kTileSize + pad, r.y + pad, o.y + kTileSize + pad)}};
}

const std::vector<MeadowTile>& Meadow::around(const Terrain& terrain, double x, double z, double reach,
                                              const glm::dvec3& origin, int budget) {
  tiles_.clear();
  pending_.clear();
  lastCentre_ = tileAt(x, z);
  const TileKey lo = tileAt(x - reach, z - reach), hi = tileAt(x + reach, z + reach);
  for (int tz = lo.z; tz <= hi.z; ++tz)
    for (int tx = lo.x; tx <= hi.x; ++tx) {
      // The nearest point of the tile's square to the walker.
      const double nx = std::clamp(x, tx * static_cast<double>(kTileSize), (tx + 1) * static_cast<double>(kTileSize));
      const double nz = std::clamp(z, tz * static_cast<double>(kTileSize), (tz + 1) * static_cast<double>(kTileSize));
      const double d2 = (nx - x) * (nx - x) + (nz - z) * (nz - z);
      if (d2 > reach * reach) continue;
      if (ranges_.count(pack({tx, tz}))) tiles_.push_back(make(terrain, {tx, tz}, origin, budget));
      else pending_.push_back({d2, {tx, tz}});
    }
  // New ground: the nearest tiles get their ranges first.
  std::sort(pending_.begin(), pending_.end(), [](const Pending& a, const Pending& b) { return a.d2 < b.d2; });
  for (const Pending& p : pending_) tiles_.push_back(make(terrain, p.key, origin, budget));
  return tiles_;
}

std::vector<MeadowTile> fieldTiles(const GrassLayout& layout, const HeightGrid& grid) {
  std::vector<MeadowTile> out;
  const int perTile = static_cast<int>(std::lround(kTileSize / kGridSpacing));
  for (int t = 0; t < layout.fieldTileCount(); ++t) {
    const TileKey key = layout.fieldTile(t);
    const int i0 = (key.x - layout.firstTile) * perTile, j0 = (key.z - layout.firstTile) * perTile;
    float lo = 1e30f, hi = -1e30f;
    for (int j = j0; j <= j0 + perTile; ++j)
      for (int i = i0; i <= i0 + perTile; ++i) {
        lo = std::min(lo, grid.height(i, j));
        hi = std::max(hi, grid.height(i, j));
      }
    const glm::vec2 o = glm::vec2(GrassLayout::tileOrigin(key));
    const float pad = kBladeReach;
    out.push_back({key, {glm::vec3(o.x - pad, lo, o.y - pad), glm::vec3(o.x + kTileSize + pad, hi + pad, o.y + kTileSize + pad)}});
  }
  return out;
}

}  // namespace scene
