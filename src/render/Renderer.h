// The frame, as a list of passes. This is the only place that knows their order:
//   0. trail     the trampling trail around the camera (one small full-screen pass, untimed)
//   1. shadow    depth from the light, into the light's shadow map(s)
//   2. gbuffer   terrain and grass into albedo / normal / material / depth
//   3. lighting  full-screen deferred shading, sky and fog into the default framebuffer
//   4. ui        the ImGui panel on top
// A capture (for screenshots and tests) reads the default framebuffer back after pass 3 (scene
// only) or pass 4 (with the panel), in the same frame, as WebGL requires.
#pragma once

#include "gfx/GpuTimer.h"
#include "render/FrameContext.h"
#include "render/GBuffer.h"
#include "render/GBufferPass.h"
#include "render/GrassRenderer.h"
#include "render/LightingPass.h"
#include "render/ShadowPass.h"
#include "render/TrailPass.h"
#include "render/TerrainMesh.h"
#include "render/UiPass.h"

#include <cstdint>
#include <string>
#include <vector>

namespace render {

struct Capture {
  bool requested = false;
  bool withUi = false;
  bool ready = false;
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // row 0 at the top
};

enum Pass { kPassShadow = 0, kPassGBuffer, kPassLighting, kPassUi, kPassCount };

class Renderer {
 public:
  // Creates every GL object that does not depend on the scene. Returns false with `error` set.
  bool create(std::string& error);
  void release();

  void setTerrain(const scene::Terrain& terrain, int tilesPerSide);
  // Reference mode needs the per-blade buffer; optimized mode frees it (and needs nothing).
  bool setGrass(const scene::GrassLayout& layout, const scene::Terrain& terrain, bool reference);

  // Call before ImGui::NewFrame() (the GL backend's per-frame setup).
  void beginUiFrame() { ui_.newFrame(); }
  void render(FrameContext& ctx, int outWidth, int outHeight, Capture* capture);

  const gfx::GpuTimer& timer() const { return timer_; }
  const GrassRenderer& grass() const { return grass_; }
  bool floatNormals() const { return floatNormals_; }
  const std::string& rendererName() const { return rendererName_; }
  const std::string& error() const { return error_; }

 private:
  void readBack(Capture& c, int w, int h) const;

  bool floatNormals_ = true;
  std::string rendererName_;
  std::string error_;
  GBuffer gbuffer_;
  TerrainMesh terrain_;
  GrassRenderer grass_;
  TrailPass trail_;
  ShadowPass shadow_;
  GBufferPass gbufferPass_;
  LightingPass lighting_;
  UiPass ui_;
  gfx::GpuTimer timer_;
};

}  // namespace render
