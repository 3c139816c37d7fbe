// The camera a frame is drawn from, as the passes need it: where the eye is, which way it looks,
// its field of view and depth range. Built from the caller's view and projection (grass::View,
// engine/Meadow.cpp); positions in double in the world, in float in render space (relativeTo).
// No GL in here.
#pragma once

#include <glm/glm.hpp>

namespace scene {

struct Camera {
  glm::dvec3 eye{0.0};                 // world (or render space, after relativeTo)
  glm::vec3 look{0.0f, 0.0f, -1.0f};   // unit, the view's -Z
  glm::vec3 side{1.0f, 0.0f, 0.0f};    // unit, the view's +X
  float fovY = 60.0f;                  // degrees, vertical
  float aspect = 16.0f / 9.0f;         // width / height
  float nearPlane = 0.05f, farPlane = 6000.0f;

  // The position in single precision: for a camera in render space (relativeTo), small and exact.
  glm::vec3 position() const { return glm::vec3(eye); }
  glm::dvec3 worldPosition() const { return eye; }
  glm::vec3 forward() const { return look; }
  glm::vec3 right() const { return side; }
  // The same camera with its position relative to `origin` (render space, scene/WorldOrigin.h).
  Camera relativeTo(const glm::dvec3& origin) const {
    Camera c = *this;
    c.eye -= origin;
    return c;
  }
};

// The eight world-space corners of a view-projection's frustum (for light fitting and culling).
void frustumCorners(const glm::mat4& viewProj, glm::vec3 out[8]);

}  // namespace scene
