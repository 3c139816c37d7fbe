// The grass on the GPU, as the report builds it: one 5-vertex blade (position + texture coordinate)
// in an instanced submesh whose per-instance data (root, rotation, height multiplier; 20 bytes) is
// generated on the CPU from scene::GrassField and drawn with glDrawElementsInstanced.
#pragma once

#include "gfx/Mesh.h"
#include "gfx/Program.h"
#include "gfx/Texture.h"
#include "scene/GrassField.h"
#include "scene/Settings.h"

#include <memory>
#include <string>

namespace render {

class GrassRenderer {
 public:
  static constexpr int kBladeVertices = 5;

  void create();
  void release();
  // Regenerates the instances for a layout. Returns false (count 0) with error() if the GPU buffer
  // could not be allocated.
  bool setBlades(const scene::GrassLayout& layout, const scene::Terrain& terrain);

  void bindMaterials(int albedoUnit, int materialUnit) const;
  // Sets the blade and wind uniforms of a grass program.
  void setUniforms(const gfx::Program& p, const scene::Settings& s, float time) const;
  void draw() const;

  std::size_t bladeCount() const { return bladeCount_; }
  std::size_t bytesPerBlade() const;
  std::size_t indexCount() const { return mesh_ ? mesh_->indexCount(0) : 0; }
  const std::string& error() const { return error_; }

 private:
  std::unique_ptr<gfx::Mesh> mesh_;
  gfx::Texture albedo_{gfx::NoCreate}, material_{gfx::NoCreate};
  std::size_t bladeCount_ = 0;
  std::string error_;
};

}  // namespace render
