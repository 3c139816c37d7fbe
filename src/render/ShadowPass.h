// The light pass: per light, depth only, into that light's framebuffer and depth texture at that
// light's resolution (glViewport to it). The sun renders once with an orthographic frustum; a point
// light renders six times into a depth cube map (the report's "rendered 6 times"). Slope-scaled
// polygon offset fights acne; the lighting pass adds a normal offset and PCF.
//
// Reference mode fits the sun's frustum around the whole field and draws every blade, as the
// report does. Optimized mode fits a single map around the camera: a square holding everything
// within kShadowDistance of it whichever way it looks, its centre snapped to steps of 1/16 of the
// square on the world's grid (whole texels, so shadows do not shimmer), deep enough for the square's
// whole column between the terrain's lowest ground and its highest blade tip (every caster whose
// shadow can fall in it). The terrain is drawn into a map of its own, kept while
// that matrix, the render origin and the terrain's seed stay (the walker crosses a step every 9 m
// or so; the sun moving changes the matrix): each frame copies it into the sun's map and draws the
// blades over it, and a frame without blades in the shadow samples the kept map itself. Grass tiles
// are culled against the view's slice (as a map fitted to the view would hold them) and cast only
// near the camera with their cheapest blade. The shadow follows the walker anywhere in the world.
// legacyPasses draws the terrain again every frame.
//
// With shadowCascades > 1 (optimized mode) the sun renders one map per slice of the view frustum
// (scene/Cascades.h: practical splits out to cascadeFar), each fitted around its slice's bounding
// sphere and snapped to its texels, into the layers of one depth 2D array texture. Terrain casts
// into every cascade, grass only into those that start within kGrassShadowDistance. The sun's map
// is always a 2D array (one layer for a single map), so the lighting pass has one sun shader.
#pragma once

#include "gfx/Framebuffer.h"
#include "gfx/Program.h"
#include "gfx/Texture.h"
#include "render/FrameContext.h"
#include "render/GrassRenderer.h"
#include "render/ClipmapTerrain.h"
#include "render/TerrainMesh.h"
#include "scene/Cascades.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace render {

inline constexpr float kShadowDistance = 70.0f;  // metres of view the optimized sun shadow covers
inline constexpr float kShadowCasterReach = 250.0f;  // metres beyond it that terrain still casts from

struct ShadowMap {
  scene::LightType type = scene::LightType::Sun;
  int resolution = 0;
  gfx::Texture depth{gfx::NoCreate};
  // The cube's faces, or the sun's cascade layers.
  std::array<gfx::Framebuffer, 6> faces{gfx::Framebuffer(gfx::NoCreate), gfx::Framebuffer(gfx::NoCreate),
                                        gfx::Framebuffer(gfx::NoCreate), gfx::Framebuffer(gfx::NoCreate),
                                        gfx::Framebuffer(gfx::NoCreate), gfx::Framebuffer(gfx::NoCreate)};
  int layers = 1;  // sun: cascades in the 2D array texture
  glm::mat4 viewProj[6];
  // Sun: the cascades' ranges along the view axis, splits[i]..splits[i + 1] (scene/Cascades.h).
  float splits[scene::kMaxCascades + 1] = {0.0f, 1e30f, 1e30f, 1e30f, 1e30f};
  float coverDistance = 1e30f;  // beyond this distance from the camera the map has no data
  // The kept terrain-only map (single sun map, optimized mode) and whether the lighting samples it
  // this frame (no blades were drawn into the shadow, so it is the whole map).
  gfx::Texture terrainDepth{gfx::NoCreate};
  gfx::Framebuffer terrainFace{gfx::NoCreate};
  bool terrainOnly = false;
  const gfx::Texture& sampled() const { return terrainOnly ? terrainDepth : depth; }
};

class ShadowPass {
 public:
  bool create(std::string& error);
  void release();
  // Allocates the light's shadow map at its resolution with `cascades` layers for the sun (kept
  // while the light type, size and count stay); the lighting pass needs it bound even with shadows off.
  bool prepare(const scene::Light& light, int cascades);
  // The cascades the sun uses for these settings (1 in reference mode and for the point light).
  static int cascadeCount(const scene::Settings& s);
  // Adds the programs a frame with these settings draws with (Renderer::prepare builds them ahead).
  void listPrograms(const scene::Settings& s, gfx::ProgramList& out) const;
  // Renders the light's shadow map.
  void render(FrameContext& ctx, const TerrainMesh& field, const ClipmapTerrain& clipmap, GrassRenderer& grass);
  const ShadowMap& map() const { return map_; }
  // How many times the kept terrain map was drawn since create() (stats: shadowTerrainRenders).
  std::uint64_t terrainRenders() const { return terrainRenders_; }

