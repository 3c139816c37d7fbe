// What every pass reads for one frame: the settings, camera matrices, light, time and the
// counters it adds its draws to. Positions are in render space (world minus `origin`,
// scene/WorldOrigin.h): the camera, the light, the tiles' boxes, the matrices.
#pragma once

#include "scene/Camera.h"
#include "scene/Clipmap.h"
#include "scene/Culling.h"
#include "scene/GrassField.h"
#include "scene/GrassLod.h"
#include "scene/Light.h"
#include "scene/ScreenDensity.h"
#include "scene/Settings.h"
#include "scene/Terrain.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace render {

class Meshes;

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

// One trampler's path this frame (grass::Trampler), world x, z: a capsule of `radius` from `from`
// to `to` (the same point for one that stood still or just arrived).
struct TrailStamp {
  glm::dvec2 from{0.0}, to{0.0};
  float radius = 0.6f;
};

struct FrameContext {
  const scene::Settings& settings;
  const scene::Camera& camera;                  // render space
  const scene::Terrain& terrain;
  const scene::GrassLayout& layout;
  const std::vector<scene::MeadowTile>& tiles;  // grass tiles within reach (the field's in reference mode)
  const scene::Clipmap& clipmap;                // the endless terrain's levels (unused in reference mode)
  glm::dvec3 origin{0.0};                       // the render origin in the world
  scene::Light light;                           // render space
  glm::mat4 view{1.0f}, projection{1.0f}, viewProj{1.0f};
  int width = 1, height = 1;
  float time = 0.0f;  // the animation clock (wind); frozen by freeze()
  DrawCounters counters;
  std::uint64_t bladesDrawn = 0;  // blades in the camera's (G-buffer) pass
  bool multiDraw = false;         // grass went through WEBGL_multi_draw this frame
  // With TAA, `projection` (and viewProj) carry a sub-pixel jitter; the TAA resolve reprojects with
  // the unjittered view-projection. width x height is the scene resolution (output x renderScale).
  glm::mat4 unjitteredViewProj{1.0f};
  std::uint64_t frameIndex = 0;
  float dt = 0.0f;                // animation-clock seconds since the last frame (trampling springs back on it)
  std::vector<TrailStamp> stamps{};  // what tramples the grass this frame (at most TrailPass::kMaxStamps are drawn)
  const Meshes* meshes = nullptr;  // the embedding program's meshes (render/Meshes.h), drawn by the shadow and G-buffer passes
  scene::ScreenDensity screenDensity{};  // what the screen can show: caps on the drawn blade density
  float wetness = 0.0f;           // the meadow's wetness after rain (scene::wetnessAfter), 0..1
  std::uint64_t terrainGeneration = 0;  // a new number for each new ground (the blade cache's roots follow it)
  std::uint64_t growthShares = 0;       // a new number for each grass map (the cached blades' kinds follow it)
  bool writeDepth = false;              // the depth into the output framebuffer too (grass::Target::depth)
  float growIn = 1.0f;                  // 0..1: the blades' share of their height as they grow in after the start

  bool reference() const { return settings.reference; }
};

}  // namespace render
