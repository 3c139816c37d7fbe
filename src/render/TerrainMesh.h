// The terrain on the GPU: the heightfield grid as one indexed mesh (position, normal) and the
// generated ground material maps (albedo, normal, roughness, AO).
#pragma once

#include "gfx/Mesh.h"
#include "gfx/Texture.h"
#include "scene/Terrain.h"

#include <memory>

namespace render {

class TerrainMesh {
 public:
  void build(const scene::Terrain& terrain);
  void createMaterials();
  void release();
  // Binds the four maps to units 0..3.
  void bindMaterials() const;
  void draw() const;
  std::size_t vertexCount() const { return vertexCount_; }
  std::size_t indexCount() const { return mesh_ ? mesh_->indexCount(0) : 0; }

 private:
  std::unique_ptr<gfx::Mesh> mesh_;
  std::size_t vertexCount_ = 0;
  gfx::Texture albedo_{gfx::NoCreate}, normal_{gfx::NoCreate}, roughness_{gfx::NoCreate}, occlusion_{gfx::NoCreate};
};

}  // namespace render