  // The sun's light-space matrix fitted around the whole reference field.
  static glm::mat4 fitSunToField(const glm::vec3& lightDir, const scene::GrassLayout& layout, float bottom, float top);
  // The ground's heights within `cover` (plus the casters' reach) of the eye, or over the
  // reference field; and the highest caster there.
  static glm::vec2 groundRange(const FrameContext& ctx, float cover);
  static float casterTop(const FrameContext& ctx, float cover);
  // ... fitted around the slice [nearDist, farDist] of the camera's view (render space), snapped to
  // texels of a `resolution` map on the world's grid, deep enough for the casters in `casters`.
  static glm::mat4 fitSunToSlice(const glm::vec3& lightDir, const scene::Camera& camera, float aspect, float nearDist,
                                 float farDist, const scene::Aabb& casters, int resolution, const glm::dvec3& origin);
  // The box that holds every caster the optimized sun shadow needs (render space).
  static scene::Aabb casterBox(const FrameContext& ctx, float cover);

 private:
  void drawTerrain(FrameContext& ctx, const glm::mat4& viewProj, bool point, const TerrainMesh& field,
                   const ClipmapTerrain& clipmap);
  // The grass tiles that cast into a map whose casters are culled by `cull` (optimized mode).
  std::vector<scene::TileDraw> grassTiles(const FrameContext& ctx, const glm::mat4& cull, bool point) const;
  void drawGrass(FrameContext& ctx, const glm::mat4& viewProj, bool point, const std::vector<scene::TileDraw>& tiles,
                 const ClipmapTerrain& clipmap, GrassRenderer& grass);
  // The single sun map of optimized mode: the kept terrain map, then the blades over a copy of it.
  // False where the kept map's framebuffer cannot be made (then the caller draws the map itself).
  bool renderKept(FrameContext& ctx, const glm::mat4& grassCull, const TerrainMesh& field,
                  const ClipmapTerrain& clipmap, GrassRenderer& grass);

  // The variants a frame with these settings draws with (for the sun or the point light).
  const gfx::Program& terrainProgram(const scene::Settings& s, bool point) const;
  const gfx::Program& grassProgram(const scene::Settings& s, bool point) const;

  gfx::Program terrainSun_{gfx::NoCreate}, terrainPoint_{gfx::NoCreate};              // reference field
  gfx::Program clipmapSun_{gfx::NoCreate}, clipmapPoint_{gfx::NoCreate};              // endless terrain
  gfx::Program grassSun_{gfx::NoCreate}, grassPoint_{gfx::NoCreate};              // reference
  gfx::Program grassSunPlaced_{gfx::NoCreate}, grassPointPlaced_{gfx::NoCreate};  // optimized
  gfx::Program grassSunMulti_{gfx::NoCreate}, grassPointMulti_{gfx::NoCreate};    // ... with multi-draw
  gfx::Program grassSunCached_{gfx::NoCreate}, grassPointCached_{gfx::NoCreate};  // ... from the blade cache
  gfx::Program grassSunCachedMulti_{gfx::NoCreate}, grassPointCachedMulti_{gfx::NoCreate};
  const gfx::Program& cachedProgram(const scene::Settings& s, bool point) const;
  ShadowMap map_;
  // What the kept terrain map was drawn for.
  struct TerrainKey {
    glm::mat4 viewProj{0.0f};
    glm::dvec3 origin{0.0};
    std::uint32_t seed = 0;
    std::uint64_t ground = 0;  // FrameContext::terrainGeneration: a new land, the same seed
    bool operator==(const TerrainKey& o) const {
      return viewProj == o.viewProj && origin == o.origin && seed == o.seed && ground == o.ground;
    }
  };
  TerrainKey terrainKey_;
  bool terrainKept_ = false;
  bool keptFailed_ = false;  // the kept map's framebuffer was incomplete at this size
  std::uint64_t terrainRenders_ = 0;
};

}  // namespace render
