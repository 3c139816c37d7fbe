// The frame, as a list of passes. This is the only place that knows their order:
//   0. atmosphere the sky's LUTs (transmittance, multiple scattering, sky-view, the sky's ambient
//                 light), redrawn only when the sun, the air or the exposure moved, and the weather
//                 map the sky, the wind and the far meadow read (AtmospherePass.h); then the
//                 trampling trail around the camera (one small full-screen pass, untimed)
//   1. cache      tiles coming into reach get their blades' placement and look computed once
//                 (BladeCache.h)
//   2. shadow     depth from the light (the sun, or the moon at night), into its shadow map(s)
//   3. gbuffer    terrain and grass into albedo / normal / material / depth, at the scene
//                 resolution (output size x renderScale); the endless terrain is a clipmap whose
//                 heights are refreshed (only where the walker moved) before the passes; then
//                 the water's surface, where it covers the ground (WaterPass.h)
//   4. lighting   deferred shading, cloud shadows and aerial perspective where there is geometry
//                 (depth-tested against a copy of the G-buffer's depth), then the sky, its discs,
//                 stars and clouds where there is none, into the offscreen scene target
//                 (LightingPass.h)
//   5. post       anti-aliasing (FXAA or the TAA resolve) at the scene resolution, then the
//                 present into the default framebuffer at the output size; at scale 1, FXAA writes
//                 the default framebuffer itself (PostPass.h); and where the caller asks, the
//                 G-buffer's depth into the output's depth (DepthProbe.h: DepthOut)
// The output is the framebuffer gfx::Framebuffer::bindDefault() binds: the window's, or the
// embedding program's (grass::Target). Whatever the program draws over it (our settings panel,
// src/ui/UiPass.h) comes after.
// legacyPasses restores the old 4-5 (lighting over every pixel, FXAA then a present), the
// benchmark's yardstick.
// A capture (for screenshots and tests) reads the output back after pass 5, in the same frame, as
// WebGL requires; a coverage capture reads the G-buffer after pass 3.
#pragma once

#include "gfx/GpuTimer.h"
#include "render/AtmospherePass.h"
#include "render/ClipmapTerrain.h"
#include "render/DepthProbe.h"
#include "render/GrowthTexture.h"
#include "render/FrameContext.h"
#include "render/GBuffer.h"
#include "render/GBufferPass.h"
#include "render/GrassRenderer.h"
#include "render/LightingPass.h"
#include "render/PostPass.h"
#include "render/PreviewPass.h"
#include "render/ShadowPass.h"
#include "render/RainPass.h"
#include "render/TrailPass.h"
#include "render/WaterPass.h"
#include "render/TerrainMesh.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace render {

struct Capture {
  bool requested = false;
  // The G-buffer's albedo target at the scene resolution instead of the picture: alpha is 1 where
  // geometry was drawn and 0 where the sky shows (the tests look for holes in the terrain with it).
  bool coverage = false;
  bool ready = false;
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // row 0 at the top
};

enum Pass { kPassShadow = 0, kPassGBuffer, kPassLighting, kPassPost, kPassCount };

class Renderer {
 public:
  // Creates every GL object that does not depend on the scene, and starts building the shader
  // programs a first frame with `first` draws with (the driver compiles them while the CPU builds
  // the materials and the scene). Returns false with `error` set. `progressive`: only what the
  // start's picture needs (the clipmap and render/PreviewPass.h); startFull() makes the rest.
  bool create(const scene::Settings& first, std::string& error, bool progressive = false);
  // Makes every pass's objects and starts building the programs a frame with `first` draws with
  // (a no-op once done). False with `error` set.
  bool startFull(const scene::Settings& first, std::string& error);
  // Whether startFull() has run: render() may be called.
  bool full() const { return full_; }
  // Starts compiling the start picture's two programs; true when they can be used without waiting.
  bool previewReady() const { return preview_.prepare(); }
  // Whether the start's picture can be drawn over the output framebuffer (not a multisampled one).
  bool canPreview() { return preview_.canDrawToOutput(); }
  // The start's picture (sky and ground) into the output; false with error() set if it could not.
  bool renderPreview(const FrameContext& ctx, int outWidth, int outHeight);
  void release();

