// View-frustum culling of axis-aligned boxes, for the field's tiles. Planes come from a
// view-projection matrix (Gribb and Hartmann's extraction), so the same code culls against the
// camera and against a light's orthographic frustum. No GL in here.
#pragma once

#include <glm/glm.hpp>

namespace scene {

struct Aabb {
  glm::vec3 lo, hi;
};

class Frustum {
 public:
  Frustum() = default;
  explicit Frustum(const glm::mat4& viewProj);
  // The frustum that holds everything (every box intersects it).
  static Frustum everything();
  // False only if the box is entirely outside one plane (conservative: may keep a few boxes that
  // are outside near a corner).
  bool intersects(const Aabb& box) const;

 private:
  glm::vec4 planes_[6];  // inward-facing: dot(n, p) + d >= 0 inside
};

// Distance from a point to the nearest point of a box (0 inside).
float distanceToBox(const glm::vec3& p, const Aabb& box);

}  // namespace scene
