#include "scene/Culling.h"

#include <algorithm>

namespace scene {

Frustum::Frustum(const glm::mat4& m) {
  // Rows of the matrix (GLM is column-major: m[col][row]).
  auto row = [&](int r) { return glm::vec4(m[0][r], m[1][r], m[2][r], m[3][r]); };
  const glm::vec4 r0 = row(0), r1 = row(1), r2 = row(2), r3 = row(3);
  planes_[0] = r3 + r0;  // left
  planes_[1] = r3 - r0;  // right
  planes_[2] = r3 + r1;  // bottom
  planes_[3] = r3 - r1;  // top
  planes_[4] = r3 + r2;  // near
  planes_[5] = r3 - r2;  // far
  for (auto& p : planes_) p /= std::max(glm::length(glm::vec3(p)), 1e-12f);
}

Frustum Frustum::everything() {
  Frustum f;
  for (auto& p : f.planes_) p = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  return f;
}

bool Frustum::intersects(const Aabb& b) const {
  for (const auto& p : planes_) {
    // The box corner furthest along the plane normal.
    glm::vec3 v(p.x >= 0 ? b.hi.x : b.lo.x, p.y >= 0 ? b.hi.y : b.lo.y, p.z >= 0 ? b.hi.z : b.lo.z);
    if (glm::dot(glm::vec3(p), v) + p.w < 0.0f) return false;
  }
  return true;
}

float distanceToBox(const glm::vec3& p, const Aabb& b) {
  glm::vec3 d = glm::max(glm::max(b.lo - p, p - b.hi), glm::vec3(0.0f));
  return glm::length(d);
}

}  // namespace scene
