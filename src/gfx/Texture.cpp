#include "gfx/Texture.h"

#include "gfx/MipChain.h"

#include <utility>

namespace gfx {

Texture::Texture(const TextureDesc& d, std::string label, const void* pixels) : desc_(d), label_(std::move(label)) {
  glGenTextures(1, &id_);
  glBindTexture(d.target, id_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (d.target == GL_TEXTURE_CUBE_MAP) {
    for (int face = 0; face < 6; ++face)
      glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, d.internalFormat, d.width, d.height, 0, d.format, d.type,
                   nullptr);
  } else if (d.target == GL_TEXTURE_2D_ARRAY) {
    glTexImage3D(d.target, 0, d.internalFormat, d.width, d.height, d.layers, 0, d.format, d.type, pixels);
  } else {
    glTexImage2D(d.target, 0, d.internalFormat, d.width, d.height, 0, d.format, d.type, pixels);
  }
  glTexParameteri(d.target, GL_TEXTURE_MIN_FILTER, d.minFilter);
  glTexParameteri(d.target, GL_TEXTURE_MAG_FILTER, d.magFilter);
  glTexParameteri(d.target, GL_TEXTURE_WRAP_S, d.wrap);
  glTexParameteri(d.target, GL_TEXTURE_WRAP_T, d.wrap);
  if (d.target == GL_TEXTURE_CUBE_MAP) glTexParameteri(d.target, GL_TEXTURE_WRAP_R, d.wrap);
  if (d.shadowCompare) {
    glTexParameteri(d.target, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(d.target, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  }
  if (d.mipmaps && pixels) {
    const bool bytes = d.target == GL_TEXTURE_2D && d.format == GL_RGBA && d.type == GL_UNSIGNED_BYTE &&
                       (d.internalFormat == GL_RGBA8 || d.internalFormat == GL_SRGB8_ALPHA8);
    if (bytes) {
      // On the CPU: see gfx/MipChain.h.
      const auto levels = mipChain(static_cast<const std::uint8_t*>(pixels), d.width, d.height,
                                   d.internalFormat == GL_SRGB8_ALPHA8);
      for (std::size_t i = 0; i < levels.size(); ++i)
        glTexImage2D(d.target, static_cast<GLint>(i + 1), d.internalFormat, levels[i].width, levels[i].height, 0, d.format,
                     d.type, levels[i].rgba.data());
    } else {
      glGenerateMipmap(d.target);
    }
  }
  GL_CHECK(("Texture " + label_).c_str());
  glBindTexture(d.target, 0);
}

Texture::~Texture() {
  if (id_) glDeleteTextures(1, &id_);
}

Texture::Texture(Texture&& o) noexcept : id_(std::exchange(o.id_, 0)), desc_(o.desc_), label_(std::move(o.label_)) {}

Texture& Texture::operator=(Texture&& o) noexcept {
  if (this != &o) {
    if (id_) glDeleteTextures(1, &id_);
    id_ = std::exchange(o.id_, 0);
    desc_ = o.desc_;
    label_ = std::move(o.label_);
  }
  return *this;
}

void Texture::bind(int unit) const {
  glActiveTexture(GL_TEXTURE0 + unit);
  glBindTexture(desc_.target, id_);
}

void Texture::upload(int x, int y, int layer, int width, int height, const void* pixels) const {
  if (!id_ || width <= 0 || height <= 0) return;
  glBindTexture(desc_.target, id_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  if (desc_.target == GL_TEXTURE_2D_ARRAY)
    glTexSubImage3D(desc_.target, 0, x, y, layer, width, height, 1, desc_.format, desc_.type, pixels);
  else
    glTexSubImage2D(desc_.target, 0, x, y, width, height, desc_.format, desc_.type, pixels);
  GL_CHECK(("Texture::upload " + label_).c_str());
  glBindTexture(desc_.target, 0);
}

}  // namespace gfx
