// The paint tool's geometry (app/GroundPick.h): a pixel's ray from the walker's view lands on flat,
// sloped and hilly ground where the geometry says, within centimetres; the sky and points past
// the limit give nothing; a ground point projects back onto its pixel; a drag is stamped without
// gaps.
#include "app/GroundPick.h"
#include "app/Walker.h"
#include "scene/Terrain.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace app;

namespace {
constexpr int kW = 640, kH = 360;
const HeightAt kFlat = [](double, double) { return 2.0f; };

Walker standing(double x, double z, float yaw, float pitch, const HeightAt& h) {
  Walker w;
  w.pose = {x, 0.0, z, yaw, pitch};
  w.settle(h);
  return w;
}
}  // namespace

TEST(GroundPick, CentrePixelLandsOnFlatGroundWhereTheAngleSays) {
  // Eyes 1.65 m above ground at y = 2, looking 20 degrees down towards -Z: the centre of the
  // picture meets the ground 1.65 / tan(20 deg) = 4.533 m ahead.
  const Walker w = standing(10.0, -5.0, 0.0f, -20.0f, kFlat);
  const grass::View v = w.view(static_cast<float>(kW) / kH);
  // The centre of the image lies between pixels: (kW - 1) / 2 is its pixel coordinate.
  const Ray r = pixelRay(v, (kW - 1) * 0.5, (kH - 1) * 0.5, kW, kH);
  EXPECT_NEAR(r.origin.x, 10.0, 1e-6);
  EXPECT_NEAR(r.origin.y, 2.0 + Walker::kEyeHeight, 1e-6);
  const auto hit = groundHit(r, kFlat);
  ASSERT_TRUE(hit.has_value());
  const double ahead = Walker::kEyeHeight / std::tan(20.0 * M_PI / 180.0);
  EXPECT_NEAR(hit->x, 10.0, 0.01);
  EXPECT_NEAR(hit->z, -5.0 - ahead, 0.01);
  EXPECT_NEAR(hit->y, 2.0, 0.01);
}

TEST(GroundPick, CornerPixelFollowsTheFieldOfView) {
  // Looking straight down from 1.65 m: the bottom-right pixel is half the field of view off the
  // vertical in y and aspect times as far in x (tan-space), so it lands at
  // (h * tan(30) * aspect, -h * tan(30)) off the feet, turned by the yaw (90: looking +X, so
  // screen right is +Z and screen down is -X).
  const Walker w = standing(0.0, 0.0, 90.0f, -89.0f, kFlat);
  const grass::View v = w.view(static_cast<float>(kW) / kH);
  const auto hit = groundHit(pixelRay(v, kW - 1, kH - 1, kW, kH), kFlat);
  ASSERT_TRUE(hit.has_value());
  // Expected from first principles: the ray direction in eye space, pitched by -89 degrees. The
  // corner pixel's centre is half a pixel in from the image's edge.
  const double t = std::tan(30.0 * M_PI / 180.0);
  const double nx = 1.0 - 1.0 / kW, ny = -(1.0 - 1.0 / kH);
  const double ex = nx * t * kW / kH, ey = ny * t;  // eye-space direction (ex, ey, -1)
  const double p = -89.0 * M_PI / 180.0;
  // Eye space -> world for yaw 90: eye x is world +Z, eye -z is forward (cos p, sin p) in (X, Y),
  // eye y is up (-sin p, cos p) in (X, Y).
  const double dX = std::cos(p) * 1.0 + -std::sin(p) * ey;
  const double dY = std::sin(p) * 1.0 + std::cos(p) * ey;
  const double dZ = ex;
  const double s = -Walker::kEyeHeight / dY;
  EXPECT_NEAR(hit->x, dX * s, 0.01);
  EXPECT_NEAR(hit->z, dZ * s, 0.01);
  EXPECT_NEAR(hit->y, 2.0, 0.01);
}

