// The shared input mapping (app/Controls.h): the touch stick's dead zone, walk and run at the rim,
// the gamepad's dead zone, response curve and run buttons, and the look from mouse, touch and stick.
#include "app/CommandLine.h"
#include "app/Controls.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace app;

TEST(Controls, NothingHeldDoesNothing) {
  const ControlOutput out = mapControls(DeviceInput{}, 1.0f / 60.0f, 0.12f);
  EXPECT_EQ(out.move.forward, 0.0f);
  EXPECT_EQ(out.move.right, 0.0f);
  EXPECT_FALSE(out.move.fast);
  EXPECT_EQ(out.yawDegrees, 0.0f);
  EXPECT_EQ(out.pitchDegrees, 0.0f);
}

TEST(Controls, KeysWalkAndShiftRuns) {
  DeviceInput in;
  in.forward = true;
  in.left = true;
  in.run = true;
  const ControlOutput out = mapControls(in, 0.016f, 0.12f);
  EXPECT_NEAR(out.move.forward, std::sqrt(0.5f), 1e-6);  // diagonals are no faster
  EXPECT_NEAR(out.move.right, -std::sqrt(0.5f), 1e-6);
  EXPECT_TRUE(out.move.fast);
}

TEST(Controls, TouchStickHasADeadZoneWalksWithThePushAndRunsAtTheRim) {
  DeviceInput in;
  in.stick = {0.0f, controls::kStickDeadZone * 0.9f};
  EXPECT_EQ(mapControls(in, 0.016f, 0.12f).move.forward, 0.0f);

  // Half way between the dead zone and the run threshold: half the walking speed, straight ahead.
  const float mid = 0.5f * (controls::kStickDeadZone + controls::kStickRunAt);
  in.stick = {0.0f, mid};
  ControlOutput out = mapControls(in, 0.016f, 0.12f);
  EXPECT_NEAR(out.move.forward, 0.5f, 1e-5);
  EXPECT_NEAR(out.move.right, 0.0f, 1e-6);
  EXPECT_FALSE(out.move.fast);

  // Speed grows with the push.
  in.stick = {0.0f, mid + 0.1f};
  EXPECT_GT(mapControls(in, 0.016f, 0.12f).move.forward, out.move.forward);

  // At the rim (and past it): full speed, running, in the push's direction.
  in.stick = {1.5f, 0.0f};
  out = mapControls(in, 0.016f, 0.12f);
  EXPECT_NEAR(out.move.right, 1.0f, 1e-6);
  EXPECT_NEAR(out.move.forward, 0.0f, 1e-6);
  EXPECT_TRUE(out.move.fast);
}

TEST(Controls, TouchDragTurnsLikeTheMouse) {
  DeviceInput mouse, touch;
  mouse.mouseDx = 100.0f;
  touch.touchDx = 100.0f;
  const float m = mapControls(mouse, 0.016f, 0.12f).yawDegrees;
  const float t = mapControls(touch, 0.016f, 0.12f).yawDegrees;
  EXPECT_NEAR(m, 12.0f, 1e-4);  // drag right turns right by mouseSensitivity per pixel
  EXPECT_NEAR(t, m * controls::kTouchLookScale, 1e-4);
  touch.touchDx = 0.0f;
  touch.touchDy = 50.0f;  // dragging down looks down
  EXPECT_NEAR(mapControls(touch, 0.016f, 0.12f).pitchDegrees, -6.0f * controls::kTouchLookScale, 1e-4);
}

TEST(Controls, GamepadDeadZoneAndCurve) {
  using controls::shapeStick;
  // Inside the radial dead zone: nothing, whatever the direction.
  EXPECT_EQ(glm::length(shapeStick({0.1f, 0.1f}, 0.15f, 2.0f)), 0.0f);
  // The rim: length 1; past the rim: still 1.
  EXPECT_NEAR(glm::length(shapeStick({0.0f, 1.0f}, 0.15f, 2.0f)), 1.0f, 1e-6);
  EXPECT_NEAR(glm::length(shapeStick({1.0f, 1.0f}, 0.15f, 2.0f)), 1.0f, 1e-6);
  // Half way out of the dead zone with a square curve: a quarter, direction kept.
  const glm::vec2 half = shapeStick({0.0f, -0.575f}, 0.15f, 2.0f);
  EXPECT_NEAR(half.y, -0.25f, 1e-5);
  EXPECT_NEAR(half.x, 0.0f, 1e-6);
  // Non-finite input (a broken driver) reads as centred.
  EXPECT_EQ(glm::length(shapeStick({std::numeric_limits<float>::quiet_NaN(), 0.0f}, 0.15f, 2.0f)), 0.0f);
}

