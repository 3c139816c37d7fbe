// Where the grass grows (scene/GrowthField.h): clearings (circle, turned rectangle, path with its
// trodden earth) clear inside and give the grass back past their margin, the grass map lies as a
// map does (top north, right east), painting is a soft brush that makes a map where there is none,
// and every change names the ground it touched (what the GPU's window rasterises again).
#include "scene/GrowthField.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace {

using scene::ClearingShape;
using scene::GrassMapData;
using scene::GrowthField;

ClearingShape circle(double x, double z, double r) {
  ClearingShape s;
  s.kind = ClearingShape::Kind::Circle;
  s.centre = glm::dvec2(x, z);
  s.radius = r;
  return s;
}

TEST(GrowthField, ACircleClearsInsideAndTheGrassComesBackPastItsMargin) {
  GrowthField f;
  const auto id = f.add(circle(10.0, -5.0, 3.0));
  EXPECT_NE(id, 0u);
  EXPECT_FLOAT_EQ(f.at(10.0, -5.0).density, 0.0f);
  EXPECT_FLOAT_EQ(f.at(12.9, -5.0).density, 0.0f);        // inside, near the edge
  EXPECT_FLOAT_EQ(f.at(10.0, -5.0 + 3.2).density, 1.0f);  // past the 0.15 m margin
  const float mid = f.at(13.075, -5.0).density;            // half-way through the margin
  EXPECT_GT(mid, 0.2f);
  EXPECT_LT(mid, 0.8f);
  EXPECT_TRUE(f.remove(id));
  EXPECT_FALSE(f.remove(id));
  EXPECT_FLOAT_EQ(f.at(10.0, -5.0).density, 1.0f);
}

TEST(GrowthField, ATurnedRectangleClearsItsOwnOutline) {
  GrowthField f;
  ClearingShape r;
  r.kind = ClearingShape::Kind::Rect;
  r.centre = glm::dvec2(0.0, 0.0);
  r.width = 8.0;   // along x before turning
  r.depth = 2.0;
  r.angle = 90.0;  // x towards -z: the long side now runs along z
  f.add(r);
  EXPECT_FLOAT_EQ(f.at(0.0, 3.5).density, 0.0f);
  EXPECT_FLOAT_EQ(f.at(0.0, -3.5).density, 0.0f);
  EXPECT_FLOAT_EQ(f.at(3.5, 0.0).density, 1.0f);  // the unturned rectangle would clear here
  EXPECT_FLOAT_EQ(f.at(0.9, 0.0).density, 0.0f);
  EXPECT_FLOAT_EQ(f.at(1.2, 0.0).density, 1.0f);
}

TEST(GrowthField, APathClearsAlongItsPointsAndIsTroddenEarth) {
  GrowthField f;
  ClearingShape p;
  p.kind = ClearingShape::Kind::Path;
  p.points = {glm::dvec2(0.0, 0.0), glm::dvec2(20.0, 0.0), glm::dvec2(20.0, 20.0)};
  p.pathWidth = 2.0;
  f.add(p);
  const scene::Growth on = f.at(10.0, 0.3), corner = f.at(20.0, 10.0), off = f.at(10.0, 3.0);
  EXPECT_FLOAT_EQ(on.density, 0.0f);
  EXPECT_GT(on.earth, 0.9f);
  EXPECT_FLOAT_EQ(corner.density, 0.0f);
  EXPECT_FLOAT_EQ(off.density, 1.0f);
  EXPECT_FLOAT_EQ(off.earth, 0.0f);
}

TEST(GrowthField, TheGrassMapLiesTopNorthRightEast) {
  GrowthField f;
  auto m = std::make_shared<GrassMapData>();
  m->width = m->height = 3;
  // Only the top-right sample (north-east) is bare.
  m->density = {1, 1, 0, 1, 1, 1, 1, 1, 1};
  f.setMap(m, 20.0, glm::dvec2(100.0, 50.0));
  // North is +Z and east -X (scene/Sky.h): the north-east corner is (90, 60).
  EXPECT_NEAR(f.at(90.0, 60.0).density, 0.0, 1e-6);
  EXPECT_NEAR(f.at(110.0, 60.0).density, 1.0, 1e-6);
  EXPECT_NEAR(f.at(90.0, 40.0).density, 1.0, 1e-6);
  EXPECT_NEAR(f.at(95.0, 55.0).density, 0.75, 1e-6);  // bilinear half-way to the corner
  EXPECT_FLOAT_EQ(f.at(500.0, 500.0).density, 1.0f);  // outside the map the meadow grows as ever
  EXPECT_FLOAT_EQ(f.at(100.0, 50.0).tall, -1.0f);     // a greyscale map leaves the kinds alone
  EXPECT_FLOAT_EQ(f.mapDensity(90.0, 60.0), 0.0f);
}

TEST(GrowthField, PaintingIsASoftBrushAndMakesAMapWhereThereIsNone) {
  GrowthField f;
  EXPECT_FALSE(f.hasMap());
  f.paint(5.0, 5.0, 2.0, 0.0f, 64.0, glm::dvec2(0.0), 0.25);
  ASSERT_TRUE(f.hasMap());
  EXPECT_EQ(f.map()->width, 257);
  EXPECT_NEAR(f.at(5.0, 5.0).density, 0.0, 1e-6);      // full strength within half the radius
  EXPECT_NEAR(f.at(5.0, 5.9).density, 0.0, 1e-6);
  EXPECT_NEAR(f.at(5.0, 7.5).density, 1.0, 1e-6);      // untouched past it
  const float edge = f.at(6.5, 5.0).density;
  EXPECT_GT(edge, 0.1f);
  EXPECT_LT(edge, 0.95f);
  // Painting back grows it again, a stroke at a time.
  f.paint(5.0, 5.0, 2.0, 1.0f, 64.0, glm::dvec2(0.0), 0.25);
  EXPECT_NEAR(f.at(5.0, 5.0).density, 1.0, 1e-6);
}

TEST(GrowthField, EveryChangeNamesTheGroundItTouched) {
  GrowthField f;
  bool all = false;
  f.takeChanges(&all);
  EXPECT_TRUE(all);  // the first look: everything
  const auto id = f.add(circle(0.0, 0.0, 1.0));
  auto changes = f.takeChanges(&all);
  EXPECT_FALSE(all);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_NEAR(changes[0].lo.x, -1.15, 1e-9);
  EXPECT_NEAR(changes[0].hi.y, 1.15, 1e-9);
  ClearingShape moved = circle(30.0, 0.0, 1.0);
  EXPECT_TRUE(f.move(id, moved));
  changes = f.takeChanges(&all);
  ASSERT_EQ(changes.size(), 2u);  // where it was and where it is
  EXPECT_NEAR(changes[1].lo.x, 28.85, 1e-9);
  EXPECT_FLOAT_EQ(f.at(0.0, 0.0).density, 1.0f);
  EXPECT_FLOAT_EQ(f.at(30.0, 0.0).density, 0.0f);
}

}  // namespace
