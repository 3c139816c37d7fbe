// A walking first-person camera: position, yaw and pitch in degrees, eyes a fixed height above the
// ground. Movement follows the yaw on the ground plane; the terrain sets the height. No GL in here.
#pragma once

#include "scene/Terrain.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace scene {

struct CameraPose {
  float x = 0.0f, y = 0.0f, z = 0.0f;  // metres (y: eye height in the world)
  float yaw = 0.0f;                    // degrees; 0 looks towards -Z, 90 towards +X
  float pitch = 0.0f;                  // degrees; positive looks up
};

struct MoveInput {
  float forward = 0.0f;  // -1..1
  float right = 0.0f;    // -1..1
  bool fast = false;
};

class Camera {
 public:
  static constexpr float kEyeHeight = 1.65f;
  static constexpr float kWalkSpeed = 4.0f;  // m/s
  static constexpr float kFastFactor = 3.0f;
  static constexpr float kFovY = 60.0f;      // degrees
  static constexpr float kNear = 0.05f;
  static constexpr float kFar = 600.0f;

  CameraPose pose;

  glm::vec3 position() const { return {pose.x, pose.y, pose.z}; }
  glm::vec3 forward() const;
  glm::vec3 right() const;
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;

  // Turns by a mouse delta (pixels) at `sensitivity` degrees per pixel; pitch stays within +-89.
  void look(float dxPixels, float dyPixels, float sensitivity);
  // Walks for `dt` seconds, stays inside the field and puts the eyes kEyeHeight above the ground.
  void walk(const MoveInput& in, float dt, const Terrain& terrain);
  // Keeps the camera in the field and on the ground (after a pose is set from outside).
  void settle(const Terrain& terrain);
  void setPose(const CameraPose& p) { pose = p; }
};

// The benchmark's fixed camera path: a slow walk around a circle of 18 m radius about the field's
// centre, looking ahead along it and a little down, at `frame` frames of 1/60 s.
CameraPose benchmarkPose(std::uint64_t frame, const Terrain& terrain);

// The eight world-space corners of a view-projection's frustum (for light fitting and culling).
void frustumCorners(const glm::mat4& viewProj, glm::vec3 out[8]);

}  // namespace scene
