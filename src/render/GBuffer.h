// The deferred G-buffer: depth texture, albedo RGBA8, normal RGBA16F (w: "no indirect specular",
// set for grass) and material RGB8 (roughness, AO, translucency). Without EXT_color_buffer_float the
// normal target falls back to RGBA8 with n * 0.5 + 0.5 (shaders get NORMAL_8BIT).
#pragma once

#include "gfx/Framebuffer.h"
#include "gfx/Texture.h"

#include <string>

namespace render {

class GBuffer {
 public:
  // (Re)allocates for a size; returns false with error() set if the framebuffer is incomplete.
  bool resize(int width, int height, bool floatNormals);
  void release();

  void bindForWriting() const;
  // Binds the albedo target for glReadPixels (its alpha is 1 on geometry, 0 on the sky).
  void bindAlbedoForReading() const;
  // Copies the depth into `target`'s depth attachment (the same size and format, DEPTH_COMPONENT24),
  // for a later pass's depth test; leaves `target` bound for drawing.
  void copyDepthTo(const gfx::Framebuffer& target) const;
  void bindTextures(int firstUnit) const;  // albedo, normal, material, depth on consecutive units

  int width() const { return width_; }
  int height() const { return height_; }
  bool floatNormals() const { return floatNormals_; }
  const std::string& error() const { return error_; }

 private:
  int width_ = 0, height_ = 0;
  bool floatNormals_ = true;
  gfx::Texture depth_{gfx::NoCreate}, albedo_{gfx::NoCreate}, normal_{gfx::NoCreate}, material_{gfx::NoCreate};
  gfx::Framebuffer fbo_{gfx::NoCreate};
  std::string error_;
};

}  // namespace render
