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
  framed_ = false;
  fontsPending_ = false;
}

void UiPass::fontsChanged() {
  // Only the font texture is made again, before the next frame. (Destroying all of the backend's
  // device objects would also make new vertex and index buffers, which ImGui 1.86's backend then
  // takes for as large as the old ones: uploads past their end, and draws WebGL refuses.)
  fontsPending_ = framed_;
  cache_.fontsChanged();
}

void UiPass::newFrame() {
  if (!created_) return;
  if (fontsPending_) {
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
    fontsPending_ = false;
  }
  ImGui_ImplOpenGL3_NewFrame();  // the first makes the device objects, the font texture among them
  framed_ = true;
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
