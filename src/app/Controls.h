// Where input from every device meets before the camera. The platforms only translate their events
// into DeviceInput (keys held, pointer motion, the touch stick's push, a gamepad's sticks and
// buttons, in the W3C "standard" layout); mapControls decides what they mean: how far a push walks,
// what runs, how many degrees a swipe or a stick turns. No GL, no platform: unit-tested natively.
#pragma once

#include "app/Walker.h"

#include <glm/glm.hpp>

namespace app {

// A gamepad's state in the layout of the W3C Gamepad API's "standard" mapping (GLFW's gamepad
// state is translated into it natively): sticks in -1..1 with +y down, as both APIs report them.
struct GamepadState {
  bool connected = false;
  glm::vec2 leftStick{0.0f}, rightStick{0.0f};
  bool leftShoulder = false, rightShoulder = false;  // standard buttons 4, 5
  bool leftStickClick = false, rightStickClick = false;  // buttons 10, 11
};

struct DeviceInput {
  // Keyboard: physical keys held (WASD or the arrows, Shift).
  bool forward = false, back = false, left = false, right = false, run = false;
  // Pixels of mouse motion while looking (under pointer lock, or dragging).
  float mouseDx = 0.0f, mouseDy = 0.0f;
  // CSS pixels a finger dragged over the look area since the last frame.
  float touchDx = 0.0f, touchDy = 0.0f;
  // The on-screen stick: where the thumb is relative to where it landed, over the stick's radius
  // (x right, y up = forward); length 1 at the rim, more where the thumb went past it.
  glm::vec2 stick{0.0f};
  GamepadState gamepad;
};

struct ControlOutput {
  MoveInput move;                       // for Walker::walk
  float yawDegrees = 0.0f;              // to add this frame: positive turns right
  float pitchDegrees = 0.0f;            // positive looks up
};

namespace controls {
// The touch stick: pushes under kStickDeadZone of its radius do nothing; from there the walking
// speed grows linearly to Walker::kWalkSpeed at kStickRunAt of the radius, and at the rim (from
// kStickRunAt on) the walker runs (kWalkSpeed * kFastFactor).
constexpr float kStickDeadZone = 0.12f;
constexpr float kStickRunAt = 0.9f;
// A touch drag of one CSS pixel turns as far as one pixel of mouse motion (mouseSensitivity
// degrees), so the two feel alike at the default setting.
constexpr float kTouchLookScale = 1.0f;
// Gamepad sticks: a radial dead zone (worn sticks rest up to about 0.1 off centre), then a power
// curve on what is left: fine control near the centre, the full rate at the rim.
constexpr float kPadDeadZone = 0.15f;
constexpr float kPadMoveCurve = 1.5f;
constexpr float kPadLookCurve = 2.0f;
// The right stick at the rim turns this many degrees a second (yaw; pitch two thirds of it).
constexpr float kPadLookRate = 150.0f;
constexpr float kPadPitchRate = 100.0f;

// A stick's deflection after a radial dead zone and a response curve: the direction kept, the
// length rescaled from [deadZone, 1] to [0, 1] and raised to `curve`; at most length 1.
glm::vec2 shapeStick(glm::vec2 v, float deadZone, float curve);
}  // namespace controls

// Combines every device into this frame's walk and turn. `dt`: seconds since the last frame (for
// the gamepad's turn rate); `mouseSensitivity`: degrees per pixel (Settings::mouseSensitivity).
ControlOutput mapControls(const DeviceInput& in, float dt, float mouseSensitivity);

}  // namespace app
