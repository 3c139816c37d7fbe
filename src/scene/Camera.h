// A walking first-person camera: position, yaw and pitch in degrees, eyes a fixed height above the
// ground. Movement follows the yaw on the ground plane; the terrain sets the height. No GL in here.
#pragma once

#include "scene/Terrain.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace scene {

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

class Camera {
 public:
  static constexpr float kEyeHeight = 1.65f;
  static constexpr float kWalkSpeed = 4.0f;  // m/s
  static constexpr float kFastFactor = 3.0f;
  static constexpr float kFovY = 60.0f;      // degrees
  static constexpr float kNear = 0.05f;
  static constexpr float kFar = 6000.0f;  // beyond the corners of the terrain's outermost level (3.8 km out), hidden by haze

  CameraPose pose;

  // The position in single precision: for a camera in render space (relativeTo), small and exact.
  glm::vec3 position() const { return {static_cast<float>(pose.x), static_cast<float>(pose.y), static_cast<float>(pose.z)}; }
  glm::dvec3 worldPosition() const { return {pose.x, pose.y, pose.z}; }
  // The same camera with its position relative to `origin` (render space, scene/WorldOrigin.h).
  Camera relativeTo(const glm::dvec3& origin) const;
  glm::vec3 forward() const;
  glm::vec3 right() const;
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;

  // Turns by a mouse delta (pixels) at `sensitivity` degrees per pixel; pitch stays within +-89.
  void look(float dxPixels, float dyPixels, float sensitivity);
  // Turns by degrees (scene/Controls.h maps every device to these); pitch stays within +-89.
  void turn(float yawDegrees, float pitchDegrees);
  // Walks for `dt` seconds, stays within `area` (the reference field, or the world) and puts the
  // eyes kEyeHeight above the ground.
  void walk(const MoveInput& in, float dt, const Terrain& terrain, const WalkArea& area = {});
  // Keeps the camera within the area and on the ground (after a pose is set from outside).
  void settle(const Terrain& terrain, const WalkArea& area = {});
  void setPose(const CameraPose& p) { pose = p; }
};

// The benchmark's fixed camera path: a slow walk around a circle of 18 m radius about the field's
// centre, looking ahead along it and a little down, at `frame` frames of 1/60 s.
CameraPose benchmarkPose(std::uint64_t frame, const Terrain& terrain);
// The benchmark's walk: from (-8, 22) due east at running speed (kWalkSpeed * kFastFactor), looking
// ahead and a little down, at `frame` frames of 1/60 s.
CameraPose walkingPose(std::uint64_t frame, const Terrain& terrain);

// The eight world-space corners of a view-projection's frustum (for light fitting and culling).
void frustumCorners(const glm::mat4& viewProj, glm::vec3 out[8]);

}  // namespace scene
