#include "scene/GrassLod.h"

#include <cmath>

namespace scene {

void makeBlade(int segments, std::vector<BladeVertex2D>& vertices, std::vector<std::uint16_t>& indices) {
  vertices.clear();
  indices.clear();
  for (int i = 0; i < segments; ++i) {
    float t = static_cast<float>(i) / static_cast<float>(segments);
    // Width narrows slowly, then quickly near the tip (close to the report's 5-vertex blade:
    // 72 % of the root width at 55 % of the height).
    float w = std::pow(1.0f - t, 0.55f);
    vertices.push_back({-0.5f * w, t, 0.5f - 0.5f * w, t});
    vertices.push_back({0.5f * w, t, 0.5f + 0.5f * w, t});
  }
  vertices.push_back({0.0f, 1.0f, 0.5f, 1.0f});
  for (int i = 0; i + 1 < segments; ++i) {
    auto a = static_cast<std::uint16_t>(2 * i);
    indices.insert(indices.end(), {a, static_cast<std::uint16_t>(a + 1), static_cast<std::uint16_t>(a + 2),
                                   static_cast<std::uint16_t>(a + 1), static_cast<std::uint16_t>(a + 3),
                                   static_cast<std::uint16_t>(a + 2)});
  }
  auto last = static_cast<std::uint16_t>(2 * (segments - 1));
  indices.insert(indices.end(), {last, static_cast<std::uint16_t>(last + 1), static_cast<std::uint16_t>(2 * segments)});
}

}  // namespace scene
