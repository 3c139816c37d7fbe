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
  // Adds the programs a frame with these settings draws with (Renderer::prepare builds them ahead).
  void listPrograms(const scene::Settings& s, gfx::ProgramList& out) const;
  void render(FrameContext& ctx, const GBuffer& gbuffer, const TerrainMesh& field, const ClipmapTerrain& clipmap,
              GrassRenderer& grass);

 private:
  // The variants a frame with these settings draws with.
  const gfx::Program& grassProgram(const scene::Settings& s) const;
  const gfx::Program& terrainProgram(const scene::Settings& s) const;
  const gfx::Program& cachedProgram(const scene::Settings& s) const;

  gfx::Program terrain_{gfx::NoCreate}, clipmap_{gfx::NoCreate};
  gfx::Program grassReference_{gfx::NoCreate}, grassPlaced_{gfx::NoCreate};
  gfx::Program grassMulti_{gfx::NoCreate};  // GPU placement with WEBGL_multi_draw, where available
  gfx::Program grassCached_{gfx::NoCreate}, grassCachedMulti_{gfx::NoCreate};  // from the blade cache
};

}  // namespace render
