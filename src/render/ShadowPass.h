// The light pass: per light, depth only, into that light's framebuffer and depth texture at that
// light's resolution (glViewport to it). The sun renders once with an orthographic frustum fitted
// around the field; a point light renders six times into a depth cube map (the report's "rendered 6
// times"). Slope-scaled polygon offset fights acne; the lighting pass adds a normal offset and PCF.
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

struct ShadowMap {
  scene::LightType type = scene::LightType::Sun;
  int resolution = 0;
  gfx::Texture depth{gfx::NoCreate};
  std::array<gfx::Framebuffer, 6> faces{gfx::Framebuffer(gfx::NoCreate), gfx::Framebuffer(gfx::NoCreate),
                                        gfx::Framebuffer(gfx::NoCreate), gfx::Framebuffer(gfx::NoCreate),
                                        gfx::Framebuffer(gfx::NoCreate), gfx::Framebuffer(gfx::NoCreate)};
  glm::mat4 viewProj[6];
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

  // The sun's light-space matrix fitted around the field (exposed for tests of the fit).
  static glm::mat4 fitSun(const glm::vec3& lightDir, const scene::Terrain& terrain);

 private:
  gfx::Program terrainSun_{gfx::NoCreate}, grassSun_{gfx::NoCreate};
  gfx::Program terrainPoint_{gfx::NoCreate}, grassPoint_{gfx::NoCreate};
  ShadowMap map_;
};

}  // namespace render
