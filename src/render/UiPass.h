// Draws the ImGui overlay with Dear ImGui's OpenGL3 backend in its ES 3 / WebGL2 flavour
// ("#version 300 es"). The platform layer owns the GLFW side of ImGui; this is the GL side.
// The panel is drawn through its cache (render/UiCache.h): into a texture only when its draw data
// changed, composited every frame; with legacyPasses straight into the window every frame.
#pragma once

#include "render/UiCache.h"
#include "scene/Settings.h"

#include <cstdint>

namespace render {

class UiPass {
 public:
  bool create();
  void release();
  void newFrame();
  void fontsChanged();  // the font atlas was rebuilt: upload it again
  // ImGui::Render(), then the panel over the default framebuffer (outWidth x outHeight).
  void render(bool cached, int outWidth, int outHeight);
  // Adds the programs a frame with these settings draws with (ImGui's own are its backend's).
  void listPrograms(const scene::Settings& s, gfx::ProgramList& out) const {
    if (s.ui && !s.legacyPasses) out.push_back(&cache_.program());
  }
  // How many times the cached panel was drawn (stats().uiRedraws).
  std::uint64_t redraws() const { return cache_.redraws(); }

 private:
  bool created_ = false;
  UiCache cache_;
};

}  // namespace render
