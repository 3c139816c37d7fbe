// A GL texture (2D, 2D array or cube map): move-only RAII, labelled. Depth textures can be set up for
// hardware shadow comparison (sampler2DShadow / samplerCubeShadow, which give bilinear PCF).
#pragma once

#include "gfx/Buffer.h"
#include "gfx/Gl.h"

#include <string>

namespace gfx {

struct TextureDesc {
  GLenum target = GL_TEXTURE_2D;      // GL_TEXTURE_2D, GL_TEXTURE_2D_ARRAY or GL_TEXTURE_CUBE_MAP
  int width = 1, height = 1;
  int layers = 1;                     // GL_TEXTURE_2D_ARRAY only
  GLenum internalFormat = GL_RGBA8;
  GLenum format = GL_RGBA;
  GLenum type = GL_UNSIGNED_BYTE;
  GLenum minFilter = GL_LINEAR;
  GLenum magFilter = GL_LINEAR;
  GLenum wrap = GL_CLAMP_TO_EDGE;
  bool mipmaps = false;
  bool shadowCompare = false;         // GL_COMPARE_REF_TO_TEXTURE for depth textures
};

class Texture {
 public:
  explicit Texture(NoCreateT) {}
  Texture(const TextureDesc& desc, std::string label, const void* pixels = nullptr);
  ~Texture();
  Texture(const Texture&) = delete;
  Texture& operator=(const Texture&) = delete;
  Texture(Texture&& o) noexcept;
  Texture& operator=(Texture&& o) noexcept;

  void bind(int unit) const;
  // Replaces a rectangle of level 0 (of one layer of a 2D array) with `pixels` in the texture's
  // format and type, rows tightly packed.
  void upload(int x, int y, int layer, int width, int height, const void* pixels) const;
  GLuint id() const { return id_; }
  const TextureDesc& desc() const { return desc_; }
  const std::string& label() const { return label_; }
  explicit operator bool() const { return id_ != 0; }

 private:
  GLuint id_ = 0;
  TextureDesc desc_;
  std::string label_;
};

}  // namespace gfx
