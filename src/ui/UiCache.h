// The settings panel's picture, cached. ImGui rebuilds its draw lists every frame, but they only
// change when the panel does (a hover, a click, a new figure in the readout), and drawing them costs
// a software GPU tens of milliseconds (hundreds of small scissored draws). So the draw data is
// fingerprinted (a hash of its vertices, indices, commands, display size and font atlas) and drawn
// into an RGBA8 texture at the output size only when the fingerprint changes; every frame the texture
// is composited over the picture within the panel's rectangle, premultiplied. ImGui's blending into a
// transparent target (colour SRC_ALPHA / ONE_MINUS_SRC_ALPHA, alpha ONE / ONE_MINUS_SRC_ALPHA) leaves
// premultiplied colour and coverage, so compositing with ONE / ONE_MINUS_SRC_ALPHA gives what drawing
// it straight into the window gives, up to 8-bit rounding.
// The panel is the program's, not the meadow's: this speaks GL directly (a texture, a framebuffer
// and a two-line program), after the meadow has drawn the frame.
#pragma once

#include <GLES3/gl3.h>

#include <cstdint>
#include <string>

struct ImDrawData;

namespace ui {

class UiCache {
 public:
  bool create(std::string& error);
  void release();
  // The context was lost: forgets the GL names without deleting them.
  void forget();
  // The font atlas was rebuilt: the next frame redraws, whatever its draw data.
  void fontsChanged() { ++fontGeneration_; }
  // True when `data` differs from what the texture holds (or the texture is missing or too small);
  // also finds the panel's rectangle.
  bool changed(const ImDrawData& data);
  // Clears the texture and binds it for drawing; ImGui's backend draws into it between these two.
  void beginRedraw(int outWidth, int outHeight);
  void endRedraw();
  // Draws the texture over the window's framebuffer within the panel's rectangle.
  void composite(int outWidth, int outHeight) const;
  // How many times the texture was redrawn since create() (stats().uiRedraws).
  std::uint64_t redraws() const { return redraws_; }

 private:
  bool resize(int width, int height);

  GLuint program_ = 0, vertexArray_ = 0, texture_ = 0, fbo_ = 0;
  GLint panelUniform_ = -1;
  int width_ = 0, height_ = 0;
  std::uint64_t fingerprint_ = 0;
  bool valid_ = false;
  std::uint64_t fontGeneration_ = 0;
  std::uint64_t redraws_ = 0;
  // The panel's pixels, in framebuffer coordinates (y up): x0, y0 inclusive, x1, y1 exclusive.
  int rect_[4] = {0, 0, 0, 0};
  int pendingRect_[4] = {0, 0, 0, 0};
};

}  // namespace ui