TEST(GroundPick, SlopeAndHillsWithinCentimetres) {
  // A plane rising 0.3 m a metre towards -Z: the ray meets it where its height equals the ray's.
  const HeightAt slope = [](double, double z) { return static_cast<float>(-0.3 * z); };
  const Walker w = standing(0.0, 0.0, 0.0f, -10.0f, slope);
  const grass::View v = w.view(static_cast<float>(kW) / kH);
  const Ray r = pixelRay(v, (kW - 1) * 0.5, (kH - 1) * 0.5, kW, kH);
  const auto hit = groundHit(r, slope);
  ASSERT_TRUE(hit.has_value());
  // Along -Z at 10 degrees down from 1.65 m: y = 1.65 - d tan(10) = 0.3 d.
  const double d = Walker::kEyeHeight / (0.3 + std::tan(10.0 * M_PI / 180.0));
  EXPECT_NEAR(hit->z, -d, 0.01);
  EXPECT_NEAR(hit->y, 0.3 * d, 0.01);

  // The meadow's own hills: the point found lies on the ray and on the ground.
  scene::Terrain terrain(1337);
  const HeightAt hills = [&terrain](double x, double z) { return terrain.heightAt(x, z); };
  for (float pitch : {-5.0f, -15.0f, -40.0f}) {
    const Walker h = standing(-8.0, 22.0, 20.0f, pitch, hills);
    const grass::View hv = h.view(static_cast<float>(kW) / kH);
    const Ray hr = pixelRay(hv, kW * 0.3, kH * 0.8, kW, kH);
    const auto p = groundHit(hr, hills);
    ASSERT_TRUE(p.has_value()) << "pitch " << pitch;
    EXPECT_NEAR(p->y, terrain.heightAt(p->x, p->z), 0.02) << "pitch " << pitch;
    const glm::dvec3 along = *p - hr.origin;
    EXPECT_NEAR(glm::length(glm::cross(along, hr.direction)), 0.0, 1e-6) << "on the ray, pitch " << pitch;
    EXPECT_GT(glm::dot(along, hr.direction), 0.0);
  }
}

TEST(GroundPick, SkyAndFarGroundGiveNothing) {
  const Walker up = standing(0.0, 0.0, 0.0f, 10.0f, kFlat);
  const grass::View v = up.view(static_cast<float>(kW) / kH);
  EXPECT_FALSE(groundHit(pixelRay(v, kW * 0.5, kH * 0.5, kW, kH), kFlat).has_value());
  // Half a degree down from 1.65 m meets flat ground 189 m out: found within 500 m, not within 100.
  const Walker low = standing(0.0, 0.0, 0.0f, -0.5f, kFlat);
  const grass::View lv = low.view(static_cast<float>(kW) / kH);
  const Ray r = pixelRay(lv, (kW - 1) * 0.5, (kH - 1) * 0.5, kW, kH);
  const auto far = groundHit(r, kFlat);
  ASSERT_TRUE(far.has_value());
  EXPECT_NEAR(-far->z, Walker::kEyeHeight / std::tan(0.5 * M_PI / 180.0), 0.05);
  EXPECT_FALSE(groundHit(r, kFlat, 100.0).has_value());
}

TEST(GroundPick, ProjectsBackOntoItsPixel) {
  const Walker w = standing(3.0, 4.0, 35.0f, -25.0f, kFlat);
  const grass::View v = w.view(static_cast<float>(kW) / kH);
  for (const glm::dvec2 px : {glm::dvec2(100, 300), glm::dvec2(320, 200), glm::dvec2(600, 350)}) {
    const auto hit = groundHit(pixelRay(v, px.x, px.y, kW, kH), kFlat);
    ASSERT_TRUE(hit.has_value());
    const auto back = projectToScreen(v, *hit, kW, kH);
    ASSERT_TRUE(back.has_value());
    EXPECT_NEAR(back->x, px.x, 0.05);
    EXPECT_NEAR(back->y, px.y, 0.05);
  }
  // Behind the eye: nothing.
  EXPECT_FALSE(projectToScreen(v, w.worldPosition() - glm::dvec3(w.forward()) * 5.0, kW, kH).has_value());
}

TEST(GroundPick, StrokeStampsEvenlyWithoutGaps) {
  BrushStroke s;
  auto a = s.moveTo({0, 0}, 0.5);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0], glm::dvec2(0, 0));
  // A fast move of 4.2 m in one frame: stamps every 0.5 m, the last 0.2 m carried over.
  auto b = s.moveTo({4.2, 0}, 0.5);
  ASSERT_EQ(b.size(), 8u);
  for (std::size_t i = 0; i < b.size(); ++i) EXPECT_NEAR(b[i].x, 0.5 * (i + 1), 1e-9);
  // A small move does not stamp until it passes the spacing from the last stamp (4.0).
  EXPECT_TRUE(s.moveTo({4.3, 0}, 0.5).empty());
  auto c = s.moveTo({4.0, 0.6}, 0.5);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_NEAR(c[0].y, 0.5, 1e-9);
  // A lifted button starts the next stroke where the pointer is.
  s.end();
  auto d = s.moveTo({10, 10}, 0.5);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0], glm::dvec2(10, 10));
}
