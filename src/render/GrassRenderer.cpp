#include "render/GrassRenderer.h"

#include "scene/Materials.h"

#include <cmath>
#include <cstdint>
#include <vector>

namespace render {

namespace {
struct BladeVertex {
  glm::vec3 position;  // x across [-0.5, 0.5], y along [0, 1]
  glm::vec2 texCoord;
};
}  // namespace

void GrassRenderer::create() {
  const std::vector<BladeVertex> vertices = {
      {{-0.5f, 0.0f, 0.0f}, {0.0f, 0.0f}},  {{0.5f, 0.0f, 0.0f}, {1.0f, 0.0f}},
      {{-0.36f, 0.55f, 0.0f}, {0.14f, 0.55f}}, {{0.36f, 0.55f, 0.0f}, {0.86f, 0.55f}},
      {{0.0f, 1.0f, 0.0f}, {0.5f, 1.0f}},
  };
  const std::vector<std::uint16_t> indices = {0, 1, 2, 1, 3, 2, 2, 3, 4};
  gfx::VertexFormat vertexFormat;
  vertexFormat.add<float>(3);  // position
  vertexFormat.add<float>(2);  // texCoord
  gfx::VertexFormat instanceFormat;
  instanceFormat.add<float>(3);  // position (root)
  instanceFormat.add<float>(1);  // rotation
  instanceFormat.add<float>(1);  // heightMultiplier
  mesh_ = std::make_unique<gfx::Mesh>("grass");
  mesh_->addSubmesh(vertexFormat, vertices, indices, instanceFormat, std::vector<scene::BladeInstance>{});

  scene::GrassMaterial m = scene::makeGrassMaterial(16, 64);
  gfx::TextureDesc d;
  d.width = m.albedo.width;
  d.height = m.albedo.height;
  d.internalFormat = GL_SRGB8_ALPHA8;
  d.minFilter = GL_LINEAR_MIPMAP_LINEAR;
  d.mipmaps = true;
  albedo_ = gfx::Texture(d, "grass albedo", m.albedo.rgba.data());
  d.internalFormat = GL_RGBA8;
  material_ = gfx::Texture(d, "grass material", m.material.rgba.data());
}

void GrassRenderer::release() {
  mesh_.reset();
  albedo_ = gfx::Texture(gfx::NoCreate);
  material_ = gfx::Texture(gfx::NoCreate);
  bladeCount_ = 0;
}

bool GrassRenderer::setBlades(const scene::GrassLayout& layout, const scene::Terrain& terrain) {
  std::vector<scene::BladeInstance> blades = scene::generateBlades(layout, terrain);
  error_.clear();
  if (!mesh_->setInstances(0, blades)) {
    error_ = "could not allocate " + std::to_string(blades.size() * sizeof(scene::BladeInstance) / (1024 * 1024)) +
             " MiB for " + std::to_string(blades.size()) + " grass blades";
    bladeCount_ = 0;
    return false;
  }
  bladeCount_ = blades.size();
  return true;
}

std::size_t GrassRenderer::bytesPerBlade() const { return sizeof(scene::BladeInstance); }

void GrassRenderer::bindMaterials(int albedoUnit, int materialUnit) const {
  albedo_.bind(albedoUnit);
  material_.bind(materialUnit);
}

void GrassRenderer::setUniforms(const gfx::Program& p, const scene::Settings& s, float time) const {
  float dir = glm::radians(s.windDirection);
  p.set("uTime", time);
  p.set("uWindDir", glm::vec2(std::sin(dir), -std::cos(dir)));
  p.set("uWindSpeed", s.windSpeed);
  p.set("uBladeHeight", scene::kBladeBaseHeight);
  p.set("uBladeWidth", scene::kBladeBaseWidth);
}

void GrassRenderer::draw() const {
  if (mesh_ && bladeCount_ > 0) mesh_->draw(0);
}

}  // namespace render
