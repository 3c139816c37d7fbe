// The start's picture: while the meadow's own programs compile (in the background, where the driver
// can: KHR_parallel_shader_compile), the first frames show the sky and the ground with two small
// programs that compile and draw in milliseconds: a sky gradient in the colours the CPU works out
// from the sky model, and the clipmap's terrain lit by the same sun and sky in the meadow's
// colours, hazed towards the horizon (shaders/preview_*.frag). Drawn at half the output's size into
// a target of its own (colour and depth; the output may have no depth) and stretched over the
// output. Then the renderer's full frame takes over (render/Renderer.h) and the blades grow in.
#pragma once

#include "gfx/Framebuffer.h"
#include "gfx/Program.h"
#include "gfx/Texture.h"
#include "gfx/VertexArray.h"
#include "render/ClipmapTerrain.h"
#include "render/FrameContext.h"

#include <string>

namespace render {

class PreviewPass {
 public:
  void create();
  void release();
  // Starts compiling its two programs; true when both can be used without waiting.
  bool prepare() const;
  // The sky and the ground into the output framebuffer (gfx::Framebuffer::bindDefault), out x out
  // pixels. False (nothing drawn) when its target could not be made.
  bool render(const FrameContext& ctx, const ClipmapTerrain& clipmap, int outWidth, int outHeight);
  // Whether the picture can be stretched over the output framebuffer (gfx::Framebuffer::output()):
  // not over a multisampled one, which a blit cannot write (asked once per framebuffer).
  bool canDrawToOutput();
  // Frees the target (the full frame needs it no more).
  void dropTarget();
  const std::string& error() const { return error_; }

 private:
  bool resize(int w, int h);

  gfx::Program sky_{gfx::NoCreate}, ground_{gfx::NoCreate};
  gfx::Texture color_{gfx::NoCreate}, depth_{gfx::NoCreate};
  gfx::Framebuffer target_{gfx::NoCreate};
  gfx::VertexArray empty_{gfx::NoCreate};
  int width_ = 0, height_ = 0;
  std::string error_;
  GLuint askedOutput_ = 0;
  bool askedAny_ = false, outputOk_ = true;
};

}  // namespace render
