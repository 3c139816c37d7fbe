// A heightmap laid on the world (scene/Land.h) and the terrain made of it: where the map lies and
// which way it faces (top north, right east), that a ramp reads back exactly between samples, what
// lies past its edge, the detail's bounds, and that the height bounds hold every height drawn.
#include "scene/Land.h"
#include "scene/Terrain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace {

using scene::HeightGridData;
using scene::Land;
using scene::LandEdge;
using scene::LandPlacement;
using scene::Terrain;

// A w x h grid whose height is f(column, row).
template <typename F>
std::shared_ptr<const HeightGridData> grid(int w, int h, F f) {
  auto g = std::make_shared<HeightGridData>();
  g->width = w;
  g->height = h;
  g->minHeight = 1e30f;
  g->maxHeight = -1e30f;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float v = f(x, y);
      g->metres.push_back(v);
      g->minHeight = std::min(g->minHeight, v);
      g->maxHeight = std::max(g->maxHeight, v);
    }
  return g;
}

LandPlacement place(double size, double cx, double cz, LandEdge edge, float detail) {
  LandPlacement p;
  p.size = size;
  p.center = glm::dvec2(cx, cz);
  p.edge = edge;
  p.detail = detail;
  return p;
}

TEST(Land, RampReadsBackExactlyBetweenSamples) {
  // 11 columns over 100 m: 10 m a sample; the height rises 3 m a column towards the east.
  auto g = grid(11, 6, [](int x, int) { return 3.0f * static_cast<float>(x); });
  Terrain t(1, std::make_shared<Land>(g, place(100.0, 20.0, -40.0, LandEdge::Flat, 0.0f)));
  ASSERT_NE(t.land(), nullptr);
  EXPECT_DOUBLE_EQ(t.land()->spacing(), 10.0);
  // Column 0 is the west edge, at x = centre + 50; column c at x = 70 - 10 c.
  for (double x = -29.0; x <= 69.0; x += 3.7) {
    const double column = (70.0 - x) / 10.0;
    EXPECT_NEAR(t.heightAt(x, -40.0), 3.0 * column, 1e-3) << "x " << x;
    EXPECT_NEAR(t.heightAt(x, -61.3), 3.0 * column, 1e-3) << "x " << x;
  }
}

TEST(Land, TopIsNorthAndRightIsEast) {
  // High in the top-right corner of the image only.
  auto g = grid(9, 9, [](int x, int y) { return x >= 6 && y <= 2 ? 100.0f : 0.0f; });
  Terrain t(1, std::make_shared<Land>(g, place(80.0, 0.0, 0.0, LandEdge::Flat, 0.0f)));
  // North is +Z, east is -X (scene/Sky.h): the north-east corner is (-35, 35).
  EXPECT_NEAR(t.heightAt(-35.0, 35.0), 100.0, 1e-3);
  EXPECT_NEAR(t.heightAt(35.0, 35.0), 0.0, 1e-3);    // north-west
  EXPECT_NEAR(t.heightAt(-35.0, -35.0), 0.0, 1e-3);  // south-east
  EXPECT_NEAR(t.heightAt(35.0, -35.0), 0.0, 1e-3);   // south-west
  EXPECT_DOUBLE_EQ(t.land()->minCorner().x, -40.0);
  EXPECT_DOUBLE_EQ(t.land()->maxCorner().y, 40.0);
}

TEST(Land, NonSquareMapsKeepSquareSamples) {
  auto g = grid(21, 11, [](int, int y) { return static_cast<float>(y); });
  const Land land(g, place(200.0, 0.0, 0.0, LandEdge::Flat, 0.0f));
  EXPECT_DOUBLE_EQ(land.spacing(), 10.0);
  EXPECT_DOUBLE_EQ(land.maxCorner().y - land.minCorner().y, 100.0);
}

TEST(Land, FlatEdgeCarriesTheEdgesHeightOn) {
  auto g = grid(5, 5, [](int x, int y) { return static_cast<float>(10 * x + y); });
  Terrain t(7, std::make_shared<Land>(g, place(40.0, 0.0, 0.0, LandEdge::Flat, 0.0f)));
  // Far to the west (+X) of the map's middle row: column 0, row 2.
  EXPECT_NEAR(t.heightAt(500.0, 0.0), 2.0, 1e-3);
  // Far to the north-east: column 4, row 0.
  EXPECT_NEAR(t.heightAt(-900.0, 900.0), 40.0, 1e-3);
  EXPECT_FLOAT_EQ(t.minHeight(), t.land()->minHeight());
  EXPECT_FLOAT_EQ(t.maxHeight(), t.land()->maxHeight());
}

