// A GL framebuffer object: move-only RAII, labelled. Attachments are textures owned elsewhere;
// check() verifies completeness and reports the status with the framebuffer's label.
#pragma once

#include "gfx/Buffer.h"
#include "gfx/Gl.h"
#include "gfx/Texture.h"

#include <string>
#include <vector>

namespace gfx {

class Framebuffer {
 public:
  explicit Framebuffer(NoCreateT) {}
  explicit Framebuffer(std::string label);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;
  Framebuffer(Framebuffer&& o) noexcept;
  Framebuffer& operator=(Framebuffer&& o) noexcept;

  // Attach a 2D texture (or one face of a cube map: faceTarget = GL_TEXTURE_CUBE_MAP_POSITIVE_X + i).
  void attachColor(int index, const Texture& tex, GLenum faceTarget = GL_TEXTURE_2D);
  void attachDepth(const Texture& tex, GLenum faceTarget = GL_TEXTURE_2D);
  // Attach one layer of a 2D array texture as the depth target.
  void attachDepthLayer(const Texture& tex, int layer);
  // Sets glDrawBuffers to the attached colour targets (GL_NONE for depth-only).
  void setDrawBuffers(int colorCount);
  // True when complete; otherwise prints "framebuffer '<label>' incomplete: <status>" and stores it.
  bool check();
  const std::string& error() const { return error_; }

  void bind() const { glBindFramebuffer(GL_FRAMEBUFFER, id_); }
  // The framebuffer the frame's picture goes to: the window's (0) or the embedding program's
  // (grass::Target::framebuffer). Every pass that writes the output binds it through bindDefault().
  static void setOutput(GLuint framebuffer) { output_ = framebuffer; }
  static GLuint output() { return output_; }
  static void bindDefault() { glBindFramebuffer(GL_FRAMEBUFFER, output_); }
  GLuint id() const { return id_; }
  const std::string& label() const { return label_; }

 private:
  static inline GLuint output_ = 0;
  GLuint id_ = 0;
  std::string label_;
  std::string error_;
};

}  // namespace gfx
