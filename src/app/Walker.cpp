#include "app/Walker.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace app {

glm::vec3 Walker::forward() const {
  float yaw = glm::radians(pose.yaw), pitch = glm::radians(pose.pitch);
  return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), -std::cos(pitch) * std::cos(yaw)};
}

glm::vec3 Walker::right() const {
  float yaw = glm::radians(pose.yaw);
  return {std::cos(yaw), 0.0f, std::sin(yaw)};
}

grass::View Walker::view(float aspect, double horizon) const {
  // A look-at in double: the rotation from the yaw and pitch, the translation from the world
  // position (kilometres out, a float would lose the centimetres).
  const glm::dvec3 eye = worldPosition();
  const glm::dmat4 v = glm::lookAt(eye, eye + glm::dvec3(forward()), glm::dvec3(0, 1, 0));
  const float far = std::max(kFar, static_cast<float>(horizon * 1.5));
  const glm::mat4 p = glm::perspective(glm::radians(kFovY), std::max(aspect, 1e-3f), kNear, far);
  grass::View out;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      out.view[c * 4 + r] = v[c][r];
      out.projection[c * 4 + r] = p[c][r];
    }
  return out;
}

void Walker::look(float dx, float dy, float sensitivity) { turn(dx * sensitivity, -dy * sensitivity); }

void Walker::turn(float yawDegrees, float pitchDegrees) {
  if (!std::isfinite(yawDegrees) || !std::isfinite(pitchDegrees)) return;
  pose.yaw = std::remainder(pose.yaw + yawDegrees, 360.0f);
  pose.pitch = std::clamp(pose.pitch + pitchDegrees, -89.0f, 89.0f);
}

void Walker::walk(const MoveInput& in, float dt, const HeightAt& height, const WalkArea& area) {
  glm::vec3 f = forward();
  glm::vec2 ahead = glm::length(glm::vec2(f.x, f.z)) > 1e-4f ? glm::normalize(glm::vec2(f.x, f.z)) : glm::vec2(0, -1);
  glm::vec2 side(right().x, right().z);
  glm::vec2 dir = ahead * in.forward + side * in.right;
  if (glm::length(dir) > 1.0f) dir = glm::normalize(dir);
  float speed = in.fast ? runSpeed() : kWalkSpeed;
  pose.x += static_cast<double>(dir.x * speed * dt);
  pose.z += static_cast<double>(dir.y * speed * dt);
  settle(height, area);
}

void Walker::settle(const HeightAt& height, const WalkArea& area) {
  if (!std::isfinite(pose.x)) pose.x = 0;
  if (!std::isfinite(pose.z)) pose.z = 0;
  pose.x = std::clamp(pose.x, area.lo, area.hi);
  pose.z = std::clamp(pose.z, area.lo, area.hi);
  pose.y = height(pose.x, pose.z) + kEyeHeight;
  if (!std::isfinite(pose.yaw)) pose.yaw = 0;
  if (!std::isfinite(pose.pitch)) pose.pitch = 0;
  pose.yaw = std::remainder(pose.yaw, 360.0f);
  pose.pitch = std::clamp(pose.pitch, -89.0f, 89.0f);
}

CameraPose benchmarkPose(std::uint64_t frame, const HeightAt& height) {
  const float radius = 18.0f;
  const float angle = static_cast<float>(frame % 3600) * (6.28318530718f / 3600.0f);  // 1.4 m/s
  Walker c;
  c.pose.x = radius * std::sin(angle);
  c.pose.z = radius * std::cos(angle);
  // Walking counter-clockwise seen from above: the direction of travel is the tangent.
  c.pose.yaw = 90.0f - glm::degrees(angle) + 180.0f;
  c.pose.pitch = -8.0f;
  c.settle(height);
  return c.pose;
}

CameraPose walkingPose(std::uint64_t frame, const HeightAt& height) {
  Walker c;
  c.pose.x = -8.0 + static_cast<double>(frame) * (Walker::kWalkSpeed * Walker::kFastFactor / 60.0);
  c.pose.z = 22.0;
  c.pose.yaw = 90.0f;
  c.pose.pitch = -6.0f;
  c.settle(height);
  return c.pose;
}

}  // namespace app
