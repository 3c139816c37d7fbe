// Terrain heights: deterministic per seed, different across seeds, continuous, and the drawn surface
// (heightAt) matches the noise at the grid vertices.
#include "scene/Terrain.h"

#include <gtest/gtest.h>

#include <cmath>

using scene::Terrain;

TEST(Terrain, SameSeedSameHills) {
  Terrain a(7, 100.0f, 200), b(7, 100.0f, 200);
  for (float x = -50; x <= 50; x += 3.7f)
    for (float z = -50; z <= 50; z += 4.1f) EXPECT_EQ(a.heightAt(x, z), b.heightAt(x, z));
}

TEST(Terrain, DifferentSeedsDifferentHills) {
  Terrain a(1, 100.0f, 200), b(2, 100.0f, 200);
  double diff = 0;
  for (float x = -50; x <= 50; x += 5) diff += std::abs(a.heightAt(x, 3) - b.heightAt(x, 3));
  EXPECT_GT(diff / 21.0, 0.5);  // metres on average
}

TEST(Terrain, HasRollingHills) {
  Terrain t(1337, 100.0f, 200);
  EXPECT_GT(t.maxHeight() - t.minHeight(), 3.0f);
  EXPECT_LT(t.maxHeight() - t.minHeight(), 30.0f);
}

TEST(Terrain, IsContinuous) {
  Terrain t(1337, 100.0f, 200);
  // Over 1 cm the surface never jumps more than a steep slope would allow.
  for (float x = -49.5f; x < 49.5f; x += 0.173f) {
    float h0 = t.heightAt(x, 10.0f), h1 = t.heightAt(x + 0.01f, 10.0f);
    ASSERT_LT(std::abs(h1 - h0), 0.05f) << "at x=" << x;
  }
}

TEST(Terrain, SurfaceMatchesNoiseAtVertices) {
  Terrain t(5, 100.0f, 200);
  for (int i = 0; i <= 200; i += 17)
    for (int j = 0; j <= 200; j += 13) {
      float x = -50 + i * 0.5f, z = -50 + j * 0.5f;
      EXPECT_NEAR(t.heightAt(x, z), t.noiseHeight(x, z), 1e-4f);
    }
}

TEST(Terrain, NormalsPointUpAndFollowTheSlope) {
  Terrain t(1337, 100.0f, 200);
  // Points inside triangles (off the 0.5 m grid lines), small steps that stay in the same triangle.
  for (float x = -40.13f; x <= 40; x += 9) {
    const float z = 0.29f;
    glm::vec3 n = t.normalAt(x, z);
    EXPECT_GT(n.y, 0.3f);
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
    // Moving along the normal's horizontal part lowers the ground.
    glm::vec2 downhill = glm::vec2(n.x, n.z);  // the normal leans downhill
    if (glm::length(downhill) > 0.05f) {
      glm::vec2 d = glm::normalize(downhill) * 0.01f;
      EXPECT_LT(t.heightAt(x + d.x, z + d.y), t.heightAt(x, z));
    }
  }
}
