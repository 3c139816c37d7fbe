// The geometry pass: grass, then terrain, write albedo, normal and material into the G-buffer.
// Optimized mode draws the grass tiles in the camera's frustum at their level of detail and the
// endless clipmap terrain; reference mode the report's field (every blade, one terrain mesh).
#pragma once

#include "gfx/Program.h"
#include "render/FrameContext.h"
#include "render/GBuffer.h"
#include "render/GrassRenderer.h"
#include "render/ClipmapTerrain.h"
#include "render/TerrainMesh.h"

#include <string>

namespace render {

class GBufferPass {
 public:
  bool create(bool floatNormals, std::string& error);
  void release();
  void render(FrameContext& ctx, const GBuffer& gbuffer, const TerrainMesh& field, const ClipmapTerrain& clipmap,
              const GrassRenderer& grass);

 private:
  gfx::Program terrain_{gfx::NoCreate}, clipmap_{gfx::NoCreate};
  gfx::Program grassReference_{gfx::NoCreate}, grassPlaced_{gfx::NoCreate};
  gfx::Program grassMulti_{gfx::NoCreate};  // GPU placement with WEBGL_multi_draw, where available
};

}  // namespace render
