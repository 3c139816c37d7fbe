// The per-blade cache's pool (scene/BladePool.h): runs, reuse, eviction and the budget.
#include "scene/BladePool.h"

#include <gtest/gtest.h>

using namespace scene;

TEST(BladePool, RunsTileThePoolAndFreedRoomMerges) {
  BladePool pool(1000);
  BladeRun* a = pool.allocate({0, 0}, 300, 1);
  BladeRun* b = pool.allocate({1, 0}, 300, 1);
  BladeRun* c = pool.allocate({2, 0}, 300, 1);
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(pool.find({0, 0})->first, 0u);
  EXPECT_EQ(pool.find({1, 0})->first, 300u);
  EXPECT_EQ(pool.find({2, 0})->first, 600u);
  EXPECT_EQ(pool.stats().used, 900u);
  EXPECT_TRUE(pool.consistent());
  // All three drawn in frame 1: a fourth run of 300 does not fit, and none of them may go.
  EXPECT_EQ(pool.allocate({3, 0}, 300, 1), nullptr);
  EXPECT_EQ(pool.find({3, 0}), nullptr);
  EXPECT_EQ(pool.stats().evictions, 0u);
  // In frame 2, with the middle one drawn last in frame 1 and the others earlier, the oldest goes.
  pool.find({1, 0})->lastUsed = 2;
  pool.find({2, 0})->lastUsed = 0;
  BladeRun* d = pool.allocate({3, 0}, 300, 2);
  ASSERT_NE(d, nullptr);
  EXPECT_EQ(pool.find({2, 0}), nullptr) << "the least recently used run is the one given up";
  EXPECT_NE(pool.find({0, 0}), nullptr);
  EXPECT_EQ(pool.stats().evictions, 1u);
  EXPECT_TRUE(pool.consistent());
  // Rebuilding a tile with more records frees its old run first (0..300), and 350 records then need
  // the idle run beside it too (300..600, the older of the two idle ones by key).
  ASSERT_NE(pool.allocate({0, 0}, 350, 3), nullptr);
  EXPECT_EQ(pool.find({0, 0})->first, 0u);
  EXPECT_EQ(pool.find({1, 0}), nullptr);
  EXPECT_NE(pool.find({3, 0}), nullptr);
  EXPECT_EQ(pool.stats().tiles, 2u);
  EXPECT_EQ(pool.stats().evictions, 2u);
  EXPECT_TRUE(pool.consistent());
  pool.clear();
  EXPECT_EQ(pool.stats().used, 0u);
  EXPECT_TRUE(pool.consistent());
  ASSERT_NE(pool.allocate({9, 9}, 1000, 4), nullptr) << "after clear the whole pool is one free run";
}

TEST(BladePool, NeverMoreThanItsCapacity) {
  BladePool pool(1 << 16);
  EXPECT_EQ(pool.allocate({0, 0}, (1 << 16) + 1, 1), nullptr);
  EXPECT_EQ(pool.allocate({0, 0}, 0, 1), nullptr);
  // A walk: every frame a row of new tiles of varying size comes into reach.
  std::uint64_t frame = 1;
  for (int step = 0; step < 400; ++step, ++frame) {
    for (int i = 0; i < 6; ++i) {
      const std::uint32_t records = 500 + static_cast<std::uint32_t>((step * 37 + i * 101) % 4000);
      pool.allocate({step, i}, records, frame);
    }
    ASSERT_LE(pool.stats().used, pool.capacity());
    ASSERT_TRUE(pool.consistent()) << "step " << step;
  }
  EXPECT_GT(pool.stats().evictions, 0u);
}

TEST(BladePool, RunSizesLeaveRoomToGrowAndStayWithinTheTile) {
  EXPECT_EQ(bladeRunSize(0, 100), 0u);
  EXPECT_EQ(bladeRunSize(100, 1000), 141u);
  EXPECT_EQ(bladeRunSize(900, 1000), 1000u);
  EXPECT_EQ(bladeRunSize(1, 1), 1u);
  EXPECT_EQ(bladeRunSize(500, 100), 500u) << "never less than what the draws read";
}

