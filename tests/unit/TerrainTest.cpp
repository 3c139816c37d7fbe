// Terrain heights: deterministic per seed, different across seeds, continuous, defined everywhere
// (also 1,000 km out), the drawn surface (heightAt) matches the noise at the grid points, and the
// reference field's grid samples the same surface.
#include "scene/Terrain.h"

#include <gtest/gtest.h>

#include <cmath>

using scene::HeightGrid;
using scene::Terrain;

TEST(Terrain, SameSeedSameHills) {
  Terrain a(7), b(7);
  for (double x = -50; x <= 50; x += 3.7)
    for (double z = -50; z <= 50; z += 4.1) EXPECT_EQ(a.heightAt(x, z), b.heightAt(x, z));
}

TEST(Terrain, DifferentSeedsDifferentHills) {
  Terrain a(1), b(2);
  double diff = 0;
  for (double x = -50; x <= 50; x += 5) diff += std::abs(a.heightAt(x, 3) - b.heightAt(x, 3));
  EXPECT_GT(diff / 21.0, 0.5);  // metres on average
}

TEST(Terrain, HasRollingHillsWithinTheBound) {
  Terrain t(1337);
  float lo = 1e9f, hi = -1e9f;
  for (double x = -3000; x <= 3000; x += 7.3)
    for (double z = -3000; z <= 3000; z += 61.0) {
      float h = t.heightAt(x, z);
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
  EXPECT_GT(hi - lo, 6.0f);
  EXPECT_GE(lo, t.minHeight());
  EXPECT_LE(hi, t.maxHeight());
}

TEST(Terrain, IsContinuousNearAndFar) {
  Terrain t(1337);
  // Over 1 cm the surface never jumps more than a steep slope would allow, here and 1,000 km out.
  for (double base : {0.0, 100000.0, -999000.0})
    for (double x = base - 49.5; x < base + 49.5; x += 0.173) {
      float h0 = t.heightAt(x, 10.0), h1 = t.heightAt(x + 0.01, 10.0);
      ASSERT_LT(std::abs(h1 - h0), 0.05f) << "at x=" << x;
    }
}

TEST(Terrain, FarFromTheOriginTheHillsKeepTheirShape) {
  // Double precision: the same relief (range, roughness) at 100 km and 1,000 km as at the start.
  Terrain t(1337);
  auto roughness = [&](double cx) {
    double sum = 0;
    int n = 0;
    for (double x = cx; x < cx + 200; x += 0.5) {
      sum += std::abs(t.heightAt(x + 0.5, 3.0) - t.heightAt(x, 3.0));
      ++n;
    }
    return sum / n;
  };
  const double here = roughness(0), far = roughness(100000), farther = roughness(999000);
  EXPECT_NEAR(far / here, 1.0, 0.5);
  EXPECT_NEAR(farther / here, 1.0, 0.5);
  // And the samples at grid points are exactly the noise (no float quantisation of positions).
  for (std::int64_t i : {std::int64_t{1999998}, std::int64_t{-1999999}})
    EXPECT_FLOAT_EQ(t.heightAt(static_cast<double>(i) * scene::kGridSpacing, 0.5), t.gridHeight(i, 1));
}

TEST(Terrain, SurfaceMatchesNoiseAtGridPoints) {
  Terrain t(5);
  for (int i = -100; i <= 100; i += 17)
    for (int j = -100; j <= 100; j += 13) {
      double x = i * 0.5, z = j * 0.5;
      EXPECT_NEAR(t.heightAt(x, z), t.noiseHeight(x, z), 1e-4f);
      EXPECT_EQ(t.heightAt(x, z), t.gridHeight(i, j));
    }
}

TEST(Terrain, NormalsPointUpAndFollowTheSlope) {
  Terrain t(1337);
  // Points inside triangles (off the 0.5 m grid lines), small steps that stay in the same triangle.
  for (double x = -40.13; x <= 40; x += 9) {
    const double z = 0.29;
    glm::vec3 n = t.normalAt(x, z);
    EXPECT_GT(n.y, 0.3f);
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
    glm::vec2 downhill = glm::vec2(n.x, n.z);  // the normal leans downhill
    if (glm::length(downhill) > 0.05f) {
      glm::vec2 d = glm::normalize(downhill) * 0.01f;
      EXPECT_LT(t.heightAt(x + d.x, z + d.y), t.heightAt(x, z));
    }
  }
}

TEST(HeightGrid, SamplesTheTerrainsGrid) {
  Terrain t(9);
  HeightGrid g(t, -50.0, 100.0);
  EXPECT_EQ(g.cells(), 200);
  EXPECT_FLOAT_EQ(g.lo(), -50.0f);
  for (int i = 0; i <= 200; i += 23)
    for (int j = 0; j <= 200; j += 19) EXPECT_EQ(g.height(i, j), t.gridHeight(i - 100, j - 100));
  EXPECT_LT(g.minHeight(), g.maxHeight());
}
