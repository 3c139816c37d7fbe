// The endless terrain's clipmap, without GL: windows follow the camera on even indices, moves
// refill only the strips they uncover, ring shapes leave exactly the inner level's window, the
// morph reaches 1 at every level's border and is 0 where the next level meets it, and the heights
// there agree bit for bit (no cracks), however far out the camera is.
#include "scene/Clipmap.h"
#include "scene/Meadow.h"
#include "scene/WorldOrigin.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

using namespace scene;

namespace {
std::int64_t covered(const std::vector<SampleRect>& rects, int level) {
  std::int64_t n = 0;
  for (const auto& r : rects)
    if (r.level == level) n += r.count();
  return n;
}
}  // namespace

TEST(Clipmap, WindowsAreEvenAndCentredOnTheCamera) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> pos(-1e6, 1e6);
  for (int k = 0; k < 200; ++k) {
    const double x = pos(rng), z = pos(rng);
    Clipmap c;
  c.setLevels(kClipmapLevels);
    c.setLevels(kClipmapLevels);  // every level a land draws (the hills draw the first kHillsLevels)
    std::vector<SampleRect> dirty;
    c.update(x, z, dirty);
    for (int l = 0; l < c.levels(); ++l) {
      const glm::i64vec2 o = c.origin(l);
      EXPECT_EQ(o.x % 2, 0);
      EXPECT_EQ(o.y % 2, 0);
      const double s = levelSpacing(l);
      const double cx = x / s - static_cast<double>(o.x + kClipmapQuads / 2);
      const double cz = z / s - static_cast<double>(o.y + kClipmapQuads / 2);
      EXPECT_LE(std::abs(cx), 1.0);
      EXPECT_LE(std::abs(cz), 1.0);
      if (l > 0) {
        const glm::ivec2 h = c.holeOffset(l);
        EXPECT_GE(h.x, kClipmapQuads / 4 - 1);
        EXPECT_LE(h.x, kClipmapQuads / 4 + 1);
        EXPECT_GE(h.y, kClipmapQuads / 4 - 1);
        EXPECT_LE(h.y, kClipmapQuads / 4 + 1);
      }
    }
  }
}

TEST(Clipmap, AJumpRefillsEverythingAStepOnlyTheStrips) {
  Clipmap c;
  c.setLevels(kClipmapLevels);
  std::vector<SampleRect> dirty;
  c.update(123.4, -56.7, dirty);
  const std::int64_t side = kClipmapQuads + 1 + 2 * kClipmapMargin;
  for (int l = 0; l < c.levels(); ++l) EXPECT_EQ(covered(dirty, l), side * side);
  // Walk 1.2 m along x: level 0 (0.5 m cells, windows on 1 m steps) moves by 2 or 0 columns.
  dirty.clear();
  c.update(124.6, -56.7, dirty);
  const std::int64_t n0 = covered(dirty, 0);
  EXPECT_TRUE(n0 == 2 * side || n0 == 0 || n0 == 4 * side) << n0;
  EXPECT_LE(covered(dirty, 5), 2 * side);
  // Standing still refills nothing.
  dirty.clear();
  c.update(124.6, -56.7, dirty);
  EXPECT_TRUE(dirty.empty());
  // Every dirty strip lies inside what the level holds now, and the strips do not overlap.
  dirty.clear();
  c.update(131.0, -50.0, dirty);
  std::set<std::pair<std::int64_t, std::int64_t>> cells;
  for (const auto& r : dirty) {
    if (r.level != 0) continue;
    const SampleRect h = c.held(0);
    EXPECT_GE(r.x0, h.x0);
    EXPECT_LE(r.x1, h.x1);
    EXPECT_GE(r.z0, h.z0);
    EXPECT_LE(r.z1, h.z1);
    for (auto z = r.z0; z < r.z1; ++z)
      for (auto x = r.x0; x < r.x1; ++x) EXPECT_TRUE(cells.insert({x, z}).second);
  }
}

TEST(Clipmap, RingShapesLeaveExactlyTheInnerWindow) {
  const int n = kClipmapQuads;
  EXPECT_EQ(ringQuads(-1).size(), static_cast<std::size_t>(n * n));
  for (int v = 0; v < 9; ++v) {
    auto quads = ringQuads(v);
    EXPECT_EQ(quads.size(), static_cast<std::size_t>(n * n - n * n / 4));
    const int hx = n / 4 - 1 + v % 3, hz = n / 4 - 1 + v / 3;
    for (const auto& q : quads) EXPECT_FALSE(q.x >= hx && q.x < hx + n / 2 && q.y >= hz && q.y < hz + n / 2);
  }
}

TEST(Clipmap, LevelsMeetWithoutCracksAnywhere) {
  // For cameras near and far, the outer border of every level (but the last) is fully morphed onto
  // even grid points whose heights equal the next level's unmorphed vertices, bit for bit.
  Terrain t(1337);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> jitter(-3.0, 3.0);
  for (double base : {0.0, 100000.0, -1e6 + 5000.0}) {
    const double ex = base + jitter(rng), ez = 22.0 + jitter(rng);
    Clipmap c;
  c.setLevels(kClipmapLevels);
    c.setLevels(kClipmapLevels);  // every level a land draws (the hills draw the first kHillsLevels)
    std::vector<SampleRect> dirty;
    c.update(ex, ez, dirty);
    for (int l = 0; l + 1 < c.levels(); ++l) {
      const glm::i64vec2 o = c.origin(l);
      for (int k = 0; k <= kClipmapQuads; k += 3)
        for (int side = 0; side < 4; ++side) {
          const std::int64_t i = side == 0 ? o.x + k : side == 1 ? o.x + k : side == 2 ? o.x : o.x + kClipmapQuads;
          const std::int64_t j = side == 0 ? o.y : side == 1 ? o.y + kClipmapQuads : side == 2 ? o.y + k : o.y + k;
          glm::dvec2 xz;
          const float h = morphedVertexHeight(t, l, i, j, ex, ez, &xz);
          // On the coarser grid...
          const double s1 = levelSpacing(l + 1);
          ASSERT_DOUBLE_EQ(std::fmod(std::abs(xz.x), s1), 0.0) << "level " << l;
          ASSERT_DOUBLE_EQ(std::fmod(std::abs(xz.y), s1), 0.0) << "level " << l;
          // ... where the coarser level is not morphing, with the same height.
          const auto ci = static_cast<std::int64_t>(std::llround(xz.x / s1)), cj = static_cast<std::int64_t>(std::llround(xz.y / s1));
          glm::dvec2 cxz;
          const float hc = morphedVertexHeight(t, l + 1, ci, cj, ex, ez, &cxz);
          ASSERT_EQ(cxz, xz);
          ASSERT_EQ(h, hc) << "level " << l << " at " << xz.x << ", " << xz.y;
        }
    }
  }
}

