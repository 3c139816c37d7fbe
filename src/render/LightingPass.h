// The deferred lighting pass: a full-screen triangle that shades the G-buffer with the light, its
// shadow map and the sky's light (render/AtmospherePass.h), and draws the sky, into the scene target
// (render/PostPass.h).
// The sky is about a third of the default view, and the lighting shader is the frame's most costly
// one, so only the geometry's pixels run it: the G-buffer's depth is copied (a depth blit) into the
// scene target's own depth attachment (WebGL forbids sampling a texture attached to the framebuffer
// drawn into, so the G-buffer's depth texture itself cannot be the one tested), and the lit triangle,
// drawn on the far plane, passes the depth test (GL_GREATER) only where geometry is. A rasteriser
// skips shading masked-out blocks (llvmpipe does, in 4x4 blocks). The sky's pixels (depth still the
// clear value 1.0, GL_LEQUAL) then get sky.frag, which only evaluates the sky. With legacyPasses the
// lit triangle runs over every pixel, untested, and draws the sky itself (the old path).
#pragma once

#include "gfx/Program.h"
#include "render/AtmospherePass.h"
#include "render/FrameContext.h"
#include "render/GBuffer.h"
#include "render/ShadowPass.h"

#include <string>
#include <vector>

namespace render {

class LightingPass {
 public:
  bool create(bool floatNormals, std::string& error);
  void release();
  // Adds the programs a frame with these settings draws with (Renderer::prepare builds them ahead).
  void listPrograms(const scene::Settings& s, gfx::ProgramList& out) const;
  void render(FrameContext& ctx, const GBuffer& gbuffer, const ShadowMap& shadow, const AtmospherePass& atmosphere,
              const gfx::Framebuffer& target, int width, int height);

 private:
  // What of the sky a program draws (sky.glsl): the cloud layer (and its shadows) where cloudCover
  // is above 0, the stars where they can show, the height fog (fog.glsl) where fog is above 0.
  // Each costs every pixel it is compiled into.
  enum Sky { kClouds = 1, kStars = 2, kFog = 4, kSkyVariants = 8 };
  // The sun's lit programs also come with one shadow map (ONE_CASCADE: no cascade choice or
  // cross-fade compiled in) and with cascades; they take no stars, so kOneCascade takes kStars' bit.
  enum Lit { kOneCascade = 2, kLitVariants = 8 };
  static int skyVariant(const scene::Settings& s);
  void drawSky(FrameContext& ctx, const AtmospherePass& atmosphere) const;
  const gfx::Program& program(const scene::Settings& s) const;
  const gfx::Program& skyProgram(const scene::Settings& s) const;

  // sunLegacy_: the sun's lighting as it was before the fixed passes were made cheaper (9 shadow
  // taps, contact shadows marched with no blades drawn), for legacyPasses' side-by-side runs. It
  // draws the sky itself, so it comes in every sky variant; the others only with and without the
  // clouds (their sky is only the indirect light and the haze), sun_ each also for one shadow map
  // and for cascades.
  std::vector<gfx::Program> sun_, sunLegacy_, point_;  // sun_: by kClouds | kFog | kOneCascade; point_: by the sky's variant less kStars
  std::vector<gfx::Program> skySun_, skyPoint_;
};

}  // namespace render
