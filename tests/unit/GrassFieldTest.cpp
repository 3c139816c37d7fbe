// Blade placement: every root on the terrain surface, inside its tile, all blades accounted for,
// evenly spread, deterministic.
#include "scene/GrassField.h"

#include "scene/GrassLod.h"
#include "scene/Settings.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

using namespace scene;

TEST(GrassField, CountsAddUp) {
  for (std::int64_t n : {0ll, 1ll, 99ll, 100ll, 250001ll}) {
    GrassLayout layout(n, 100.0f, 1);
    std::int64_t total = 0;
    for (int t = 0; t < layout.tileCount(); ++t) total += layout.bladesInTile(t);
    EXPECT_EQ(total, n);
  }
}

TEST(GrassField, RootsStandOnTheSurfaceInsideTheirTile) {
  Terrain terrain(1337, 100.0f, 200);
  GrassLayout layout(20000, 100.0f, 1337);
  for (int t = 0; t < layout.tileCount(); t += 7) {
    glm::vec2 o = layout.tileOrigin(t);
    for (std::uint32_t k = 0; k < 50; ++k) {
      BladeInstance b = bladeAt(layout, terrain, t, k);
      EXPECT_GE(b.root.x, o.x);
      EXPECT_LT(b.root.x, o.x + layout.tileSize);
      EXPECT_GE(b.root.z, o.y);
      EXPECT_LT(b.root.z, o.y + layout.tileSize);
      EXPECT_FLOAT_EQ(b.root.y, terrain.heightAt(b.root.x, b.root.z));
      EXPECT_GE(b.rotation, 0.0f);
      EXPECT_LT(b.rotation, 6.2832f);
      EXPECT_GE(b.height, 0.6f);
      EXPECT_LE(b.height, 1.4f);
    }
  }
}

TEST(GrassField, GenerationIsDeterministic) {
  Terrain terrain(3, 100.0f, 200);
  auto a = generateBlades(GrassLayout(5000, 100.0f, 3), terrain);
  auto b = generateBlades(GrassLayout(5000, 100.0f, 3), terrain);
  ASSERT_EQ(a.size(), 5000u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].root, b[i].root);
    EXPECT_EQ(a[i].rotation, b[i].rotation);
  }
}

TEST(GrassField, BladesAreEvenlySpread) {
  // 100 000 blades over 100 m x 100 m: every 2 m x 2 m cell expects 40; a low-discrepancy layout
  // keeps every cell within a few blades of that (uniform random would leave cells with ~20).
  Terrain terrain(1, 100.0f, 200);
  auto blades = generateBlades(GrassLayout(100000, 100.0f, 1), terrain);
  std::vector<int> cells(50 * 50, 0);
  for (const auto& b : blades) {
    int i = std::min(49, static_cast<int>((b.root.x + 50.0f) / 2.0f));
    int j = std::min(49, static_cast<int>((b.root.z + 50.0f) / 2.0f));
    cells[j * 50 + i]++;
  }
  auto [lo, hi] = std::minmax_element(cells.begin(), cells.end());
  EXPECT_GE(*lo, 30);
  EXPECT_LE(*hi, 50);
}

TEST(GrassField, PrefixesCoverTheSubCell) {
  // The first 64 points of a sub-cell's sequence already reach all four of its quadrants.
  for (std::uint32_t tile = 0; tile < 20; ++tile) {
    int quadrants[4] = {0, 0, 0, 0};
    for (std::uint32_t j = 0; j < 64; ++j) {
      glm::vec2 p = r2Point(tile, tile % 16, j, 9);
      quadrants[(p.x >= 0.5f) + 2 * (p.y >= 0.5f)]++;
    }
    for (int q : quadrants) EXPECT_GE(q, 10);
  }
}

TEST(GrassField, SubCellCountsAddUp) {
  for (std::int64_t n : {0ll, 5ll, 16ll, 17ll, 10001ll}) {
    std::int64_t total = 0;
    for (int c = 0; c < kSubCells; ++c) total += bladesInSubCell(n, c);
    EXPECT_EQ(total, n);
  }
}

TEST(GrassField, NearTilesArePlannedBySubCellAndFarTilesWhole) {
  Terrain terrain(1, 100.0f, 200);
  GrassLayout layout(1000000, 100.0f, 1);
  std::vector<Aabb> bounds;
  for (int t = 0; t < layout.tileCount(); ++t) bounds.push_back(tileBounds(layout, terrain, t));
  glm::mat4 everything = glm::ortho(-100.0f, 100.0f, -100.0f, 100.0f, -100.0f, 100.0f);
  const glm::vec3 eye(0, terrain.heightAt(0, 0) + 1.65f, 0);
  auto plan = planTiles(layout, bounds, Frustum(everything), eye, 1e30f, -1);
  std::int64_t near = 0, far = 0, drawn = 0;
  for (const auto& d : plan) {
    (d.subCell >= 0 ? near : far)++;
    drawn += d.count;
    EXPECT_GE(d.lod, 0);
    EXPECT_LT(d.lod, kLodCount);
  }
  EXPECT_GT(near, 16);
  EXPECT_GT(far, 0);
  // Thinning: far fewer blades than the field holds, but more than the full-density disc.
  EXPECT_LT(drawn, 1000000 / 3);
  EXPECT_GT(drawn, static_cast<std::int64_t>(100 * 3.14159 * kFullDensityDistance * kFullDensityDistance));
}

TEST(GrassField, CheckedBytesRejectsNegativeOverflowAndOverBudget) {
  std::uint64_t bytes = 0;
  EXPECT_TRUE(checkedBytes(1000, 20, kMaxReferenceBytes, bytes));
  EXPECT_EQ(bytes, 20000u);
  EXPECT_FALSE(checkedBytes(-1, 20, kMaxReferenceBytes, bytes));
  // 2^62 blades of 20 bytes overflow 64 bits; the product must not wrap into a small "valid" size.
  EXPECT_FALSE(checkedBytes(std::int64_t{1} << 62, 20, ~std::uint64_t{0}, bytes));
  EXPECT_FALSE(checkedBytes(kMaxBlades, 20, kMaxReferenceBytes, bytes));  // 320 MiB > 256 MiB
  EXPECT_TRUE(checkedBytes(static_cast<std::int64_t>(kMaxReferenceBytes / 20), 20, kMaxReferenceBytes, bytes));
}

TEST(GrassField, TileChunksConcatenateToTheWholeField) {
  Terrain terrain(7, 100.0f, 200);
  GrassLayout layout(30000, 100.0f, 7);
  auto whole = generateBlades(layout, terrain);
  std::vector<BladeInstance> chunks;
  for (int t = 0; t < layout.tileCount(); t += 16) appendTileBlades(layout, terrain, t, t + 16, chunks);
  ASSERT_EQ(chunks.size(), whole.size());
  EXPECT_EQ(whole.size(), 30000u);
  for (std::size_t i = 0; i < whole.size(); i += 997) EXPECT_EQ(chunks[i].root, whole[i].root);
}
