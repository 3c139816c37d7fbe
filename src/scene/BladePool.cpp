#include "scene/BladePool.h"

#include <algorithm>
#include <vector>

namespace scene {

BladePool::BladePool(std::uint32_t capacity) : capacity_(capacity) {
  stats_.capacity = capacity;
  clear();
}

void BladePool::clear() {
  free_.clear();
  runs_.clear();
  if (capacity_) free_[0] = capacity_;
  stats_.used = stats_.tiles = 0;
}

BladeRun* BladePool::find(TileKey key) {
  auto it = runs_.find(key);
  return it == runs_.end() ? nullptr : &it->second;
}

bool BladePool::take(std::uint32_t records, std::uint32_t& first) {
  for (auto it = free_.begin(); it != free_.end(); ++it) {
    if (it->second < records) continue;
    first = it->first;
    const std::uint32_t left = it->second - records;
    free_.erase(it);
    if (left) free_[first + records] = left;
    return true;
  }
  return false;
}

void BladePool::give(std::uint32_t first, std::uint32_t records) {
  auto next = free_.lower_bound(first);
  if (next != free_.end() && next->first == first + records) {
    records += next->second;
    next = free_.erase(next);
  }
  if (next != free_.begin()) {
    auto prev = std::prev(next);
    if (prev->first + prev->second == first) {
      prev->second += records;
      return;
    }
  }
  free_[first] = records;
}

void BladePool::erase(std::unordered_map<TileKey, BladeRun, KeyHash>::iterator it) {
  give(it->second.first, it->second.records);
  stats_.used -= it->second.records;
  stats_.tiles -= 1;
  runs_.erase(it);
}

BladeRun* BladePool::allocate(TileKey key, std::uint32_t records, std::uint64_t frame) {
  if (auto it = runs_.find(key); it != runs_.end()) erase(it);
  if (records == 0 || records > capacity_) return nullptr;
  std::uint32_t first = 0;
  if (!take(records, first)) {
    // Runs not drawn this frame, oldest first.
    std::vector<std::pair<std::uint64_t, TileKey>> idle;
    for (const auto& [k, run] : runs_)
      if (run.lastUsed < frame) idle.emplace_back(run.lastUsed, k);
    std::sort(idle.begin(), idle.end(), [](const auto& a, const auto& b) {
      return a.first != b.first ? a.first < b.first : (a.second.x != b.second.x ? a.second.x < b.second.x : a.second.z < b.second.z);
    });
    bool fits = false;
    for (const auto& [when, k] : idle) {
      erase(runs_.find(k));
      stats_.evictions += 1;
      if (take(records, first)) {
        fits = true;
        break;
      }
    }
    if (!fits) return nullptr;
  }
  BladeRun& run = runs_[key];
  run.first = first;
  run.records = records;
  run.lastUsed = frame;
  stats_.used += records;
  stats_.tiles += 1;
  stats_.builds += 1;
  stats_.built += records;
  return &run;
}

bool BladePool::consistent() const {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> spans(free_.begin(), free_.end());
  std::uint64_t used = 0;
  for (const auto& [k, run] : runs_) {
    spans.emplace_back(run.first, run.records);
    used += run.records;
  }
  std::sort(spans.begin(), spans.end());
  std::uint64_t at = 0;
  for (std::size_t i = 0; i < spans.size(); ++i) {
    if (spans[i].first != at || spans[i].second == 0) return false;
    // Two free spans side by side should have been merged.
    if (i > 0 && free_.count(spans[i].first) && free_.count(spans[i - 1].first)) return false;
    at += spans[i].second;
  }
  return at == capacity_ && used == stats_.used && runs_.size() == stats_.tiles;
}

std::int64_t recordsRead(const TileDraw& t, int bladesPerInstance) {
  if (t.count <= 0) return 0;
  const std::int64_t drawn = (t.count + bladesPerInstance - 1) / bladesPerInstance * bladesPerInstance;
  return t.subCell < 0 ? drawn : (drawn - 1) * kSubCells + t.subCell + 1;
}

std::vector<BladeNeed> bladeNeeds(const std::vector<TileDraw>& plan, const glm::vec2& eye, int bladesPerInstance) {
  std::vector<BladeNeed> needs;
  std::unordered_map<std::uint64_t, std::size_t> index;
  for (const auto& t : plan) {
    const std::uint64_t key = (std::uint64_t(std::uint32_t(t.key.x)) << 32) | std::uint32_t(t.key.z);
    auto [it, fresh] = index.try_emplace(key, needs.size());
    if (fresh) {
      const glm::vec2 centre = t.origin + glm::vec2(kTileSize * 0.5f);
      needs.push_back({t.key, 0, t.tileBlades, t.origin, glm::distance(centre, eye)});
    }
    BladeNeed& n = needs[it->second];
    n.records = std::max(n.records, recordsRead(t, bladesPerInstance));
  }
  std::stable_sort(needs.begin(), needs.end(), [](const BladeNeed& a, const BladeNeed& b) { return a.distance < b.distance; });
  return needs;
}

std::vector<BladeBuild> BladePool::reserve(const std::vector<BladeNeed>& needs, std::uint64_t frame, std::uint64_t budget,
                                           std::uint64_t* held, std::size_t maxRuns) {
  std::vector<BladeBuild> builds;
  std::uint64_t kept = 0;
  for (const BladeNeed& n : needs) {
    if (n.records <= 0) continue;
    BladeRun* run = find(n.key);
    if (run && run->records >= n.records) {
      run->lastUsed = frame;
      kept += 1;
      continue;
    }
    const std::uint32_t records = bladeRunSize(n.records, std::max(n.records, n.tileBlades));
    if (records > budget || builds.size() >= maxRuns) continue;
    run = allocate(n.key, records, frame);
    if (!run) continue;
    budget -= records;
    kept += 1;
    builds.push_back({n.key, n.origin, run->first, records});
  }
  if (held) *held = kept;
  if (frame > kGraceFrames) {
    for (auto it = runs_.begin(); it != runs_.end();) {
      auto next = std::next(it);
      if (it->second.lastUsed + kGraceFrames < frame) erase(it);
      it = next;
    }
  }
  return builds;
}

std::uint32_t bladeRunSize(std::int64_t blades, std::int64_t most) {
  if (blades <= 0 || most <= 0) return 0;
  const std::int64_t roomy = blades + blades / 4 + 16;
  return static_cast<std::uint32_t>(std::max(blades, std::min({roomy, most, std::int64_t(0xFFFFFFF)})));
}

}  // namespace scene
