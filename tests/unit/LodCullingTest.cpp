// Level of detail and culling: the policy the optimized grass path follows, tested without GL.
#include "scene/Culling.h"
#include "scene/GrassField.h"
#include "scene/GrassLod.h"
#include "scene/ScreenDensity.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

using namespace scene;

TEST(GrassLod, LevelsByDistance) {
  EXPECT_EQ(lodForDistance(0.0f), 0);
  EXPECT_EQ(lodForDistance(kLodDistance[0] - 0.1f), 0);
  EXPECT_EQ(lodForDistance(kLodDistance[0]), 1);
  EXPECT_EQ(lodForDistance(kLodDistance[1] - 0.1f), 1);
  EXPECT_EQ(lodForDistance(kLodDistance[1]), 2);
  EXPECT_EQ(lodForDistance(200.0f), 2);
}

TEST(GrassLod, DensityFallsWithTheSquareOfDistanceAndIsContinuous) {
  EXPECT_FLOAT_EQ(densityAt(5.0f), 1.0f);
  EXPECT_FLOAT_EQ(densityAt(kFullDensityDistance), 1.0f);
  EXPECT_NEAR(densityAt(2 * kFullDensityDistance), 0.25f, 1e-6f);
  EXPECT_FLOAT_EQ(densityAt(1e6f), kMinDensity);
  for (float d = 0.5f; d < 300.0f; d += 0.5f) ASSERT_LE(densityAt(d + 0.5f), densityAt(d)) << d;
  EXPECT_NEAR(densityAt(kFullDensityDistance + 1e-3f), 1.0f, 1e-3f);
}

TEST(GrassLod, BladesToDrawNeverExceedsTheTile) {
  const ScreenDensity uncapped;
  EXPECT_EQ(bladesToDraw(1000, 0.0f, uncapped), 1000);
  EXPECT_EQ(bladesToDraw(0, 50.0f, uncapped), 0);
  std::int64_t far = bladesToDraw(1000, 48.0f, uncapped);
  EXPECT_GT(far, 1000 * densityAt(48.0f));
  EXPECT_LT(far, 1000 * densityAt(48.0f) * (1.0f + kFadeBand) + 2);
}

TEST(GrassLod, BladeMeshesHaveTheAdvertisedVertexCounts) {
  std::vector<BladeVertex2D> v;
  std::vector<std::uint16_t> i;
  for (int lod = 0; lod < kLodCount; ++lod) {
    makeBlade(kLodSegments[lod], v, i);
    EXPECT_EQ(v.size(), static_cast<std::size_t>(2 * kLodSegments[lod] + 1));
    EXPECT_EQ(i.size(), static_cast<std::size_t>(3 * (2 * kLodSegments[lod] - 1)));
    for (auto idx : i) EXPECT_LT(idx, v.size());
    EXPECT_FLOAT_EQ(v.back().y, 1.0f);
    EXPECT_FLOAT_EQ(v[0].x, -0.5f);
  }
  makeBlade(7, v, i);
  EXPECT_EQ(v.size(), 15u);  // near blades: 15 vertices
  makeBlade(1, v, i);
  EXPECT_EQ(v.size(), 3u);   // far blades: one triangle
}

TEST(Culling, CameraFrustumKeepsBoxesInFrontAndDropsThoseBehind) {
  glm::mat4 view = glm::lookAt(glm::vec3(0, 1, 0), glm::vec3(0, 1, -1), glm::vec3(0, 1, 0));
  glm::mat4 proj = glm::perspective(glm::radians(60.0f), 16.0f / 9.0f, 0.1f, 200.0f);
  Frustum f(proj * view);
  EXPECT_TRUE(f.intersects({{-1, 0, -11}, {1, 2, -9}}));    // ahead
  EXPECT_FALSE(f.intersects({{-1, 0, 9}, {1, 2, 11}}));     // behind
  EXPECT_FALSE(f.intersects({{80, 0, -11}, {82, 2, -9}}));  // far to the right at 10 m
  EXPECT_FALSE(f.intersects({{-1, 0, -300}, {1, 2, -290}}));  // beyond the far plane
  EXPECT_TRUE(f.intersects({{-50, -5, -50}, {50, 5, 50}}));  // around the camera
}

TEST(Culling, OrthographicLightFrustum) {
  glm::mat4 view = glm::lookAt(glm::vec3(0, 50, 0), glm::vec3(0, 0, 0), glm::vec3(0, 0, -1));
  glm::mat4 proj = glm::ortho(-10.0f, 10.0f, -10.0f, 10.0f, 1.0f, 100.0f);
  Frustum f(proj * view);
  EXPECT_TRUE(f.intersects({{-1, 0, -1}, {1, 1, 1}}));
  EXPECT_FALSE(f.intersects({{20, 0, 0}, {22, 1, 2}}));
}

TEST(Culling, DistanceToBox) {
  Aabb b{{0, 0, 0}, {10, 1, 10}};
  EXPECT_FLOAT_EQ(distanceToBox({5, 0.5f, 5}, b), 0.0f);
  EXPECT_FLOAT_EQ(distanceToBox({13, 0.5f, 14}, b), 5.0f);
}

TEST(Culling, EverythingHoldsEveryBox) {
  const scene::Frustum f = scene::Frustum::everything();
  EXPECT_TRUE(f.intersects({glm::vec3(-1e6f), glm::vec3(-1e6f + 1.0f)}));
  EXPECT_TRUE(f.intersects({glm::vec3(5.0f, -3.0f, 1e5f), glm::vec3(6.0f, 9.0f, 1e5f + 1.0f)}));
}

TEST(GrassLod, DrawsSortNearestFirstBySubCellOrTileCentre) {
  std::vector<scene::TileDraw> d(4);
  d[0].origin = {30.0f, 0.0f};                  // tile centre (35, 5): 35.4 m
  d[1].origin = {0.0f, 0.0f}, d[1].subCell = 15;  // sub-cell centre (8.75, 8.75): 12.4 m
  d[2].origin = {0.0f, 0.0f}, d[2].subCell = 0;   // (1.25, 1.25): 1.8 m
  d[3].origin = {-20.0f, 0.0f};                 // (-15, 5): 15.8 m
  for (int i = 0; i < 4; ++i) d[i].count = i;
  scene::sortNearFirst(d, glm::vec3(0.0f, 1.7f, 0.0f));
  EXPECT_EQ(d[0].count, 2);
  EXPECT_EQ(d[1].count, 1);
  EXPECT_EQ(d[2].count, 3);
  EXPECT_EQ(d[3].count, 0);
}
