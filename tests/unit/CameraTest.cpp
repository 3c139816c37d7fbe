// The walking camera: W moves along the view direction, the eyes stay above the ground, the field's
// border holds, and the command line parses poses.
#include "app/CommandLine.h"
#include "scene/Camera.h"

#include <gtest/gtest.h>

using namespace scene;

TEST(Camera, WalksForwardAndFollowsTheGround) {
  Terrain t(1337, 100.0f, 200);
  Camera c;
  c.pose = {0, 0, 0, 90.0f, 0};  // looking towards +X
  c.settle(t);
  MoveInput in;
  in.forward = 1;
  for (int i = 0; i < 60; ++i) c.walk(in, 1.0f / 60.0f, t);
  EXPECT_NEAR(c.pose.x, Camera::kWalkSpeed, 1e-3f);
  EXPECT_NEAR(c.pose.z, 0.0f, 1e-4f);
  EXPECT_FLOAT_EQ(c.pose.y, t.heightAt(c.pose.x, c.pose.z) + Camera::kEyeHeight);
}

TEST(Camera, StaysInsideTheField) {
  Terrain t(1, 100.0f, 200);
  Camera c;
  c.pose = {0, 0, 0, 0, 0};
  MoveInput in;
  in.forward = 1;
  in.fast = true;
  for (int i = 0; i < 1000; ++i) c.walk(in, 0.1f, t);
  EXPECT_GE(c.pose.z, -t.half());
  EXPECT_LE(c.pose.z, -t.half() + 1.0f);
}

TEST(Camera, LookClampsPitch) {
  Camera c;
  c.look(0, -100000, 0.1f);
  EXPECT_FLOAT_EQ(c.pose.pitch, 89.0f);
  c.look(3600.0f, 0, 0.1f);
  EXPECT_NEAR(c.pose.yaw, 0.0f, 1e-3f);
}

TEST(CommandLine, ParsesTheAutomationFlags) {
  app::CommandLine cl;
  std::string err;
  ASSERT_TRUE(app::parseCommandLine({"--set", "bladeCount=10", "--set", "shadows=false", "--camera", "1,2,3,45,-10",
                                     "--time", "2.5", "--frames", "3", "--width", "320", "--height", "180",
                                     "--screenshot", "a.png", "--stats", "s.json"},
                                    cl, err))
      << err;
  EXPECT_EQ(cl.sets.size(), 2u);
  ASSERT_TRUE(cl.camera);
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
