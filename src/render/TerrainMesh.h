// The terrain on the GPU: the heightfield grid as one indexed mesh (position, normal) whose
// triangles are grouped tile by tile, so the visible tiles draw as index ranges; the generated
// ground material maps (albedo, normal, roughness, AO); and each cell's corner heights as an RGBA32F texel, from
// which the optimized grass path puts blade roots on the surface.
#pragma once

#include "gfx/Mesh.h"
#include "gfx/Texture.h"
#include "render/FrameContext.h"
#include "scene/Culling.h"
#include "scene/Terrain.h"

#include <memory>
#include <vector>

namespace render {

class TerrainMesh {
 public:
  void build(const scene::Terrain& terrain, int tilesPerSide);
  void createMaterials();
  void release();
  // Binds the four maps to units 0..3.
  void bindMaterials() const;
  void draw() const;
  // Draws the given tiles (ascending order merges neighbours into one draw); returns the draw count.
  int drawTiles(const std::vector<int>& tiles) const;
  // Reference mode: the whole mesh; otherwise the tiles whose box meets `frustum`. Adds to `counters`.
  void drawVisible(bool everything, const std::vector<scene::Aabb>& bounds, const scene::Frustum& frustum,
                   DrawCounters& counters) const;
  void bindHeightMap(int unit) const { heightMap_.bind(unit); }
  std::size_t vertexCount() const { return vertexCount_; }
  std::size_t vertexCountPerTile() const { return tileIndexCount_ * 2 / 3; }
  std::size_t indexCount() const { return mesh_ ? mesh_->indexCount(0) : 0; }

 private:
  std::unique_ptr<gfx::Mesh> mesh_;
  std::size_t vertexCount_ = 0;
  std::size_t tileIndexCount_ = 0;
  gfx::Texture heightMap_{gfx::NoCreate};
  gfx::Texture albedo_{gfx::NoCreate}, normal_{gfx::NoCreate}, roughness_{gfx::NoCreate}, occlusion_{gfx::NoCreate};
};

}  // namespace render
