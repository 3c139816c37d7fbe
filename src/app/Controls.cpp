#include "app/Controls.h"

#include <algorithm>
#include <cmath>

namespace app {

namespace controls {

glm::vec2 shapeStick(glm::vec2 v, float deadZone, float curve) {
  const float m = glm::length(v);
  if (!(m > deadZone) || !std::isfinite(m)) return glm::vec2(0.0f);  // NaN lands here too
  const float t = std::min((m - deadZone) / (1.0f - deadZone), 1.0f);
  return v / m * std::pow(t, curve);
}

}  // namespace controls

ControlOutput mapControls(const DeviceInput& in, float dt, float mouseSensitivity) {
  using namespace controls;
  ControlOutput out;
  glm::vec2 walk(0.0f);  // x right, y forward
  walk.y += (in.forward ? 1.0f : 0.0f) - (in.back ? 1.0f : 0.0f);
  walk.x += (in.right ? 1.0f : 0.0f) - (in.left ? 1.0f : 0.0f);
  bool run = in.run;

  // The touch stick: a walk that grows with the push, a run at the rim.
  const float push = glm::length(in.stick);
  if (std::isfinite(push) && push > kStickDeadZone) {
    const glm::vec2 dir = in.stick / push;
    if (push >= kStickRunAt) {
      walk += dir;
      run = true;
    } else {
      walk += dir * ((push - kStickDeadZone) / (kStickRunAt - kStickDeadZone));
    }
  }

  const float seconds = std::isfinite(dt) ? std::clamp(dt, 0.0f, 0.25f) : 0.0f;
  if (in.gamepad.connected) {
    const glm::vec2 move = shapeStick(in.gamepad.leftStick, kPadDeadZone, kPadMoveCurve);
    walk += glm::vec2(move.x, -move.y);  // stick up (-y) walks forward
    run = run || in.gamepad.leftShoulder || in.gamepad.rightShoulder || in.gamepad.leftStickClick;
    const glm::vec2 look = shapeStick(in.gamepad.rightStick, kPadDeadZone, kPadLookCurve);
    out.yawDegrees += look.x * kPadLookRate * seconds;
    out.pitchDegrees -= look.y * kPadPitchRate * seconds;  // stick down (+y) looks down
  }
  if (glm::length(walk) > 1.0f) walk = glm::normalize(walk);
  out.move.forward = walk.y;
  out.move.right = walk.x;
  out.move.fast = run;

  const float sensitivity = std::isfinite(mouseSensitivity) ? mouseSensitivity : 0.0f;
  const float dx = in.mouseDx + in.touchDx * kTouchLookScale;
  const float dy = in.mouseDy + in.touchDy * kTouchLookScale;
  if (std::isfinite(dx)) out.yawDegrees += dx * sensitivity;
  if (std::isfinite(dy)) out.pitchDegrees -= dy * sensitivity;
  return out;
}

}  // namespace app
