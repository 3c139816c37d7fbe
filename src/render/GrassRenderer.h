// The grass on the GPU, in two modes.
//  - Reference (the report's way, kept to measure against): one 5-vertex blade in an instanced
//    submesh whose per-instance data (root, rotation, height multiplier; 20 bytes a blade) is
//    generated on the CPU and drawn in full, every blade, in every pass.
//  - Optimized (default): no per-blade data at all. A tile's blades come from gl_InstanceID, the
//    tile's origin and a hash (see scene/GrassField.h), roots read from the terrain height texture;
//    visible tiles only, each at its level of detail and density (scene/GrassLod.h). Changing the
//    blade count changes uniforms, nothing else. With the blade cache (render/BladeCache.h) what
//    belongs to a whole blade is computed once per blade when its tile comes into reach, and the
//    passes draw cached tiles from it (drawCached).
#pragma once

#include "gfx/Mesh.h"
#include "render/BladeCache.h"
#include "gfx/Program.h"
#include "render/GrowthTexture.h"
#include "gfx/Texture.h"
#include "render/FrameContext.h"
#include "scene/GrassField.h"
#include "scene/GrassLod.h"
#include "scene/Settings.h"

#include <memory>
#include <string>
#include <vector>

namespace render {

class GrassRenderer {
 public:
  static constexpr int kReferenceVertices = 5;
  // GPU placement draws this many blades an instance (one mesh holds that many copies of the blade):
  // a software GPU pays for every instance, whatever its vertices.
  static constexpr int kBladesPerInstance = 8;
  static std::int64_t instancesFor(std::int64_t blades) { return (blades + kBladesPerInstance - 1) / kBladesPerInstance; }

  void create();
  void release();
  // The meadow's clump and patch maps for a seed (scene/Clumps.h); rebuilt when the seed changes.
  void setSeed(std::uint32_t seed);
  // Reference mode: regenerates the per-instance buffer. Returns false (0 blades) with error() if
  // the GPU buffer could not be allocated.
  bool setReferenceBlades(const scene::GrassLayout& layout, const scene::Terrain& terrain);
  void dropReferenceBlades();

  void bindMaterials(int albedoUnit, int materialUnit) const;
  // The patch map for the terrain's far tint (terrain.frag), with its origin phase and the variety.
  void setPatchUniforms(const gfx::Program& p, int unit, const scene::Settings& s, const glm::dvec3& origin) const;
  // Where the grass grows by the land (shaders/land.glsl): the height and slope rules, the rock.
  void setLandUniforms(const gfx::Program& p, const scene::Settings& s, const glm::dvec3& origin) const;
  // Blade, wind, trampling and look uniforms shared by both modes (the trail, clump and patch maps
  // on their units), for a render origin, the camera (render space) and the meadow's density
  // (blades per square metre). The programs also read the clipmap (ClipmapTerrain::bind).
  void setUniforms(const gfx::Program& p, const scene::Settings& s, float time, const glm::dvec3& origin,
                   const glm::vec3& eye, float density) const;
  // The trampling trail the blades read this frame (nullptr: none) and its corner on the ground
  // (render space).
  static constexpr int kTrailUnit = 5;
  static constexpr int kClumpUnit = 6, kPatchUnit = 7;
  // Where the grass grows (render/GrowthTexture.h), bound with the look's uniforms.
  void setGrowth(const GrowthTexture* growth) { growth_ = growth; }
  bool growthActive() const { return growth_ && growth_->active(); }
  static constexpr int kGrowthUnit = 16;  // and 17 (units past the fragment stage's 16 are the combined range's)
  void setTrail(const gfx::Texture* trail, const glm::vec2& origin) {
    trail_ = trail;
    trailOrigin_ = origin;
  }
  // The meadow's wetness this frame (scene::wetnessAfter), for the blades and the far meadow.
  // 1 over the procedural hills (whose valleys are lusher and tops drier by their height in
  // metres), 0 over a land, whose heights in metres say nothing of what is valley near the walker.
  void setRelief(float relief) { relief_ = relief; }
  void setWetness(float wet) { wet_ = wet; }
  // 0..1: how far the blades have grown in after the start's picture (their height's share).
  void setGrowIn(float g) { growIn_ = g; }
  // Optimized-mode uniforms that stay for the frame (seed, camera, density); the heights come from
  // ClipmapTerrain::bind.
  void setPlacementUniforms(const gfx::Program& p, const scene::GrassLayout& layout, const scene::ScreenDensity& screen) const;

  // Draws every reference blade; returns the instances drawn.
  std::size_t drawReference(DrawCounters& counters) const;
  // Draws the planned tiles with GPU placement: one draw per tile, or with `multi` (a program
  // built with MULTI_DRAW) one WEBGL_multi_draw call per level of detail and kMultiDrawBatch tiles.
  static constexpr int kMultiDrawBatch = 128;
  void drawTiles(const gfx::Program& p, const scene::GrassLayout& layout, const std::vector<scene::TileDraw>& tiles,
                 DrawCounters& counters, bool multi = false) const;
  // Draws cached tiles (BladeCache::split) with `p`, a program built with cachedDefines() (and with
  // `multi`, multiDrawDefines()), the cache's textures bound.
  void drawCached(const gfx::Program& p, const BladeCache::Draws& draws, DrawCounters& counters,
                  bool multi = false) const;
  BladeCache& cache() { return cache_; }
  const BladeCache& cache() const { return cache_; }
  // The defines of every grass program (the meadow maps' sizes, the clipmap's layout), and of a
  // GPU_PLACEMENT one.
  static std::vector<std::string> lookDefines();
  static std::vector<std::string> placementDefines();
  // The defines of a program that draws from the blade cache.
  static std::vector<std::string> cachedDefines();
  // The defines of a MULTI_DRAW program variant.
  static std::vector<std::string> multiDrawDefines();

  std::size_t referenceBladeCount() const { return referenceBlades_; }
  std::size_t referenceBytesPerBlade() const { return sizeof(scene::BladeInstance); }
  const std::string& error() const { return error_; }

 private:
  std::unique_ptr<gfx::Mesh> reference_;
  std::unique_ptr<gfx::Mesh> lods_;  // one plain submesh per level of detail
  BladeCache cache_;
  int lodVertices_[scene::kLodCount] = {};
  // Draws tiles; `z` is each draw's hash (placement) or first record (cached).
  void drawBatch(const gfx::Program& p, const std::vector<scene::TileDraw>& tiles, const std::vector<std::uint32_t>& z,
                 bool cached, DrawCounters& counters, bool multi) const;
  gfx::Texture albedo_{gfx::NoCreate}, material_{gfx::NoCreate};
  gfx::Texture clumpMap_{gfx::NoCreate}, patchMap_{gfx::NoCreate};
  std::uint32_t mapSeed_ = 0;
  std::size_t referenceBlades_ = 0;
  const gfx::Texture* trail_ = nullptr;
  const GrowthTexture* growth_ = nullptr;
  glm::vec2 trailOrigin_{0.0f};
  float wet_ = 0.0f;
  float relief_ = 1.0f;
  float growIn_ = 1.0f;
  // The season (scene::seasonOf) and the wetness (shaders/season.glsl).
  void setSeasonUniforms(const gfx::Program& p, const scene::Settings& s) const;
  std::string error_;
};

}  // namespace render
