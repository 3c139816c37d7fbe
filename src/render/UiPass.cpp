#include "render/UiPass.h"

#include "gfx/Gl.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

namespace render {

bool UiPass::create() {
  if (!created_) created_ = ImGui_ImplOpenGL3_Init("#version 300 es");
  return created_;
}

void UiPass::release() {
  if (created_) ImGui_ImplOpenGL3_Shutdown();
  created_ = false;
}

void UiPass::fontsChanged() {
  // The backend rebuilds its device objects, the font texture among them, at the next frame.
  if (created_) ImGui_ImplOpenGL3_DestroyDeviceObjects();
}

void UiPass::newFrame() {
  if (created_) ImGui_ImplOpenGL3_NewFrame();
}

void UiPass::render() {
  ImGui::Render();
  if (created_) ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace render
