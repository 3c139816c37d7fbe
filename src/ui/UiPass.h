// Draws the ImGui overlay with Dear ImGui's OpenGL3 backend in its ES 3 / WebGL2 flavour
// ("#version 300 es"). The platform layer owns the GLFW side of ImGui; this is the GL side. It
// draws over the meadow's finished frame, in the window's framebuffer.
// The panel is drawn through its cache (ui/UiCache.h): into a texture only when its draw data
// changed, composited every frame; with legacyPasses straight into the window every frame.
#pragma once

#include "ui/UiCache.h"

#include <cstdint>

namespace ui {

class UiPass {
 public:
  bool create();
  void release();
  void newFrame();
  void fontsChanged();  // the font atlas was rebuilt: upload it again
  // ImGui::Render(), then the panel over the default framebuffer (outWidth x outHeight).
  void render(bool cached, int outWidth, int outHeight);
  // How many times the cached panel was drawn (stats().uiRedraws).
  std::uint64_t redraws() const { return cache_.redraws(); }

 private:
  bool created_ = false;
  bool framed_ = false;        // the backend's device objects exist (made by its first NewFrame)
  bool fontsPending_ = false;  // the font atlas changed: its texture is made again before the next frame
  UiCache cache_;
};

}  // namespace ui