  // Reference mode: the field's mesh (nullptr: none, optimized mode).
  void setField(const scene::HeightGrid* grid);
  // Where the grass grows: the window round the camera at world (x, z) rasterised where needed.
  void updateGrowth(scene::GrowthField& field, double x, double z) {
    if (full_) growth_.update(field, x, z);
  }
  const GrowthTexture& growth() const { return growth_; }
  // The endless terrain: refills the clipmap samples a move made new (all after invalidate()).
  void updateClipmap(const scene::Terrain& terrain, const scene::Clipmap& clipmap, const std::vector<scene::SampleRect>& dirty) {
    clipmap_.update(terrain, clipmap, dirty);
  }
  const ClipmapTerrain& clipmap() const { return clipmap_; }
  // The meadow's clump and patch maps for a seed (kept while it stays).
  void setMeadowSeed(std::uint32_t seed) {
    seed_ = seed;
    if (full_) grass_.setSeed(seed);
  }
  // The embedding program's meshes (drawn by the shadow and G-buffer passes); nullptr: none.
  void setMeshes(const Meshes* meshes) { meshes_ = meshes; }
  // Reference mode needs the per-blade buffer; optimized mode frees it (and needs nothing).
  bool setGrass(const scene::GrassLayout& layout, const scene::Terrain& terrain, bool reference);

  // Largest framebuffer side this context renders (min of texture, renderbuffer, viewport limits).
  int maxFramebufferSize() const { return maxFramebufferSize_; }
  // Starts building every shader program a frame with these settings draws with (side by side,
  // where the driver compiles in the background); true when all can be used without waiting.
  // render() waits for what is not ready.
  bool prepare(const scene::Settings& s) const;
  // The programs a frame with these settings draws with, as the passes list them.
  gfx::ProgramList programs(const scene::Settings& s) const;
  void render(FrameContext& ctx, int outWidth, int outHeight, Capture* capture);
  // Reads the output framebuffer back into `c` (the start's picture, for a capture of any frame).
  void readOutput(Capture& c, int w, int h) const {
    gfx::Framebuffer::bindDefault();
    readBack(c, w, h);
  }
  // The last frame's window depth at G-buffer texel (x, y) from its bottom left (1 on the sky, -1
  // outside it or when it cannot be read); a GPU round trip (DepthProbe.h), built when first asked.
  double depthAt(int x, int y);

  const gfx::GpuTimer& timer() const { return timer_; }
  const GrassRenderer& grass() const { return grass_; }
  const AtmospherePass& atmosphere() const { return atmosphere_; }
  const RainPass& rain() const { return rain_; }
  // How many times the sun's kept terrain shadow map was drawn (ShadowPass.h).
  std::uint64_t shadowTerrainRenders() const { return shadow_.terrainRenders(); }
  bool floatNormals() const { return floatNormals_; }
  const std::string& rendererName() const { return rendererName_; }
  const std::string& error() const { return error_; }
  // The first shader program that failed to build in this context (programs are built when first
  // drawn with, so this can appear after create() succeeded); empty if none.
  const std::string& shaderError() const { return gfx::Program::buildFailure(); }
  // The largest scene target side the GL allows (the render scale is limited by it).

 private:
  void readBack(Capture& c, int w, int h) const;

  bool floatNormals_ = true;
  bool full_ = false;
  std::optional<std::uint32_t> seed_;  // the meadow's seed, kept until the grass renderer exists
  int maxFramebufferSize_ = 4096;
  std::string rendererName_;
  std::string error_;
  GBuffer gbuffer_;
  DepthProbe probe_;
  DepthOut depthOut_;
  bool probeTried_ = false;
  TerrainMesh terrain_;
  ClipmapTerrain clipmap_;
  GrowthTexture growth_;
  GrassRenderer grass_;
  AtmospherePass atmosphere_;
  TrailPass trail_;
  ShadowPass shadow_;
  GBufferPass gbufferPass_;
  WaterPass water_;
  LightingPass lighting_;
  RainPass rain_;
  PostPass post_;
  PreviewPass preview_;
  gfx::GpuTimer timer_;
  const Meshes* meshes_ = nullptr;
};

}  // namespace render