#include "scene/Meadow.h"
#include "scene/ScreenDensity.h"
#include "scene/WorldOrigin.h"

#include <cstdio>

namespace {
// What the renderer's blade cache does each frame (render/BladeCache.cpp), for a walker at world
// (x, z): the plan of every draw within reach, its needs, the pool's reservations.
struct Walk {
  Terrain terrain{1u};
  GrassLayout layout;
  Meadow meadow;
  ScreenDensity screen;
  BladePool pool{1u << 20};  // render::BladeCache::kRecords
  std::uint64_t frame = 0, wanted = 0, held = 0, built = 0;
  explicit Walk(std::int64_t blades) : layout(blades, 100.0f, 1u), screen(ScreenDensity::forScreen(layout.density(), 720, 60.0f)) {}
  void step(double x, double z) {
    const glm::dvec3 origin = renderOrigin(x, z);
    const auto& tiles = meadow.around(terrain, x, z, kGrassDistance + kBladeReach, origin, -1);
    const glm::vec3 eye(static_cast<float>(x - origin.x), terrain.heightAt(x, z) + 1.7f, static_cast<float>(z - origin.z));
    const auto plan = planTiles(layout, tiles, origin, Frustum::everything(), eye, kGrassDistance, -1, screen);
    const auto needs = bladeNeeds(plan, glm::vec2(eye.x, eye.z), 8);
    const auto builds = pool.reserve(needs, ++frame, 1u << 18, &held);
    wanted = needs.size();
    for (const auto& b : builds) built += b.records;
  }
};
}  // namespace

TEST(BladePool, ABudgetThatHoldsTheMostBladesAndA2KmWalk) {
  for (std::int64_t blades : {1000000LL, 16777216LL}) {
    Walk w(blades);
    // Standing: within a few frames every tile within reach has its run.
    for (int i = 0; i < 6; ++i) w.step(-8.0, 22.0);
    EXPECT_EQ(w.held, w.wanted) << blades << " blades: " << w.held << " of " << w.wanted << " tiles held";
    const std::uint64_t standing = w.pool.stats().used;
    std::printf("[ info ] %lld blades: %llu tiles within reach hold %llu records (%.1f MiB of 64)\n",
                static_cast<long long>(blades), static_cast<unsigned long long>(w.wanted),
                static_cast<unsigned long long>(standing), standing * 64.0 / 1048576.0);
    // 2 km east at 0.4 m a frame (twice the running speed at 60 frames a second): never over the
    // budget, the books always balanced, and never more than a few tiles a frame without their run.
    std::uint64_t worst = 0, waiting = 0, asked = 0;
    for (int i = 1; i <= 5000; ++i) {
      w.step(-8.0 + 0.4 * i, 22.0);
      ASSERT_LE(w.pool.stats().used, w.pool.capacity());
      if (i % 250 == 0) ASSERT_TRUE(w.pool.consistent()) << "after " << 0.4 * i << " m";
      worst = std::max(worst, w.wanted - w.held);
      waiting += w.wanted - w.held;
      asked += w.wanted;
    }
    std::printf("[ info ] %lld blades, 2 km: %llu runs built (%.1f M records), at worst %llu of %llu tiles a frame without "
                "one, %.2f %% of all tile-frames\n",
                static_cast<long long>(blades), static_cast<unsigned long long>(w.pool.stats().builds),
                w.built / 1e6, static_cast<unsigned long long>(worst), static_cast<unsigned long long>(w.wanted),
                100.0 * static_cast<double>(waiting) / static_cast<double>(asked));
    // Those are drawn by placement (the same picture) while the frame's build budget makes them wait.
    EXPECT_LE(waiting, asked / 50) << blades << " blades: tile-frames drawn without the cache over the walk";
    EXPECT_LE(w.pool.stats().used, std::uint64_t(1) << 20);
    EXPECT_GT(w.pool.stats().builds, 100u);
    // Tiles out of reach leave the pool: its books are as large as the reach, not the walk.
    EXPECT_LE(w.pool.stats().tiles, w.wanted + BladePool::kGraceFrames * 20) << blades << " blades: runs kept after 2 km";
  }
}
