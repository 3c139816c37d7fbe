// What every pass reads for one frame: the settings, camera matrices, light, time and the
// counters it adds its draws to.
#pragma once

#include "scene/Camera.h"
#include "scene/Light.h"
#include "scene/Settings.h"
#include "scene/Terrain.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace render {

struct DrawCounters {
  std::uint64_t instances = 0;
  std::uint64_t vertices = 0;
  std::uint64_t drawCalls = 0;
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
  scene::Light light;
  glm::mat4 view, projection, viewProj;
  int width = 1, height = 1;
  float time = 0.0f;
  DrawCounters counters;
};

}  // namespace render
