// The report's finite field on the GPU (reference mode): the terrain's grid over the field as one
// indexed mesh (position, normal), drawn whole. Also the generated ground material maps (albedo,
// normal, roughness, AO) that both this mesh and the endless clipmap terrain (ClipmapTerrain) use.
#pragma once

#include "gfx/Mesh.h"
#include "gfx/Texture.h"
#include "render/FrameContext.h"
#include "scene/Terrain.h"

#include <memory>
#include <vector>

namespace render {

class TerrainMesh {
 public:
  void build(const scene::HeightGrid& grid);
  void drop() { mesh_.reset(); vertexCount_ = 0; }
  void createMaterials();
  void release();
  // Binds the two maps to units 0 (albedo, occlusion in alpha) and 1 (normal, roughness in alpha).
  void bindMaterials() const;
  // Draws the whole field; adds to `counters`.
  void draw(DrawCounters& counters) const;
  std::size_t vertexCount() const { return vertexCount_; }

 private:
  std::unique_ptr<gfx::Mesh> mesh_;
  std::size_t vertexCount_ = 0;
  // The ground's four maps in two textures: two fetches fewer for each pixel of ground.
  gfx::Texture albedo_{gfx::NoCreate}, normal_{gfx::NoCreate};
};

}  // namespace render
