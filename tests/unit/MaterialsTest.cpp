// Generated materials: the ground maps tile seamlessly and hold plausible values; the blade darkens
// towards the root and tapers at the tip.
#include "scene/Materials.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

using namespace scene;

TEST(Materials, GroundMapsTileSeamlessly) {
  GroundMaterial m = makeGroundMaterial(64);
  // Opposite edges differ no more than neighbouring columns inside the image do.
  double edge = 0, inner = 0;
  for (int y = 0; y < 64; ++y) {
    edge += std::abs(m.albedo.at(0, y)[1] - m.albedo.at(63, y)[1]);
    inner += std::abs(m.albedo.at(31, y)[1] - m.albedo.at(32, y)[1]);
  }
  EXPECT_LT(edge, inner * 2.5 + 64);
}

TEST(Materials, GroundNormalsPointOutOfTheSurface) {
  GroundMaterial m = makeGroundMaterial(32);
  for (int y = 0; y < 32; y += 3)
    for (int x = 0; x < 32; x += 3) {
      const std::uint8_t* n = m.normal.at(x, y);
      EXPECT_GT(n[2], 128 + 25);  // z component clearly positive (tilt under ~80 degrees)
      EXPECT_GE(m.occlusion.at(x, y)[0], 255 * 0.3 - 1);
    }
}

TEST(Materials, BladeDarkensAtTheRootAndTapersAtTheTip) {
  GrassMaterial g = makeGrassMaterial(16, 64);
  EXPECT_LT(g.material.at(8, 0)[1], g.material.at(8, 63)[1]);  // AO: occluded root
  EXPECT_LT(g.albedo.at(8, 0)[1], g.albedo.at(8, 40)[1]);      // darker green at the root
  EXPECT_EQ(g.albedo.at(8, 10)[3], 255);
  EXPECT_LT(g.albedo.at(0, 63)[3], 128);                       // tip edge cut away
}
