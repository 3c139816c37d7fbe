#include "render/ShadowPass.h"

#include "scene/GrassField.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>

namespace render {

bool ShadowPass::create(std::string& error) {
  terrainSun_ = gfx::Program("terrain.vert", "shadow.frag");
  grassSun_ = gfx::Program("grass.vert", "grass_shadow.frag");
  terrainPoint_ = gfx::Program("terrain.vert", "shadow.frag", {"POINT_SHADOW"});
  grassPoint_ = gfx::Program("grass.vert", "grass_shadow.frag", {"POINT_SHADOW"});
  for (const gfx::Program* p : {&terrainSun_, &grassSun_, &terrainPoint_, &grassPoint_})
    if (!*p) {
      error = p->error();
      return false;
    }
  return true;
}

void ShadowPass::release() {
  terrainSun_ = gfx::Program(gfx::NoCreate);
  grassSun_ = gfx::Program(gfx::NoCreate);
  terrainPoint_ = gfx::Program(gfx::NoCreate);
  grassPoint_ = gfx::Program(gfx::NoCreate);
  map_ = ShadowMap();
}

bool ShadowPass::prepare(const scene::Light& light) {
  const scene::LightType type = light.type;
  const int resolution = light.shadowResolution;
  if (map_.depth && map_.type == type && map_.resolution == resolution) return true;
  map_ = ShadowMap();
  map_.type = type;
  map_.resolution = resolution;
  gfx::TextureDesc d;
  d.target = type == scene::LightType::Point ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D;
  d.width = d.height = resolution;
  d.internalFormat = GL_DEPTH_COMPONENT24;
  d.format = GL_DEPTH_COMPONENT;
  d.type = GL_UNSIGNED_INT;
  d.shadowCompare = true;  // sampler*Shadow: the hardware compares and filters bilinearly
  map_.depth = gfx::Texture(d, type == scene::LightType::Point ? "point light shadow cube" : "sun shadow map");
  const int faces = type == scene::LightType::Point ? 6 : 1;
  bool ok = true;
  for (int f = 0; f < faces; ++f) {
    map_.faces[f] = gfx::Framebuffer(std::string(map_.depth.label()) + " face " + std::to_string(f));
    map_.faces[f].attachDepth(map_.depth, type == scene::LightType::Point ? GL_TEXTURE_CUBE_MAP_POSITIVE_X + f
                                                                          : GL_TEXTURE_2D);
    map_.faces[f].setDrawBuffers(0);
    ok = map_.faces[f].check() && ok;
  }
  gfx::Framebuffer::bindDefault();
  return ok;
}

glm::mat4 ShadowPass::fitSun(const glm::vec3& lightDir, const scene::Terrain& terrain) {
  // The field's bounding box (with room for the tallest blades) in light view space.
  const float h = terrain.half();
  const float top = terrain.maxHeight() + scene::kBladeBaseHeight * 1.5f;
  const glm::vec3 centre(0.0f, (terrain.minHeight() + top) * 0.5f, 0.0f);
  glm::vec3 up = std::abs(lightDir.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  glm::mat4 view = glm::lookAt(centre + lightDir * (terrain.size() * 2.0f), centre, up);
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (int i = 0; i < 8; ++i) {
    glm::vec3 c((i & 1) ? h : -h, (i & 2) ? top : terrain.minHeight(), (i & 4) ? h : -h);
    glm::vec3 v = glm::vec3(view * glm::vec4(c, 1.0f));
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  glm::mat4 proj = glm::ortho(lo.x, hi.x, lo.y, hi.y, -hi.z - 1.0f, -lo.z + 1.0f);
  return proj * view;
}

void ShadowPass::render(FrameContext& ctx, const TerrainMesh& terrain, const GrassRenderer& grass) {
  const scene::Light& light = ctx.light;
  if (!prepare(light)) return;
  const bool point = light.type == scene::LightType::Point;

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(2.0f, 4.0f);  // slope-scaled: more offset where the surface is steep to the light
  glViewport(0, 0, map_.resolution, map_.resolution);

  // Cube face orientations in the order of GL_TEXTURE_CUBE_MAP_POSITIVE_X + i.
  static const glm::vec3 kFaceDir[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  static const glm::vec3 kFaceUp[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};

  const int faces = point ? 6 : 1;
  if (point) {
    glm::mat4 proj = glm::perspective(glm::radians(90.0f), 1.0f, 0.05f, light.range);
    for (int f = 0; f < 6; ++f)
      map_.viewProj[f] = proj * glm::lookAt(light.position, light.position + kFaceDir[f], kFaceUp[f]);
  } else {
    map_.viewProj[0] = fitSun(light.direction, ctx.terrain);
  }

  const gfx::Program& tp = point ? terrainPoint_ : terrainSun_;
  const gfx::Program& gp = point ? grassPoint_ : grassSun_;
  for (int f = 0; f < faces; ++f) {
    map_.faces[f].bind();
    glClear(GL_DEPTH_BUFFER_BIT);

    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    tp.use();
    tp.set("uViewProj", map_.viewProj[f]);
    if (point) {
      tp.set("uLightPos", light.position);
      tp.set("uLightFar", light.range);
    }
    terrain.draw();
    ctx.counters.add(1, terrain.vertexCount());

    glDisable(GL_CULL_FACE);  // blades are two-sided
    gp.use();
    gp.set("uViewProj", map_.viewProj[f]);
    gp.set("uGrassAlbedo", 0);
    if (point) {
      gp.set("uLightPos", light.position);
      gp.set("uLightFar", light.range);
    }
    grass.setUniforms(gp, ctx.settings, ctx.time);
    grass.bindMaterials(0, 1);
    grass.draw();
    if (grass.bladeCount() > 0) ctx.counters.add(grass.bladeCount(), grass.bladeCount() * GrassRenderer::kBladeVertices);
  }

  glDisable(GL_POLYGON_OFFSET_FILL);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gfx::Framebuffer::bindDefault();
}

}  // namespace render
