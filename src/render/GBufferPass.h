// The geometry pass: grass, then terrain, write albedo, normal and material into the G-buffer.
// Optimized mode draws only the tiles in the camera's frustum, grass at its level of detail.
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
  gfx::Program terrain_{gfx::NoCreate}, grassReference_{gfx::NoCreate}, grassPlaced_{gfx::NoCreate};
  gfx::Program grassMulti_{gfx::NoCreate};  // GPU placement with WEBGL_multi_draw, where available
};

}  // namespace render
