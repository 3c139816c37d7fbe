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

  // How much the ground takes the meadow's look (terrain.frag's uGrassTint), 0..1: about 30 blades
  // a square metre hide the soil.
  static float grassTint(const scene::Settings& s);

 private:
  // The variants a frame with these settings draws with.
  const gfx::Program& grassProgram(const scene::Settings& s) const;
  const gfx::Program& cachedProgram(const scene::Settings& s) const;
  // The endless terrain's programs for a frame: `near` for the blocks within kMeadowOnly of the
  // camera, `far` for the others (the same program where the ground needs every term everywhere).
  struct Ground {
    const gfx::Program* near;
    const gfx::Program* far;
  };
  Ground groundPrograms(const scene::Settings& s) const;
  // Past this distance the ground is wholly past the blades (terrain.frag: TERRAIN_MEADOW).
  static constexpr float kMeadowOnly = scene::kGrassDistance - 5.0f;

  gfx::Program terrain_{gfx::NoCreate}, clipmap_{gfx::NoCreate};
  // The clipmap's ground without the meadow's terms (no tint) and with only them (past the blades).
  gfx::Program clipmapBare_{gfx::NoCreate}, clipmapMeadow_{gfx::NoCreate};
  gfx::Program grassReference_{gfx::NoCreate}, grassPlaced_{gfx::NoCreate};
  gfx::Program grassMulti_{gfx::NoCreate};  // GPU placement with WEBGL_multi_draw, where available
  gfx::Program grassCached_{gfx::NoCreate}, grassCachedMulti_{gfx::NoCreate};  // from the blade cache
  bool land_ = false;  // the last frame drew a land, or grass that does not grow everywhere (groundPrograms)
};

}  // namespace render
