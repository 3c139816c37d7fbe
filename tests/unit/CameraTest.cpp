// The walking camera: W moves along the view direction, the eyes stay above the ground, the walk
// area holds (the reference field, or the world's +-1,000,000 m), positions keep centimetres far out,
// render space is exact, and the command line parses poses.
#include "app/CommandLine.h"
#include "app/Walker.h"
#include "scene/Camera.h"
#include "scene/Terrain.h"
#include "scene/WorldOrigin.h"

#include <gtest/gtest.h>

using namespace app;
using scene::Terrain;

namespace {
HeightAt heights(const Terrain& t) {
  return [&t](double x, double z) { return t.heightAt(x, z); };
}
}  // namespace

TEST(Camera, WalksForwardAndFollowsTheGround) {
  Terrain t(1337);
  Walker c;
  c.pose = {0, 0, 0, 90.0f, 0};  // looking towards +X
  c.settle(heights(t));
  MoveInput in;
  in.forward = 1;
  for (int i = 0; i < 60; ++i) c.walk(in, 1.0f / 60.0f, heights(t));
  EXPECT_NEAR(c.pose.x, Walker::kWalkSpeed, 1e-3);
  EXPECT_NEAR(c.pose.z, 0.0, 1e-4);
  EXPECT_DOUBLE_EQ(c.pose.y, t.heightAt(c.pose.x, c.pose.z) + Walker::kEyeHeight);
}

TEST(Camera, RunsFasterOnALandItCanSeeFarAcross) {
  const HeightAt flat = [](double, double) { return 0.0; };
  const auto run = [&](double horizon) {
    Walker c;
    c.pose = {0, 0, 0, 90.0f, 0};
    c.setReach(horizon);
    MoveInput in;
    in.forward = 1;
    in.fast = true;
    c.walk(in, 1.0f, flat);
    const double ran = c.pose.x;
    in.fast = false;
    c.walk(in, 1.0f, flat);
    return std::pair<double, double>{ran, c.pose.x - ran};
  };
  EXPECT_NEAR(run(3840.0).first, 12.0, 1e-4);   // the hills: 3x walking
  EXPECT_NEAR(run(0.0).first, 12.0, 1e-4);      // never slower
  EXPECT_NEAR(run(15360.0).first, 48.0, 1e-4);  // a land drawn out to 15 km
  EXPECT_NEAR(run(30720.0).first, 96.0, 1e-4);  // the largest
  EXPECT_NEAR(run(1e9).first, 96.0, 1e-4);      // at most 8x
  EXPECT_NEAR(run(30720.0).second, 4.0, 1e-4);  // walking stays 4 m/s
}

TEST(Camera, StaysInsideItsArea) {
  Terrain t(1);
  Walker c;
  c.pose = {0, 0, 0, 0, 0};
  MoveInput in;
  in.forward = 1;
  in.fast = true;
  const WalkArea field{-49.5, 49.5};
  for (int i = 0; i < 1000; ++i) c.walk(in, 0.1f, heights(t), field);
  EXPECT_DOUBLE_EQ(c.pose.z, -49.5);
  // The world's limit: +-1,000,000 m, clamped beyond.
  c.pose = {5e6, 0, -5e6, 0, 0};
  c.settle(heights(t));
  EXPECT_DOUBLE_EQ(c.pose.x, kWorldLimit);
  EXPECT_DOUBLE_EQ(c.pose.z, -kWorldLimit);
}

TEST(Camera, WalksInCentimetresAThousandKilometresOut) {
  Terrain t(1337);
  Walker c;
  c.pose = {999000.0, 0, 0, 90.0f, 0};
  c.settle(heights(t));
  MoveInput in;
  in.forward = 1;
  for (int i = 0; i < 6; ++i) c.walk(in, 1.0f / 60.0f, heights(t));  // 40 cm
  EXPECT_NEAR(c.pose.x - 999000.0, 6 * Walker::kWalkSpeed / 60.0, 1e-6);
}

TEST(Camera, RenderSpaceIsSmallAndExact) {
  scene::Camera c;
  c.eye = {100123.25, 5.0, -99999.75};
  const glm::dvec3 o = scene::renderOrigin(c.eye.x, c.eye.z);
  EXPECT_DOUBLE_EQ(std::fmod(o.x, scene::kOriginStep), 0.0);
  const glm::vec3 p = c.relativeTo(o).position();
  EXPECT_LE(std::abs(p.x), scene::kOriginStep / 2);
  EXPECT_LE(std::abs(p.z), scene::kOriginStep / 2);
  EXPECT_EQ(static_cast<double>(p.x) + o.x, 100123.25);
  EXPECT_EQ(static_cast<double>(p.z) + o.z, -99999.75);
}

TEST(Camera, LookClampsPitch) {
  Walker c;
  c.look(0, -100000, 0.1f);
  EXPECT_FLOAT_EQ(c.pose.pitch, 89.0f);
  c.look(3600.0f, 0, 0.1f);
  EXPECT_NEAR(c.pose.yaw, 0.0f, 1e-3f);
}

TEST(CommandLine, ParsesTheAutomationFlags) {
  app::CommandLine cl;
  std::string err;
  ASSERT_TRUE(app::parseCommandLine({"--set", "bladeCount=10", "--set", "shadows=false", "--camera", "100000.25,2,3,45,-10",
                                     "--time", "2.5", "--frames", "3", "--width", "320", "--height", "180",
                                     "--screenshot", "a.png", "--stats", "s.json"},
                                    cl, err))
      << err;
  EXPECT_EQ(cl.sets.size(), 2u);
  ASSERT_TRUE(cl.camera);
  EXPECT_DOUBLE_EQ(cl.camera->x, 100000.25);
  EXPECT_FLOAT_EQ(cl.camera->yaw, 45.0f);
  EXPECT_FLOAT_EQ(*cl.time, 2.5f);
  EXPECT_EQ(cl.frames, 3);
  EXPECT_EQ(cl.width, 320);
  EXPECT_EQ(cl.screenshot, "a.png");
}

TEST(CommandLine, RejectsBadArguments) {
  app::CommandLine cl;
  std::string err;
  EXPECT_FALSE(app::parseCommandLine({"--frames", "0"}, cl, err));
  EXPECT_FALSE(app::parseCommandLine({"--camera", "1,2,3"}, cl, err));
  EXPECT_NE(err.find("--camera"), std::string::npos);
  EXPECT_FALSE(app::parseCommandLine({"--set", "novalue"}, cl, err));
  EXPECT_FALSE(app::parseCommandLine({"--width"}, cl, err));
  EXPECT_FALSE(app::parseCommandLine({"--bogus"}, cl, err));
}
