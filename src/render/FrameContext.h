// What every pass reads for one frame: the settings, camera matrices, light, time and the
// counters it adds its draws to.
#pragma once

#include "scene/Camera.h"
#include "scene/Culling.h"
#include "scene/GrassField.h"
#include "scene/GrassLod.h"
#include "scene/Light.h"
#include "scene/Settings.h"
#include "scene/Terrain.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace render {

struct DrawCounters {
  std::uint64_t instances = 0;
  std::uint64_t vertices = 0;
  std::uint64_t drawCalls = 0;
  std::uint64_t lodInstances[scene::kLodCount] = {0, 0, 0};  // optimized grass, all passes
  void add(std::uint64_t inst, std::uint64_t verts) {
    instances += inst;
    vertices += verts;
    drawCalls += 1;
  }
};

struct FrameContext {
  const scene::Settings& settings;
  const scene::Camera& camera;
  const scene::Terrain& terrain;
  const scene::GrassLayout& layout;
  const std::vector<scene::Aabb>& tileBounds;
  scene::Light light;
  glm::mat4 view, projection, viewProj;
  int width = 1, height = 1;
  float time = 0.0f;  // the animation clock (wind); frozen by freeze()
  DrawCounters counters;
  std::uint64_t bladesDrawn = 0;  // blades in the camera's (G-buffer) pass
  bool multiDraw = false;         // grass went through WEBGL_multi_draw this frame
  // With TAA, `projection` (and viewProj) carry a sub-pixel jitter; the TAA resolve reprojects with
  // the unjittered view-projection. width x height is the scene resolution (output x renderScale).
  glm::mat4 unjitteredViewProj{1.0f};
  std::uint64_t frameIndex = 0;
  float dt = 0.0f;                // wall-clock seconds since the last frame (trampling springs back on it)

  bool reference() const { return settings.reference; }
};

// Tiles whose box meets a frustum (terrain tiles: any distance, all of them cast and receive).
inline std::vector<int> visibleTiles(const std::vector<scene::Aabb>& bounds, const scene::Frustum& f) {
  std::vector<int> out;
  for (int t = 0; t < static_cast<int>(bounds.size()); ++t)
    if (f.intersects(bounds[t])) out.push_back(t);
  return out;
}

}  // namespace render
