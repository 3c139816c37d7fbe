#include "ui/UiPass.h"

#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <cstdio>
#include <string>

namespace ui {

bool UiPass::create() {
  if (!created_) created_ = ImGui_ImplOpenGL3_Init("#version 300 es");
  std::string error;
  if (created_ && !cache_.create(error)) {
    std::fprintf(stderr, "[ui] %s\n", error.c_str());
    ImGui_ImplOpenGL3_Shutdown();
    created_ = false;
  }
  return created_;
}

void UiPass::release() {
  cache_.release();
  if (created_) ImGui_ImplOpenGL3_Shutdown();
  created_ = false;
}

void UiPass::fontsChanged() {
  // The backend rebuilds its device objects, the font texture among them, at the next frame.
  if (created_) ImGui_ImplOpenGL3_DestroyDeviceObjects();
  cache_.fontsChanged();
}

void UiPass::newFrame() {
  if (created_) ImGui_ImplOpenGL3_NewFrame();
}

void UiPass::render(bool cached, int outWidth, int outHeight) {
  ImGui::Render();
  if (!created_) return;
  ImDrawData* data = ImGui::GetDrawData();
  if (!cached) {
    ImGui_ImplOpenGL3_RenderDrawData(data);
    return;
  }
  if (cache_.changed(*data)) {
    cache_.beginRedraw(outWidth, outHeight);
    ImGui_ImplOpenGL3_RenderDrawData(data);
    cache_.endRedraw();
  }
  cache_.composite(outWidth, outHeight);
}

}  // namespace ui
