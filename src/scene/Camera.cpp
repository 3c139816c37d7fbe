#include "scene/Camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace scene {

glm::vec3 Camera::forward() const {
  float yaw = glm::radians(pose.yaw), pitch = glm::radians(pose.pitch);
  return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), -std::cos(pitch) * std::cos(yaw)};
}

glm::vec3 Camera::right() const {
  float yaw = glm::radians(pose.yaw);
  return {std::cos(yaw), 0.0f, std::sin(yaw)};
}

glm::mat4 Camera::view() const { return glm::lookAt(position(), position() + forward(), glm::vec3(0, 1, 0)); }

glm::mat4 Camera::projection(float aspect) const {
  return glm::perspective(glm::radians(kFovY), std::max(aspect, 1e-3f), kNear, kFar);
}

void Camera::look(float dx, float dy, float sensitivity) { turn(dx * sensitivity, -dy * sensitivity); }

void Camera::turn(float yawDegrees, float pitchDegrees) {
  if (!std::isfinite(yawDegrees) || !std::isfinite(pitchDegrees)) return;
  pose.yaw = std::remainder(pose.yaw + yawDegrees, 360.0f);
  pose.pitch = std::clamp(pose.pitch + pitchDegrees, -89.0f, 89.0f);
}

Camera Camera::relativeTo(const glm::dvec3& origin) const {
  Camera c = *this;
  c.pose.x -= origin.x;
  c.pose.y -= origin.y;
  c.pose.z -= origin.z;
  return c;
}

void Camera::walk(const MoveInput& in, float dt, const Terrain& terrain, const WalkArea& area) {
  glm::vec3 f = forward();
  glm::vec2 ahead = glm::length(glm::vec2(f.x, f.z)) > 1e-4f ? glm::normalize(glm::vec2(f.x, f.z)) : glm::vec2(0, -1);
  glm::vec2 side(right().x, right().z);
  glm::vec2 dir = ahead * in.forward + side * in.right;
  if (glm::length(dir) > 1.0f) dir = glm::normalize(dir);
  float speed = kWalkSpeed * (in.fast ? kFastFactor : 1.0f);
  pose.x += static_cast<double>(dir.x * speed * dt);
  pose.z += static_cast<double>(dir.y * speed * dt);
  settle(terrain, area);
}

void Camera::settle(const Terrain& terrain, const WalkArea& area) {
  if (!std::isfinite(pose.x)) pose.x = 0;
  if (!std::isfinite(pose.z)) pose.z = 0;
  pose.x = std::clamp(pose.x, area.lo, area.hi);
  pose.z = std::clamp(pose.z, area.lo, area.hi);
  pose.y = terrain.heightAt(pose.x, pose.z) + kEyeHeight;
  if (!std::isfinite(pose.yaw)) pose.yaw = 0;
  if (!std::isfinite(pose.pitch)) pose.pitch = 0;
  pose.yaw = std::remainder(pose.yaw, 360.0f);
  pose.pitch = std::clamp(pose.pitch, -89.0f, 89.0f);
}

CameraPose benchmarkPose(std::uint64_t frame, const Terrain& terrain) {
  const float radius = 18.0f;
  const float angle = static_cast<float>(frame % 3600) * (6.28318530718f / 3600.0f);  // 1.4 m/s
  Camera c;
  c.pose.x = radius * std::sin(angle);
  c.pose.z = radius * std::cos(angle);
  // Walking counter-clockwise seen from above: the direction of travel is the tangent.
  c.pose.yaw = 90.0f - glm::degrees(angle) + 180.0f;
  c.pose.pitch = -8.0f;
  c.settle(terrain);
  return c.pose;
}

CameraPose walkingPose(std::uint64_t frame, const Terrain& terrain) {
  Camera c;
  c.pose.x = -8.0 + static_cast<double>(frame) * (Camera::kWalkSpeed * Camera::kFastFactor / 60.0);
  c.pose.z = 22.0;
  c.pose.yaw = 90.0f;
  c.pose.pitch = -6.0f;
  c.settle(terrain);
  return c.pose;
}

void frustumCorners(const glm::mat4& viewProj, glm::vec3 out[8]) {
  glm::mat4 inv = glm::inverse(viewProj);
  int n = 0;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 2; ++x) {
        glm::vec4 p = inv * glm::vec4(x * 2.0f - 1.0f, y * 2.0f - 1.0f, z * 2.0f - 1.0f, 1.0f);
        out[n++] = glm::vec3(p) / p.w;
      }
}

}  // namespace scene
