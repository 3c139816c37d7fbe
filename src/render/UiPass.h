// Draws the ImGui overlay with Dear ImGui's OpenGL3 backend in its ES 3 / WebGL2 flavour
// ("#version 300 es"). The platform layer owns the GLFW side of ImGui; this is the GL side.
#pragma once

namespace render {

class UiPass {
 public:
  bool create();
  void release();
  void newFrame();
  void fontsChanged();  // the font atlas was rebuilt: upload it again
  void render();  // ImGui::Render() and draw into the bound (default) framebuffer

 private:
  bool created_ = false;
};

}  // namespace render
