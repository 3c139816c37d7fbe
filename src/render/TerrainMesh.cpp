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

void TerrainMesh::build(const scene::Terrain& terrain, int tilesPerSide) {
  const int n = terrain.cells() + 1;
  const float cell = terrain.cellSize();
  std::vector<TerrainVertex> vertices;
  vertices.reserve(static_cast<std::size_t>(n) * n);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      vertices.push_back({glm::vec3(-terrain.half() + i * cell, terrain.gridHeight(i, j), -terrain.half() + j * cell),
                          terrain.vertexNormal(i, j)});
  std::vector<std::uint32_t> indices;
  indices.reserve(static_cast<std::size_t>(terrain.cells()) * terrain.cells() * 6);
  const int perTile = terrain.cells() / tilesPerSide;
  for (int tz = 0; tz < tilesPerSide; ++tz)
    for (int tx = 0; tx < tilesPerSide; ++tx)
      for (int j = tz * perTile; j < (tz + 1) * perTile; ++j)
        for (int i = tx * perTile; i < (tx + 1) * perTile; ++i) {
          std::uint32_t a = j * n + i, b = a + 1, c = a + n, d = c + 1;
          // Split along a-d, the diagonal scene::Terrain::heightAt interpolates on.
          // Counter-clockwise seen from above.
          indices.insert(indices.end(), {a, d, b, a, c, d});
        }
  tileIndexCount_ = static_cast<std::size_t>(perTile) * perTile * 6;

  // Per cell, the heights of its four corners (h00, h10, h01, h11): one texelFetch gives a blade
  // everything it needs to interpolate the cell's triangles exactly.
  std::vector<float> corners(static_cast<std::size_t>(terrain.cells()) * terrain.cells() * 4);
  for (int j = 0; j < terrain.cells(); ++j)
    for (int i = 0; i < terrain.cells(); ++i) {
      float* c = &corners[(static_cast<std::size_t>(j) * terrain.cells() + i) * 4];
      c[0] = terrain.gridHeight(i, j);
      c[1] = terrain.gridHeight(i + 1, j);
      c[2] = terrain.gridHeight(i, j + 1);
      c[3] = terrain.gridHeight(i + 1, j + 1);
    }
  gfx::TextureDesc hd;
  hd.width = hd.height = terrain.cells();
  hd.internalFormat = GL_RGBA32F;
  hd.format = GL_RGBA;
  hd.type = GL_FLOAT;
  hd.minFilter = hd.magFilter = GL_NEAREST;  // read with texelFetch; float textures need not filter
  heightMap_ = gfx::Texture(hd, "terrain cell corner heights", corners.data());
  gfx::VertexFormat format;
  format.add<float>(3).add<float>(3);  // position, normal
  mesh_ = std::make_unique<gfx::Mesh>("terrain");
  mesh_->addSubmesh(format, vertices, indices);
  vertexCount_ = vertices.size();
}

void TerrainMesh::createMaterials() {
  scene::GroundMaterial m = scene::makeGroundMaterial(256);
  albedo_ = upload(m.albedo, GL_SRGB8_ALPHA8, "ground albedo");
  normal_ = upload(m.normal, GL_RGBA8, "ground normal");
  roughness_ = upload(m.roughness, GL_RGBA8, "ground roughness");
  occlusion_ = upload(m.occlusion, GL_RGBA8, "ground occlusion");
}

void TerrainMesh::release() {
  mesh_.reset();
  heightMap_ = gfx::Texture(gfx::NoCreate);
  albedo_ = gfx::Texture(gfx::NoCreate);
  normal_ = gfx::Texture(gfx::NoCreate);
  roughness_ = gfx::Texture(gfx::NoCreate);
  occlusion_ = gfx::Texture(gfx::NoCreate);
}

void TerrainMesh::bindMaterials() const {
  albedo_.bind(0);
  normal_.bind(1);
  roughness_.bind(2);
  occlusion_.bind(3);
}

void TerrainMesh::draw() const {
  if (mesh_) mesh_->draw(0);
}

void TerrainMesh::drawVisible(bool everything, const std::vector<scene::Aabb>& bounds, const scene::Frustum& frustum,
                              DrawCounters& counters) const {
  if (everything) {
    draw();
    counters.add(1, vertexCount());
    return;
  }
  auto tiles = visibleTiles(bounds, frustum);
  counters.drawCalls += static_cast<std::uint64_t>(drawTiles(tiles));
  counters.vertices += tiles.size() * vertexCountPerTile();
}

int TerrainMesh::drawTiles(const std::vector<int>& tiles) const {
  if (!mesh_) return 0;
  int draws = 0;
  for (std::size_t i = 0; i < tiles.size();) {
    std::size_t j = i + 1;
    while (j < tiles.size() && tiles[j] == tiles[j - 1] + 1) ++j;
    mesh_->drawRange(0, static_cast<std::size_t>(tiles[i]) * tileIndexCount_, (j - i) * tileIndexCount_);
    ++draws;
    i = j;
  }
  return draws;
}

}  // namespace render
