#include "ui/SettingsPanel.h"

#include "scene/Quality.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ui {

namespace {
float g_scale = 1.0f;
}  // namespace

void SettingsPanel::applyStyle(float scale) {
  g_scale = scale;
  ImGuiStyle st;
  ImGui::StyleColorsDark(&st);
  st.WindowRounding = 6.0f;
  st.FrameRounding = 4.0f;
  st.GrabRounding = 4.0f;
  st.WindowBorderSize = 0.0f;
  st.Colors[ImGuiCol_WindowBg].w = 0.82f;
  st.ScaleAllSizes(scale);
  ImGui::GetStyle() = st;
  // The built-in font rasterised at the scaled size: sharp text rather than a magnified atlas.
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  ImFontConfig font;
  font.SizePixels = std::round(13.0f * scale);
  font.OversampleH = font.OversampleV = 1;
  font.PixelSnapH = true;
  io.Fonts->AddFontDefault(&font);
  io.FontGlobalScale = 1.0f;
}

float SettingsPanel::scale() { return g_scale; }

PanelAction SettingsPanel::draw(scene::Settings& s, const PanelView& view) {
  PanelAction action = PanelAction::None;
  // The panel never covers more than about half the window; small windows start with it folded.
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float scale = SettingsPanel::scale();
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSizeConstraints(ImVec2(std::min(220.0f * scale, display.x), 0),
                                      ImVec2(std::max(display.x * 0.5f, 220.0f * scale), display.y - 20));
  ImGui::SetNextWindowSize(ImVec2(std::min(380.0f * scale, display.x * 0.5f), 0), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowCollapsed(display.x < 640.0f || display.y < 400.0f, ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Grass settings")) {
    ImGui::End();
    return action;
  }

  ImGui::Text("%.2f ms/frame (%.0f FPS)", view.frameMs, view.frameMs > 0 ? 1000.0f / view.frameMs : 0.0f);
  if (view.history && view.historyCount > 0) {
    float top = 0.0f;
    for (int i = 0; i < view.historyCount; ++i) top = std::max(top, view.history[i]);
    top = std::max(33.4f, std::ceil(top / 16.7f) * 16.7f);  // whole 60 Hz frames
    char label[48];
    std::snprintf(label, sizeof label, "0..%.0f ms", top);
    ImGui::PlotLines("##frametimes", view.history, view.historyCount, view.historyOffset, label, 0.0f, top,
                     ImVec2(ImGui::GetContentRegionAvail().x, 40.0f * scale));
  }
  ImGui::Text("%llu blades, %llu vertices", static_cast<unsigned long long>(view.bladesDrawn),
              static_cast<unsigned long long>(view.verticesDrawn));
  if (view.gpuTimers) {
    // A pass not measured yet (the timers answer a few frames late) shows a dash.
    char ms[5][16];
    const int order[5] = {0, 1, 2, 4, 3};  // shadow, G-buffer, lighting, post, UI
    for (int i = 0; i < 5; ++i) {
      const float v = view.gpuMs[order[i]];
      if (v < 0.0f) std::snprintf(ms[i], sizeof ms[i], "-");
      else std::snprintf(ms[i], sizeof ms[i], "%.1f", v);
    }
    ImGui::Text("GPU ms: shadow %s  G-buffer %s\n        lighting %s  post %s  UI %s", ms[0], ms[1], ms[2], ms[3], ms[4]);
  }
  if (!view.error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", view.error.c_str());
  const double walked = std::sqrt(view.x * view.x + view.z * view.z);
  ImGui::Text("At x %.0f m, z %.0f m (%.2f km out)%s", view.x, view.z, walked / 1000.0,
              view.endless ? "" : ", in the report's field");
  if (walked > 200.0) {
    ImGui::SameLine();
    if (ImGui::SmallButton("Back to the start")) action = PanelAction::ReturnToStart;
  }
  ImGui::TextDisabled(view.cursorLocked ? "WASD to walk, mouse to look, F frees the cursor"
                                        : "Click the scene (or press F) to walk and look");

  // The quality level (the start-up probe's choice, or the visitor's): one combo over the settings
  // it fixes; 'custom' is listed only while one of them was changed by hand.
  {
    const scene::Quality current = scene::qualityOf(s);
    if (ImGui::BeginCombo("Quality", scene::qualityName(current))) {
      for (const auto& level : scene::qualityLevels()) {
        if (ImGui::Selectable(level.name, level.id == current)) scene::applyQuality(s, level.id);
      }
      if (current == scene::Quality::Custom) ImGui::Selectable("custom", true);
      ImGui::EndCombo();
    }
    if (s.renderScaleAuto)
      ImGui::TextDisabled("Render scale %.2f (auto, holding %.1f ms a frame)", view.sceneScale, s.targetFrameMs);
  }

  if (ImGui::CollapsingHeader("Light", ImGuiTreeNodeFlags_DefaultOpen)) {
    int type = static_cast<int>(s.lightType);
    ImGui::RadioButton("Sun", &type, 0);
    ImGui::SameLine();
    ImGui::RadioButton("Point light", &type, 1);
    s.lightType = static_cast<scene::LightType>(type);
    ImGui::SliderFloat("Pitch", &s.lightPitch, -10.0f, 90.0f, "%.1f deg");
    ImGui::SliderFloat("Yaw", &s.lightYaw, -180.0f, 180.0f, "%.1f deg");
    ImGui::SliderFloat("Intensity", &s.lightIntensity, 0.0f, 20.0f, "%.2f");
    ImGui::ColorEdit3("Colour", &s.lightColor.x);
    if (s.lightType == scene::LightType::Point) {
      ImGui::DragFloat3("Position (x, height, z)", &s.pointLightPosition.x, 0.1f);
      s.pointLightPosition = glm::clamp(s.pointLightPosition, glm::vec3(-1000, 0.2f, -1000), glm::vec3(1000, 100, 1000));
    }
    ImGui::SliderFloat("Ambient occlusion", &s.ambientOcclusion, 0.0f, 1.0f, "%.2f");
    ImGui::ColorEdit3("Sky colour", &s.skyColor.x);
  }
  if (ImGui::CollapsingHeader("Grass", ImGuiTreeNodeFlags_DefaultOpen)) {
    int blades = static_cast<int>(s.bladeCount);
    if (ImGui::SliderInt("Blades", &blades, 0, static_cast<int>(scene::kMaxBlades), "%d",
                         ImGuiSliderFlags_Logarithmic))
      s.bladeCount = std::clamp<std::int64_t>(blades, 0, scene::kMaxBlades);
    ImGui::SliderFloat("Wind direction", &s.windDirection, -180.0f, 180.0f, "%.0f deg");
    ImGui::SliderFloat("Wind speed", &s.windSpeed, 0.0f, 20.0f, "%.1f m/s");
    // The meadow is endless; the blades are counted per square of this side (the density), and
    // reference mode draws a field of this size.
    if (ImGui::SliderFloat("Per square of", &s.terrainSize, scene::kMinTerrainSize, scene::kMaxTerrainSize, "%.0f m",
                           ImGuiSliderFlags_Logarithmic))
      s.terrainSize = std::clamp(s.terrainSize, scene::kMinTerrainSize, scene::kMaxTerrainSize);
    ImGui::Checkbox("Trampling (blades bend away from your feet)", &s.trampling);
    ImGui::SliderFloat("Clumping", &s.clumping, 0.0f, 1.0f, "%.2f");
    ImGui::SliderFloat("Flowers", &s.flowers, 0.0f, 1.0f, "%.2f");
    ImGui::SliderFloat("Colour variation", &s.colorVariation, 0.0f, 1.0f, "%.2f");
    ImGui::Checkbox("Reference mode (the report's finite field)", &s.reference);
    int seed = static_cast<int>(s.seed);
    if (ImGui::InputInt("Seed", &seed)) s.seed = std::clamp<std::int64_t>(seed, 0, scene::kMaxSeed);
  }
  if (ImGui::CollapsingHeader("Shadows and camera", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::Checkbox("Shadow map", &s.shadows);
    int size = static_cast<int>(s.shadowMapSize);
    if (ImGui::SliderInt("Shadow map size", &size, 256, 4096)) s.shadowMapSize = std::clamp(size, 256, 4096);
    int cascades = static_cast<int>(s.shadowCascades);
    if (ImGui::SliderInt("Sun shadow cascades", &cascades, 1, 4)) s.shadowCascades = std::clamp(cascades, 1, 4);
    ImGui::Checkbox("Tint cascades", &s.shadowDebug);
    ImGui::Checkbox("Contact shadows (blades on each other)", &s.contactShadows);
    ImGui::SliderFloat("Mouse sensitivity", &s.mouseSensitivity, 0.01f, 2.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
  }
  if (ImGui::CollapsingHeader("Image", ImGuiTreeNodeFlags_DefaultOpen)) {
    int aa = static_cast<int>(s.antiAliasing);
    ImGui::Combo("Anti-aliasing", &aa, "off\0FXAA\0TAA\0");
    s.antiAliasing = static_cast<scene::AntiAliasing>(std::clamp(aa, 0, 2));
    ImGui::Checkbox("Soft blade edges (dithered)", &s.bladeTransparency);
    // Auto: the scale follows the frame time (the slider then shows the current scale); dragging the
    // slider fixes it again.
    if (ImGui::Checkbox("Auto render scale", &s.renderScaleAuto) && !s.renderScaleAuto)
      s.renderScale = std::clamp(view.sceneScale, scene::kMinRenderScale, scene::kMaxRenderScale);
    float shown = s.renderScaleAuto ? view.sceneScale : s.renderScale;
    if (ImGui::SliderFloat("Render scale", &shown, scene::kMinRenderScale, scene::kMaxRenderScale,
                           s.renderScaleAuto ? "%.2f (auto)" : "%.2f")) {
      s.renderScale = std::clamp(shown, scene::kMinRenderScale, scene::kMaxRenderScale);
      s.renderScaleAuto = false;
    }
    if (s.renderScaleAuto)
      ImGui::SliderFloat("Target frame time", &s.targetFrameMs, scene::kMinTargetFrameMs, 100.0f, "%.1f ms",
                         ImGuiSliderFlags_Logarithmic);
  }
  if (ImGui::Button("Reset to defaults")) action = PanelAction::Reset;
  ImGui::TextDisabled("%s", view.renderer.c_str());
  ImGui::End();
  return action;
}

}  // namespace ui
