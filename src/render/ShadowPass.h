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
#pragma once

#include "gfx/Framebuffer.h"
#include "gfx/Program.h"
#include "gfx/Texture.h"
#include "render/FrameContext.h"
#include "render/GrassRenderer.h"
#include "render/TerrainMesh.h"

#include <array>
#include <string>

namespace render {

inline constexpr float kShadowDistance = 70.0f;  // metres of view the optimized sun shadow covers

struct ShadowMap {
  scene::LightType type = scene::LightType::Sun;
  int resolution = 0;
  gfx::Texture depth{gfx::NoCreate};
  std::array<gfx::Framebuffer, 6> faces{gfx::Framebuffer(gfx::NoCreate), gfx::Framebuffer(gfx::NoCreate),
                                        gfx::Framebuffer(gfx::NoCreate), gfx::Framebuffer(gfx::NoCreate),
                                        gfx::Framebuffer(gfx::NoCreate), gfx::Framebuffer(gfx::NoCreate)};
  glm::mat4 viewProj[6];
  float coverDistance = 1e30f;  // beyond this distance from the camera the map has no data
};

class ShadowPass {
 public:
  bool create(std::string& error);
  void release();
  // Allocates the light's shadow map at its resolution (kept while the light type and size stay);
  // the lighting pass needs it bound even with shadows off.
  bool prepare(const scene::Light& light);
  // Renders the light's shadow map.
  void render(FrameContext& ctx, const TerrainMesh& terrain, const GrassRenderer& grass);
  const ShadowMap& map() const { return map_; }

  // The sun's light-space matrix fitted around the whole field.
  static glm::mat4 fitSunToField(const glm::vec3& lightDir, const scene::Terrain& terrain);
  // ... fitted around the camera's view out to `distance`, snapped to texels of a `resolution` map.
  static glm::mat4 fitSunToView(const glm::vec3& lightDir, const scene::Camera& camera, float aspect, float distance,
                                const scene::Terrain& terrain, int resolution);

 private:
  void drawCasters(FrameContext& ctx, const glm::mat4& viewProj, bool point, const TerrainMesh& terrain,
                   const GrassRenderer& grass);

  gfx::Program terrainSun_{gfx::NoCreate}, terrainPoint_{gfx::NoCreate};
  gfx::Program grassSun_{gfx::NoCreate}, grassPoint_{gfx::NoCreate};              // reference
  gfx::Program grassSunPlaced_{gfx::NoCreate}, grassPointPlaced_{gfx::NoCreate};  // optimized
  gfx::Program grassSunMulti_{gfx::NoCreate}, grassPointMulti_{gfx::NoCreate};    // ... with multi-draw
  ShadowMap map_;
};

}  // namespace render
