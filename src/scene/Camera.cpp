#include "scene/Camera.h"

#include <glm/gtc/matrix_transform.hpp>

namespace scene {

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
