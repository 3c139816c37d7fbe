// The bookkeeping of the per-blade cache (render/BladeCache): a pool of fixed-size records, one per
// blade, of a fixed budget. A tile that comes into reach gets one contiguous run of records, its
// blades 0, 1, 2, ... in order (any prefix of a tile's blades covers it evenly, scene/GrassField.h,
// so the run holds the first n). A tile keeps its run until it needs more blades than it holds, or
// until the room is needed for a tile of this frame: runs go least recently used first, never one
// in use this frame. When even that leaves no room, the tile is not cached and is drawn as it is
// without the cache. No GL in here.
#pragma once

#include "scene/GrassField.h"

#include <cstdint>
#include <map>
#include <vector>
#include <unordered_map>

namespace scene {

struct BladeRun {
  std::uint32_t first = 0;     // the run's first record in the pool
  std::uint32_t records = 0;   // records in the run: the tile's first `records` blades
  std::uint64_t lastUsed = 0;  // the frame that last needed it
};

// What one tile needs of the pool this frame: its first `records` blades, at `distance` metres.
struct BladeNeed {
  TileKey key;
  std::int64_t records = 0;
  std::int64_t tileBlades = 0;
  glm::vec2 origin{0.0f};  // the tile's corner, render space
  float distance = 0.0f;
};
// A run to build this frame.
struct BladeBuild {
  TileKey key;
  glm::vec2 origin{0.0f};
  std::uint32_t first = 0, records = 0;
};

// The records a planned draw reads: blades are drawn `bladesPerInstance` to an instance, so the
// last instance reads up to a whole instance past the count (those past the tile's blades draw
// nothing); blade j of a sub-cell is blade j * 16 + sub-cell of its tile.
std::int64_t recordsRead(const TileDraw& t, int bladesPerInstance);
// The needs of a plan (several draws of one tile make one need), nearest tile first.
std::vector<BladeNeed> bladeNeeds(const std::vector<TileDraw>& plan, const glm::vec2& eye, int bladesPerInstance);

struct BladePoolStats {
  std::uint64_t capacity = 0;   // records
  std::uint64_t used = 0;       // records in runs
  std::uint64_t tiles = 0;      // runs
  std::uint64_t builds = 0;     // runs (re)built, since the pool was made
  std::uint64_t built = 0;      // records built, since the pool was made
  std::uint64_t evictions = 0;  // runs given up for others, since the pool was made
};

class BladePool {
 public:
  explicit BladePool(std::uint32_t capacity);

  // The tile's run, or nullptr.
  BladeRun* find(TileKey key);
  // A new run of `records` records for the tile (its old run, if any, is freed first), for frame
  // `frame`. Frees runs not used in this frame, least recently used first, until it fits; nullptr
  // (and the tile has no run) when it cannot.
  BladeRun* allocate(TileKey key, std::uint32_t records, std::uint64_t frame);
  // Keeps the runs that hold what `needs` ask for and (re)allocates the others, nearest first, until
  // the pool or `budget` records run out; returns the runs to build (`held`: the tiles that have
  // their run). Runs of tiles no need has asked for in kGraceFrames frames (out of reach) are freed,
  // so the books stay as small as the reach, however far the walk.
  static constexpr std::uint64_t kGraceFrames = 10;
  // At most `maxRuns` runs are (re)built a frame: after a jump every tile within reach is new, and
  // building them over a few frames keeps any one frame from paying for them all.
  std::vector<BladeBuild> reserve(const std::vector<BladeNeed>& needs, std::uint64_t frame, std::uint64_t budget,
                                  std::uint64_t* held = nullptr, std::size_t maxRuns = 64);
  // Forgets every run (what the blades look like has changed).
  void clear();

  const BladePoolStats& stats() const { return stats_; }
  std::uint32_t capacity() const { return capacity_; }
  // Checks the free list and the runs against each other: they tile the pool exactly (tests).
  bool consistent() const;

 private:
  struct KeyHash {
    std::size_t operator()(TileKey k) const { return std::hash<std::uint64_t>()((std::uint64_t(std::uint32_t(k.x)) << 32) | std::uint32_t(k.z)); }
  };
  bool take(std::uint32_t records, std::uint32_t& first);  // first fit from the free list
  void give(std::uint32_t first, std::uint32_t records);   // back to the free list, merged with its neighbours
  void erase(std::unordered_map<TileKey, BladeRun, KeyHash>::iterator it);

  std::uint32_t capacity_;
  std::map<std::uint32_t, std::uint32_t> free_;  // first record -> records
  std::unordered_map<TileKey, BladeRun, KeyHash> runs_;
  BladePoolStats stats_;
};

// The records a tile's run should hold for draws that need its first `blades`: a quarter more, so
// that walking towards the tile does not rebuild it every few frames, and never more than `most`.
std::uint32_t bladeRunSize(std::int64_t blades, std::int64_t most);

}  // namespace scene