TEST(Land, HillsComeInPastTheEdgeOverTheMargin) {
  auto g = grid(5, 5, [](int, int) { return 50.0f; });
  Terrain t(7, std::make_shared<Land>(g, place(40.0, 0.0, 0.0, LandEdge::Hills, 0.0f)));
  const Land& land = *t.land();
  // At the edge: the map alone; beyond the margin: the map's edge plus the hills in full.
  EXPECT_DOUBLE_EQ(land.hillsWeight(20.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(land.hillsWeight(20.0 + land.edgeMargin() + 1.0, 0.0), 1.0);
  const double x = 20.0 + land.edgeMargin() + 37.25, z = 11.5;
  EXPECT_NEAR(t.surfaceHeight(x, z), 50.0 + t.noiseHeight(x, z), 1e-9);
  // Half-way the blend lies between.
  const double w = land.hillsWeight(20.0 + 0.5 * land.edgeMargin(), 0.0);
  EXPECT_GT(w, 0.2);
  EXPECT_LT(w, 0.8);
  EXPECT_LE(t.minHeight(), 50.0f - scene::kMaxTerrainHeight);
  EXPECT_GE(t.maxHeight(), 50.0f + scene::kMaxTerrainHeight);
}

TEST(Land, DetailRidesOnCoarseMapsWithinItsBound) {
  auto g = grid(34, 34, [](int x, int y) { return 200.0f + 5.0f * static_cast<float>(x + y); });
  const LandPlacement coarse = place(990.0, 0.0, 0.0, LandEdge::Flat, 1.0f);  // 30 m a sample
  Terrain plain(3, std::make_shared<Land>(g, place(990.0, 0.0, 0.0, LandEdge::Flat, 0.0f)));
  Terrain detailed(3, std::make_shared<Land>(g, coarse));
  const float bound = detailed.land()->detailAmplitude();
  EXPECT_GT(bound, 0.5f);
  double most = 0.0;
  for (double x = -400.0; x < 400.0; x += 7.3)
    for (double z = -400.0; z < 400.0; z += 11.1) {
      const double d = detailed.surfaceHeight(x, z) - plain.surfaceHeight(x, z);
      EXPECT_LE(std::abs(d), bound + 1e-6);
      most = std::max(most, std::abs(d));
    }
  EXPECT_GT(most, 0.2 * bound);  // the detail is there
  // A fine map (0.5 m a sample) has its own detail and gets none.
  auto fine = grid(101, 101, [](int x, int) { return static_cast<float>(x) * 0.1f; });
  const Land fineLand(fine, place(50.0, 0.0, 0.0, LandEdge::Flat, 1.0f));
  EXPECT_FLOAT_EQ(fineLand.detailAmplitude(), 0.0f);
}

TEST(Land, BoundsHoldEveryHeightAndTheRangeAroundHoldsTheNearOnes) {
  // A step: Catmull-Rom overshoots it a little, the bounds allow for that.
  auto g = grid(16, 16, [](int x, int y) { return (x > 7) != (y > 9) ? 1200.0f : -30.0f; });
  Terrain t(5, std::make_shared<Land>(g, place(3000.0, 100.0, 200.0, LandEdge::Hills, 0.7f)));
  for (double x = -3000.0; x < 3000.0; x += 37.0)
    for (double z = -3000.0; z < 3000.0; z += 41.0) {
      const float h = t.heightAt(x, z);
      ASSERT_GE(h, t.minHeight());
      ASSERT_LE(h, t.maxHeight());
    }
  const glm::vec2 r = t.rangeAround(250.0, 300.0, 300.0);
  EXPECT_LT(r.y - r.x, t.maxHeight() - t.minHeight() + 1e-3f);
  for (double x = -50.0; x <= 550.0; x += 5.0)
    for (double z = 0.0; z <= 600.0; z += 5.0) {
      const float h = t.heightAt(x, z);
      ASSERT_GE(h, r.x) << x << "," << z;
      ASSERT_LE(h, r.y) << x << "," << z;
    }
  // The procedural hills answer with their whole range.
  const Terrain hills(5);
  EXPECT_EQ(hills.rangeAround(0.0, 0.0, 100.0), glm::vec2(-scene::kMaxTerrainHeight, scene::kMaxTerrainHeight));
}

}  // namespace
