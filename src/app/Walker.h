// The program's first-person camera: position, yaw and pitch in degrees, the eyes a fixed height
// above the ground. Movement follows the yaw on the ground plane; the meadow's terrain (asked
// through grass::Meadow::heightAt) sets the height. It hands the library a view and a projection
// (grass::View), as any program that embeds the meadow does with its own camera. No GL in here.
#pragma once

#include <grass/Meadow.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cstdint>
#include <functional>

namespace app {

// The ground's height at a world point (grass::Meadow::heightAt).
using HeightAt = std::function<float(double x, double z)>;

inline constexpr double kWorldLimit = 1000000.0;  // the walker stays within +-this in x and z

struct CameraPose {
  double x = 0.0, y = 0.0, z = 0.0;    // metres (y: eye height in the world); double: the world is 2,000 km wide
  float yaw = 0.0f;                    // degrees; 0 looks towards -Z, 90 towards +X
  float pitch = 0.0f;                  // degrees; positive looks up
};

struct MoveInput {
  float forward = 0.0f;  // -1..1
  float right = 0.0f;    // -1..1
  bool fast = false;
};

// Where the walker may go: [lo, hi] in both x and z (the reference field, or the whole world).
struct WalkArea {
  double lo = -kWorldLimit, hi = kWorldLimit;
};

class Walker {
 public:
  static constexpr float kEyeHeight = 1.65f;
  static constexpr float kWalkSpeed = 4.0f;  // m/s
  static constexpr float kFastFactor = 3.0f;
  static constexpr float kFovY = 60.0f;      // degrees
  static constexpr float kNear = 0.05f;
  static constexpr float kFar = 6000.0f;  // beyond the corners of the hills' outermost level (3.8 km out), hidden by haze

  CameraPose pose;

  // Running covers a land's distances: over the hills (drawn out to 3,840 m) it is kFastFactor
  // times walking; on a land drawn out to `horizon` metres (grass::Meadow::horizon()), that times
  // horizon / 3,840, at most 8 (96 m/s on the largest, 30 km across). Walking stays 4 m/s.
  void setReach(double horizon) { reach_ = std::clamp(static_cast<float>(horizon / 3840.0), 1.0f, 8.0f); }
  float runSpeed() const { return kWalkSpeed * kFastFactor * reach_; }

  glm::dvec3 worldPosition() const { return {pose.x, pose.y, pose.z}; }
  glm::vec3 forward() const;
  glm::vec3 right() const;
  // The view and projection the meadow is drawn from; `horizon` (grass::Meadow::horizon()) sets the
  // far plane beyond the terrain's farthest corner (kFar for the hills).
  grass::View view(float aspect, double horizon = 0.0) const;

  // Turns by a mouse delta (pixels) at `sensitivity` degrees per pixel; pitch stays within +-89.
  void look(float dxPixels, float dyPixels, float sensitivity);
  // Turns by degrees (app/Controls.h maps every device to these); pitch stays within +-89.
  void turn(float yawDegrees, float pitchDegrees);
  // Walks for `dt` seconds, stays within `area` (the reference field, or the world) and puts the
  // eyes kEyeHeight above the ground.
  void walk(const MoveInput& in, float dt, const HeightAt& height, const WalkArea& area = {});
  // Keeps the camera within the area and on the ground (after a pose is set from outside).
  void settle(const HeightAt& height, const WalkArea& area = {});
  void setPose(const CameraPose& p) { pose = p; }

 private:
  float reach_ = 1.0f;
};

// The benchmark's fixed camera path: a slow walk around a circle of 18 m radius about the field's
// centre, looking ahead along it and a little down, at `frame` frames of 1/60 s.
CameraPose benchmarkPose(std::uint64_t frame, const HeightAt& height);
// The benchmark's walk: from (-8, 22) due east at running speed (kWalkSpeed * kFastFactor), looking
// ahead and a little down, at `frame` frames of 1/60 s.
CameraPose walkingPose(std::uint64_t frame, const HeightAt& height);

}  // namespace app