TEST(Clipmap, HeightIsContinuousAcrossLevels) {
  // Walking outwards along a line, the height each level draws (with its morph) never jumps at a
  // level boundary more than the slope allows over the step.
  Terrain t(1337);
  Clipmap c;
  c.setLevels(kClipmapLevels);
  std::vector<SampleRect> dirty;
  const double ex = 100003.3, ez = -20.7;
  c.update(ex, ez, dirty);
  float prev = 0;
  bool first = true;
  for (double d = 0.0; d < 4000.0; d += 0.25) {
    const double x = ex + d, z = ez + 0.37 * d;
    // The finest level whose window holds the point.
    int l = 0;
    while (l + 1 < c.levels()) {
      const double s = levelSpacing(l);
      const glm::i64vec2 o = c.origin(l);
      if (x / s >= o.x && x / s < o.x + kClipmapQuads && z / s >= o.y && z / s < o.y + kClipmapQuads) break;
      ++l;
    }
    const float cheb = static_cast<float>(std::max(std::abs(x - ex), std::abs(z - ez)));
    const float a = l + 1 < c.levels() ? morphFactor(cheb, static_cast<float>(levelSpacing(l))) : 0.0f;
    const float h = (1.0f - a) * levelHeight(t, l, x, z) + a * (l + 1 < c.levels() ? levelHeight(t, l + 1, x, z) : 0.0f);
    if (!first) ASSERT_LT(std::abs(h - prev), 0.25f + 0.02f * static_cast<float>(levelSpacing(l))) << "at " << d << " m";
    prev = h;
    first = false;
  }
}

TEST(Clipmap, TheHillsKeepEightLevelsALandElevenToThirtyKilometres) {
  Clipmap c;
  EXPECT_EQ(c.levels(), kHillsLevels);
  EXPECT_DOUBLE_EQ(c.horizon(), 64.0 * kClipmapQuads / 2);  // 3,840 m
  std::vector<SampleRect> dirty;
  c.update(10.0, 20.0, dirty);
  std::set<int> levels;
  for (const SampleRect& r : dirty) levels.insert(r.level);
  EXPECT_EQ(static_cast<int>(levels.size()), kHillsLevels);
  // More levels: every one filled at the next update, the outermost reaching 30.7 km.
  c.setLevels(kClipmapLevels);
  EXPECT_FALSE(c.valid());
  EXPECT_DOUBLE_EQ(c.horizon(), 512.0 * kClipmapQuads / 2);
  dirty.clear();
  c.update(10.0, 20.0, dirty);
  const std::int64_t side = kClipmapQuads + 1 + 2 * kClipmapMargin;
  for (int l = 0; l < kClipmapLevels; ++l) EXPECT_EQ(covered(dirty, l), side * side) << "level " << l;
  c.setLevels(99);
  EXPECT_EQ(c.levels(), kClipmapLevels);
}

TEST(Meadow, TilesAroundTheWalkerWithExactHeightRanges) {
  Terrain t(1337);
  Meadow m;
  const glm::dvec3 origin = renderOrigin(100007.0, 3.0);
  const auto& tiles = m.around(t, 100007.0, 3.0, 90.0, origin, -1);
  EXPECT_GT(tiles.size(), 200u);
  EXPECT_LT(tiles.size(), 400u);
  for (const auto& tile : tiles) {
    // Boxes in render space: small numbers.
    EXPECT_LT(std::abs(tile.box.lo.x), 500.0f);
    // The range holds the drawn surface at random points of the tile.
    for (int k = 0; k < 5; ++k) {
      const double x = tile.key.x * 10.0 + 1.7 * k + 0.3, z = tile.key.z * 10.0 + 9.6 - 1.9 * k;
      const float h = t.heightAt(x, z);
      EXPECT_GE(h, tile.box.lo.y);
      EXPECT_LE(h, tile.box.hi.y);
    }
  }
  // The cache stays bounded however far one walks.
  for (int i = 0; i < 200; ++i) m.around(t, 100007.0 + i * 50.0, 3.0, 90.0, origin, -1);
  // A frame samples at most its budget of new tiles; the rest get the global bound.
  Meadow fresh;
  const auto& first = fresh.around(t, -5000.0, 0.0, 90.0, renderOrigin(-5000.0, 0.0));
  EXPECT_EQ(fresh.cached(), static_cast<std::size_t>(Meadow::kTilesPerFrame));
  int loose = 0;
  for (const auto& tile : first) loose += tile.box.lo.y == t.minHeight();
  EXPECT_EQ(loose, static_cast<int>(first.size()) - Meadow::kTilesPerFrame);
  EXPECT_LE(m.cached(), Meadow::kMaxCached);
}
