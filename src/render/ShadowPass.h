// The light pass: per light, depth only, into that light's framebuffer and depth texture at that
// light's resolution (glViewport to it). The sun renders once with an orthographic frustum; a point
// light renders six times into a depth cube map (the report's "rendered 6 times"). Slope-scaled
// polygon offset fights acne; the lighting pass adds a normal offset and PCF.
//
// Reference mode fits the sun's frustum around the whole field and draws every blade, as the
// report does. Optimized mode fits it around the camera's view out to kShadowDistance (a sphere, so
// its size is constant, its origin snapped to whole texels so shadows do not shimmer as the camera
// moves), extends it towards the sun over the whole field so distant hills still cast, culls
// tiles against it, and lets grass cast only near the camera with its cheapest blade.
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
#include "render/TerrainMesh.h"
#include "scene/Cascades.h"

#include <array>
#include <string>

namespace render {

inline constexpr float kShadowDistance = 70.0f;  // metres of view the optimized sun shadow covers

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
  // Renders the light's shadow map.
  void render(FrameContext& ctx, const TerrainMesh& terrain, const GrassRenderer& grass);
  const ShadowMap& map() const { return map_; }

  // The sun's light-space matrix fitted around the whole field.
  static glm::mat4 fitSunToField(const glm::vec3& lightDir, const scene::Terrain& terrain);
  // ... fitted around the camera's view out to `distance`, snapped to texels of a `resolution` map.
  static glm::mat4 fitSunToView(const glm::vec3& lightDir, const scene::Camera& camera, float aspect, float distance,
                                const scene::Terrain& terrain, int resolution);
  // ... fitted around the slice [nearDist, farDist] of the camera's view, snapped the same way.
  static glm::mat4 fitSunToSlice(const glm::vec3& lightDir, const scene::Camera& camera, float aspect, float nearDist,
                                 float farDist, const scene::Terrain& terrain, int resolution);

 private:
  void drawCasters(FrameContext& ctx, const glm::mat4& viewProj, bool point, bool withGrass, const TerrainMesh& terrain,
                   const GrassRenderer& grass);

  gfx::Program terrainSun_{gfx::NoCreate}, terrainPoint_{gfx::NoCreate};
  gfx::Program grassSun_{gfx::NoCreate}, grassPoint_{gfx::NoCreate};              // reference
  gfx::Program grassSunPlaced_{gfx::NoCreate}, grassPointPlaced_{gfx::NoCreate};  // optimized
  gfx::Program grassSunMulti_{gfx::NoCreate}, grassPointMulti_{gfx::NoCreate};    // ... with multi-draw
  ShadowMap map_;
};

}  // namespace render