TEST(Controls, GamepadLeftStickWalksRightStickLooksShouldersRun) {
  DeviceInput in;
  in.gamepad.connected = true;
  in.gamepad.leftStick = {0.0f, -1.0f};  // up
  ControlOutput out = mapControls(in, 0.5f, 0.12f);
  EXPECT_NEAR(out.move.forward, 1.0f, 1e-6);
  EXPECT_FALSE(out.move.fast);
  in.gamepad.rightShoulder = true;
  EXPECT_TRUE(mapControls(in, 0.5f, 0.12f).move.fast);
  in.gamepad.rightShoulder = false;
  in.gamepad.leftStickClick = true;
  EXPECT_TRUE(mapControls(in, 0.5f, 0.12f).move.fast);

  DeviceInput look;
  look.gamepad.connected = true;
  look.gamepad.rightStick = {1.0f, 0.0f};
  EXPECT_NEAR(mapControls(look, 0.1f, 0.12f).yawDegrees, controls::kPadLookRate * 0.1f, 1e-4);
  look.gamepad.rightStick = {0.0f, 1.0f};  // down looks down
  EXPECT_NEAR(mapControls(look, 0.1f, 0.12f).pitchDegrees, -controls::kPadPitchRate * 0.1f, 1e-4);
  // A resting stick just off centre does not drift.
  look.gamepad.rightStick = {0.08f, -0.06f};
  const ControlOutput rest = mapControls(look, 0.1f, 0.12f);
  EXPECT_EQ(rest.yawDegrees, 0.0f);
  EXPECT_EQ(rest.pitchDegrees, 0.0f);
  // A long stall does not spin the view: dt is capped like the walk's.
  look.gamepad.rightStick = {1.0f, 0.0f};
  EXPECT_NEAR(mapControls(look, 10.0f, 0.12f).yawDegrees, controls::kPadLookRate * 0.25f, 1e-3);
  // A disconnected pad's last state is ignored.
  look.gamepad.connected = false;
  EXPECT_EQ(mapControls(look, 0.1f, 0.12f).yawDegrees, 0.0f);
}

TEST(Controls, DevicesCombineWithinOneWalkingSpeed) {
  DeviceInput in;
  in.forward = true;
  in.stick = {0.0f, 0.5f};
  in.gamepad.connected = true;
  in.gamepad.leftStick = {0.0f, -1.0f};
  const ControlOutput out = mapControls(in, 0.016f, 0.12f);
  EXPECT_NEAR(out.move.forward, 1.0f, 1e-6);
  EXPECT_FALSE(out.move.fast);
}

TEST(Controls, CommandLineGamepadStandIn) {
  app::GamepadState pad;
  ASSERT_TRUE(app::parseGamepad("0,-1,0.5,0", pad));
  EXPECT_TRUE(pad.connected);
  EXPECT_EQ(pad.leftStick, glm::vec2(0.0f, -1.0f));
  EXPECT_EQ(pad.rightStick, glm::vec2(0.5f, 0.0f));
  EXPECT_FALSE(pad.rightShoulder);
  ASSERT_TRUE(app::parseGamepad("0,-1,0,0,1", pad));
  EXPECT_TRUE(pad.rightShoulder);
  for (const char* bad : {"", "0,0,0", "0,0,0,2", "0,0,0,0,0.5", "0,0,0,0,1,1", "a,0,0,0", "nan,0,0,0"})
    EXPECT_FALSE(app::parseGamepad(bad, pad)) << bad;
  app::CommandLine cmd;
  std::string error;
  EXPECT_FALSE(app::parseCommandLine({"--gamepad", "1,2"}, cmd, error));
  EXPECT_NE(error.find("--gamepad expects"), std::string::npos) << error;
  EXPECT_TRUE(app::parseCommandLine({"--gamepad", "0,-1,0,0", "--touch"}, cmd, error)) << error;
  ASSERT_TRUE(cmd.gamepad.has_value());
  EXPECT_TRUE(cmd.touch);
}
