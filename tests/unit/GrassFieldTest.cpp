// Blade placement: every root on the terrain surface, inside its tile, the density as asked,
// evenly spread, deterministic, keyed by the tile so that the same spot grows the same blades.
#include "scene/GrassField.h"

#include "scene/GrassLod.h"
#include "scene/Meadow.h"
#include "scene/ScreenDensity.h"
#include "scene/Settings.h"
#include "scene/WorldOrigin.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <set>

using namespace scene;

TEST(GrassField, DensityIsTheCountOverTheFieldSquare) {
  for (std::int64_t n : {0ll, 1000ll, 250000ll, 16777216ll}) {
    GrassLayout layout(n, 100.0f, 1);
    std::int64_t total = 0;
    for (int t = 0; t < layout.fieldTileCount(); ++t) total += layout.bladesInTile(layout.fieldTile(t));
    // Each tile rounds its share by its own hash: the field's total is the count within a few per tile.
    EXPECT_NEAR(static_cast<double>(total), static_cast<double>(n), 1.0 * layout.fieldTileCount()) << n;
    EXPECT_EQ(total, layout.fieldBlades());
  }
  // The same density anywhere: a 20 m field of 100 blades is 0.25 blades per square metre = 25 a tile.
  GrassLayout small(100, 20.0f, 3);
  for (int x = -500; x < 500; x += 97) {
    const std::int64_t b = small.bladesInTile({x, 7 - x});
    EXPECT_TRUE(b == 25) << b;
  }
}

TEST(GrassField, RootsStandOnTheSurfaceInsideTheirTile) {
  Terrain terrain(1337);
  GrassLayout layout(20000, 100.0f, 1337);
  for (TileKey key : {TileKey{0, 0}, TileKey{-3, 4}, TileKey{10000, -7}}) {
    const glm::dvec2 o = GrassLayout::tileOrigin(key);
    for (std::uint32_t k = 0; k < 50; ++k) {
      BladeInstance b = bladeAt(layout, terrain, key, k);
      EXPECT_GE(b.root.x, o.x);
      EXPECT_LT(b.root.x, o.x + kTileSize);
      EXPECT_GE(b.root.z, o.y);
      EXPECT_LT(b.root.z, o.y + kTileSize);
      EXPECT_FLOAT_EQ(b.root.y, terrain.heightAt(b.root.x, b.root.z));
      EXPECT_GE(b.rotation, 0.0f);
      EXPECT_LT(b.rotation, 6.2832f);
      EXPECT_GE(b.height, 0.6f);
      EXPECT_LE(b.height, 1.4f);
    }
  }
}

TEST(GrassField, GenerationIsDeterministic) {
  Terrain terrain(3);
  auto a = generateBlades(GrassLayout(5000, 100.0f, 3), terrain);
  auto b = generateBlades(GrassLayout(5000, 100.0f, 3), terrain);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_NEAR(static_cast<double>(a.size()), 5000.0, 100.0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].root, b[i].root);
    EXPECT_EQ(a[i].rotation, b[i].rotation);
  }
}

TEST(GrassField, TileKeysAreStableUnderRecentring) {
  // A tile's blades depend on its key only: what the shader adds to the tile's corner is the same
  // whatever the render origin, and the corner relative to any origin is exact.
  const std::uint32_t seed = 1337;
  for (TileKey key : {TileKey{0, 0}, TileKey{10000, 3}, TileKey{-99999, 99999}}) {
    const std::uint32_t th = tileHash(key, seed);
    for (double ox : {0.0, 320.0, 99840.0, -999680.0}) {
      const glm::dvec3 origin = renderOrigin(ox, 0.0);
      const glm::vec2 corner = glm::vec2(GrassLayout::tileOrigin(key) - glm::dvec2(origin.x, origin.z));
      EXPECT_EQ(static_cast<double>(corner.x), key.x * 10.0 - origin.x);
      EXPECT_EQ(static_cast<double>(corner.y), key.z * 10.0 - origin.z);
    }
    EXPECT_EQ(tileHash(key, seed), th);
    EXPECT_EQ(bladeOffset(th, 12345, seed), bladeOffset(tileHash(key, seed), 12345, seed));
  }
  EXPECT_EQ(tileAt(-0.01, 9.99).x, -1);
  EXPECT_EQ(tileAt(-0.01, 9.99).z, 0);
}

TEST(GrassField, TileHashesDoNotRepeat) {
  // Over a 2 km x 2 km block around 100 km out and one around the origin, every tile has its own hash.
  std::set<std::uint32_t> seen;
  int tiles = 0;
  for (int base : {0, 10000})
    for (int z = base - 100; z < base + 100; ++z)
      for (int x = base - 100; x < base + 100; ++x) {
        seen.insert(tileHash({x, z}, 1337));
        ++tiles;
      }
  EXPECT_GT(static_cast<double>(seen.size()), tiles * 0.999);
}

TEST(GrassField, BladesAreEvenlySpread) {
  // 100 000 blades over 100 m x 100 m: every 2 m x 2 m cell expects 40; a low-discrepancy layout
  // keeps every cell within a few blades of that (uniform random would leave cells with ~20).
  Terrain terrain(1);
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
      glm::vec2 p = r2Point(tileHash({static_cast<int>(tile), 0}, 9), tile % 16, j, 9);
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
  Terrain terrain(1);
  GrassLayout layout(1000000, 100.0f, 1);
  Meadow meadow;
  const glm::dvec3 origin(0.0);
  const auto& tiles = meadow.around(terrain, 0.0, 0.0, kGrassDistance, origin);
  glm::mat4 everything = glm::ortho(-200.0f, 200.0f, -200.0f, 200.0f, -200.0f, 200.0f);
  const glm::vec3 eye(0, terrain.heightAt(0, 0) + 1.65f, 0);
  auto plan = planTiles(layout, tiles, origin, Frustum(everything), eye, kGrassDistance, -1, ScreenDensity{});
  std::int64_t near = 0, far = 0, drawn = 0;
  for (const auto& d : plan) {
    (d.subCell >= 0 ? near : far)++;
    drawn += d.count;
    EXPECT_GE(d.lod, 0);
    EXPECT_LT(d.lod, kLodCount);
    EXPECT_EQ(d.tileBlades, layout.bladesInTile(d.key));
  }
  EXPECT_GT(near, 16);
  EXPECT_GT(far, 0);
  // Thinning: far fewer blades than the reach holds, but more than the full-density disc.
  const double inReach = layout.density() * 3.14159 * kGrassDistance * kGrassDistance;
  EXPECT_LT(drawn, inReach / 5);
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
  Terrain terrain(7);
  GrassLayout layout(30000, 100.0f, 7);
  auto whole = generateBlades(layout, terrain);
  std::vector<BladeInstance> chunks;
  for (int t = 0; t < layout.fieldTileCount(); t += 16) appendTileBlades(layout, terrain, t, t + 16, chunks);
  ASSERT_EQ(chunks.size(), whole.size());
  EXPECT_EQ(static_cast<std::int64_t>(whole.size()), layout.fieldBlades());
  for (std::size_t i = 0; i < whole.size(); i += 997) EXPECT_EQ(chunks[i].root, whole[i].root);
}
