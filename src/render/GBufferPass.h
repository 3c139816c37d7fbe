// The geometry pass: terrain and grass write albedo, normal and material into the G-buffer.
#pragma once

#include "gfx/Program.h"
#include "render/FrameContext.h"
#include "render/GBuffer.h"
#include "render/GrassRenderer.h"
#include "render/TerrainMesh.h"

#include <string>

namespace render {

class GBufferPass {
 public:
  bool create(bool floatNormals, std::string& error);
  void release();
  void render(FrameContext& ctx, const GBuffer& gbuffer, const TerrainMesh& terrain, const GrassRenderer& grass);

 private:
  gfx::Program terrain_{gfx::NoCreate}, grass_{gfx::NoCreate};
};

}  // namespace render
