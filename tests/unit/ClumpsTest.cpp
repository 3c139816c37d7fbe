// The meadow's variation maps: deterministic per seed, tiling, clumps of the size asked for, and
// patches smooth at the scale of metres but spanning dry to lush.
#include "scene/Clumps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <vector>

using namespace scene;

namespace {
const std::uint8_t* clumpTexel(const MeadowMaps& m, int x, int y) {
  x = ((x % kClumpMapTexels) + kClumpMapTexels) % kClumpMapTexels;
  y = ((y % kClumpMapTexels) + kClumpMapTexels) % kClumpMapTexels;
  return &m.clumps[(static_cast<std::size_t>(y) * kClumpMapTexels + x) * 4];
}
float patch(const MeadowMaps& m, int x, int y, int channel) {
  x = ((x % kPatchMapTexels) + kPatchMapTexels) % kPatchMapTexels;
  y = ((y % kPatchMapTexels) + kPatchMapTexels) % kPatchMapTexels;
  return m.patches[(static_cast<std::size_t>(y) * kPatchMapTexels + x) * 4 + channel] / 255.0f;
}
}  // namespace

TEST(Clumps, SameSeedSameMapsOtherSeedOtherMaps) {
  const MeadowMaps a = makeMeadowMaps(7), b = makeMeadowMaps(7), c = makeMeadowMaps(8);
  EXPECT_EQ(a.clumps, b.clumps);
  EXPECT_EQ(a.patches, b.patches);
  EXPECT_NE(a.clumps, c.clumps);
  EXPECT_NE(a.patches, c.patches);
  EXPECT_EQ(a.clumps.size(), static_cast<std::size_t>(kClumpMapTexels) * kClumpMapTexels * 4);
  EXPECT_EQ(a.patches.size(), static_cast<std::size_t>(kPatchMapTexels) * kPatchMapTexels * 4);
}

TEST(Clumps, EachTexelPointsAtItsNearestClumpCentre) {
  const std::uint32_t seed = 1337;
  const MeadowMaps m = makeMeadowMaps(seed);
  const float texel = kClumpMapMetres / kClumpMapTexels;
  const float step = kClumpOffsetRange / 255.0f;  // one offset byte
  int checked = 0;
  for (int y = 0; y < kClumpMapTexels; y += 7)
    for (int x = 0; x < kClumpMapTexels; x += 5) {
      const float wx = (x + 0.5f) * texel, wz = (y + 0.5f) * texel;
      float cx, cz;
      std::uint32_t h;
      nearestClump(wx, wz, seed, cx, cz, h);
      const std::uint8_t* p = clumpTexel(m, x, y);
      const float ox = (p[0] / 255.0f - 0.5f) * kClumpOffsetRange, oz = (p[1] / 255.0f - 0.5f) * kClumpOffsetRange;
      // Offsets beyond the byte's range are clamped; every centre lies well within it.
      ASSERT_LT(std::abs(cx - wx), 0.5f * kClumpOffsetRange);
      ASSERT_LT(std::abs(cz - wz), 0.5f * kClumpOffsetRange);
      EXPECT_NEAR(wx + ox, cx, step) << x << "," << y;
      EXPECT_NEAR(wz + oz, cz, step) << x << "," << y;
      EXPECT_EQ(p[2], h >> 24);
      EXPECT_EQ(p[3], (h >> 16) & 0xFF);
      ++checked;
    }
  EXPECT_GT(checked, 7000);
}

TEST(Clumps, TheClumpPatternTilesTheWorld) {
  const std::uint32_t seed = 99;
  for (float x : {0.3f, 17.8f, 63.1f, 127.9f})
    for (float z : {0.1f, 40.4f, 99.9f}) {
      float cx0, cz0, cx1, cz1;
      std::uint32_t h0, h1;
      nearestClump(x, z, seed, cx0, cz0, h0);
      nearestClump(x + kClumpMapMetres, z - 3 * kClumpMapMetres, seed, cx1, cz1, h1);
      EXPECT_EQ(h0, h1);
      EXPECT_NEAR(cx1 - cx0, kClumpMapMetres, 1e-3f);
      EXPECT_NEAR(cz1 - cz0, -3 * kClumpMapMetres, 1e-3f);
    }
}

TEST(Clumps, CellsAreHalfToOneAndAHalfMetresAcross) {
  const MeadowMaps m = makeMeadowMaps(5);
  // Label each texel by its clump centre (absolute, in texels); count texels per clump.
  std::map<std::pair<int, int>, int> area;
  const float texel = kClumpMapMetres / kClumpMapTexels;
  for (int y = 0; y < kClumpMapTexels; ++y)
    for (int x = 0; x < kClumpMapTexels; ++x) {
      const std::uint8_t* p = clumpTexel(m, x, y);
      const float cx = (x + 0.5f) * texel + (p[0] / 255.0f - 0.5f) * kClumpOffsetRange;
      const float cz = (y + 0.5f) * texel + (p[1] / 255.0f - 0.5f) * kClumpOffsetRange;
      ++area[{static_cast<int>(std::lround(cx * 10)), static_cast<int>(std::lround(cz * 10))}];
    }
  std::vector<float> diameters;
  for (const auto& [centre, texels] : area) {
    if (texels < 4) continue;  // a centre quantised onto a neighbouring key: a few stray texels
    diameters.push_back(2.0f * std::sqrt(texels * texel * texel / 3.14159265f));
  }
  std::sort(diameters.begin(), diameters.end());
  ASSERT_GT(diameters.size(), 10000u);
  const float median = diameters[diameters.size() / 2];
  const float p10 = diameters[diameters.size() / 10], p90 = diameters[diameters.size() * 9 / 10];
  EXPECT_GT(p10, 0.5f);
  EXPECT_LT(p90, 1.5f);
  EXPECT_NEAR(median, 1.1f, 0.2f);
}

TEST(Clumps, PatchesAreSmoothButSpanDryToLush) {
  const MeadowMaps m = makeMeadowMaps(2024);
  for (int c = 0; c < 2; ++c) {
    float lo = 1, hi = 0, maxStep = 0;
    for (int y = 0; y < kPatchMapTexels; ++y)
      for (int x = 0; x < kPatchMapTexels; ++x) {
        const float v = patch(m, x, y, c);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
        // Neighbours across the map's wrap too: it tiles without a seam.
        maxStep = std::max({maxStep, std::abs(patch(m, x + 1, y, c) - v), std::abs(patch(m, x, y + 1, c) - v)});
      }
    EXPECT_LT(lo, 0.25f) << c;
    EXPECT_GT(hi, 0.75f) << c;
    // A texel is 3 m; the dry lattice is 12 m, the lush 32 m: no step of more than a third of the range.
    EXPECT_LT(maxStep, c == 0 ? 0.35f : 0.15f) << c;
  }
}
