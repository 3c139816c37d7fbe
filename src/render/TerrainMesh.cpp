#include "render/TerrainMesh.h"

#include "scene/Materials.h"

#include <cstdint>
#include <vector>

namespace render {

namespace {
struct TerrainVertex {
  glm::vec3 position;
  glm::vec3 normal;
};

gfx::Texture upload(const scene::Image& img, GLenum internalFormat, const char* label) {
  gfx::TextureDesc d;
  d.width = img.width;
  d.height = img.height;
  d.internalFormat = internalFormat;
  d.wrap = GL_REPEAT;
  d.minFilter = GL_LINEAR_MIPMAP_LINEAR;
  d.mipmaps = true;
  return gfx::Texture(d, label, img.rgba.data());
}
}  // namespace

void TerrainMesh::build(const scene::HeightGrid& grid) {
  const int n = grid.cells() + 1;
  const float cell = grid.cellSize();
  std::vector<TerrainVertex> vertices;
  vertices.reserve(static_cast<std::size_t>(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      vertices.push_back({glm::vec3(grid.lo() + i * cell, grid.height(i, j), grid.lo() + j * cell), grid.normal(i, j)});
  std::vector<std::uint32_t> indices;
  indices.reserve(static_cast<std::size_t>(grid.cells()) * grid.cells() * 6);
  for (int j = 0; j < grid.cells(); ++j)
    for (int i = 0; i < grid.cells(); ++i) {
      std::uint32_t a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      // Split along a-d, the diagonal scene::Terrain::heightAt interpolates on.
      // Counter-clockwise seen from above.
      indices.insert(indices.end(), {a, d, b, a, c, d});
    }
  gfx::VertexFormat format;
  format.add<float>(3).add<float>(3);  // position, normal
  mesh_ = std::make_unique<gfx::Mesh>("terrain (reference field)");
  mesh_->addSubmesh(format, vertices, indices);
  vertexCount_ = vertices.size();
}

void TerrainMesh::createMaterials() {
  scene::GroundMaterial m = scene::makeGroundMaterial(256);
  // Occlusion into the albedo's alpha (an sRGB texture's alpha is linear), roughness into the
  // normal's.
  for (std::size_t i = 3; i < m.albedo.rgba.size(); i += 4) {
    m.albedo.rgba[i] = m.occlusion.rgba[i - 3];
    m.normal.rgba[i] = m.roughness.rgba[i - 3];
  }
  albedo_ = upload(m.albedo, GL_SRGB8_ALPHA8, "ground albedo and occlusion");
  normal_ = upload(m.normal, GL_RGBA8, "ground normal and roughness");
}

void TerrainMesh::release() {
  mesh_.reset();
  vertexCount_ = 0;
  albedo_ = gfx::Texture(gfx::NoCreate);
  normal_ = gfx::Texture(gfx::NoCreate);
}

void TerrainMesh::bindMaterials() const {
  albedo_.bind(0);
  normal_.bind(1);
}

void TerrainMesh::draw(DrawCounters& counters) const {
  if (!mesh_) return;
  mesh_->draw(0);
  counters.add(1, vertexCount_);
}

}  // namespace render
