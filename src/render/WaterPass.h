// Water (Settings::waterLevel) into the G-buffer, after the ground: one quad, the water's plane out
// to the far plane (shaders/water.vert, water.frag); scene/Water.h gives its waves. Drawn only when the water can show: never without water, in reference mode (the report's
// finite field), or with the surface below all of the ground's lowest points.
#pragma once

#include "gfx/Program.h"
#include "render/ClipmapTerrain.h"
#include "render/FrameContext.h"

#include <string>

namespace render {

class WaterPass {
 public:
  bool create(bool floatNormals, std::string& error);
  void release();
  static bool visible(const scene::Settings& s, const scene::Terrain& terrain);
  void listPrograms(const scene::Settings& s, gfx::ProgramList& out) const;
  // Into the G-buffer bound for writing (GBufferPass::render leaves it so), depth-tested.
  void render(FrameContext& ctx, const ClipmapTerrain& clipmap) const;

 private:
  gfx::Program program_{gfx::NoCreate};
};

}  // namespace render
