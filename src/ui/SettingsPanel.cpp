#include "ui/SettingsPanel.h"

#include <grass/Meadow.h>

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace ui {

namespace {
float g_scale = 1.0f;
bool g_touch = false;
// Fingers: text 1.35x the mouse's, and every hit target at least about 9 mm (ImGui's frames,
// grabs, scrollbars, spacing) plus an invisible margin around each (TouchExtraPadding).
constexpr float kTouchTextScale = 1.35f;
}  // namespace

void SettingsPanel::applyStyle(float scale, bool touch) {
  g_scale = scale;
  g_touch = touch;
  const float text = touch ? kTouchTextScale : 1.0f;
  ImGuiStyle st;
  ImGui::StyleColorsDark(&st);
  st.WindowRounding = 6.0f;
  st.FrameRounding = 4.0f;
  st.GrabRounding = 4.0f;
  st.WindowBorderSize = 0.0f;
  st.Colors[ImGuiCol_WindowBg].w = 0.82f;
  if (touch) {
    st.FramePadding = ImVec2(10.0f, 9.0f);
    st.ItemSpacing = ImVec2(10.0f, 9.0f);
    st.ItemInnerSpacing = ImVec2(8.0f, 6.0f);
    st.GrabMinSize = 22.0f;
    st.ScrollbarSize = 22.0f;
    st.TouchExtraPadding = ImVec2(3.0f, 3.0f);
  }
  st.ScaleAllSizes(scale * text);
  ImGui::GetStyle() = st;
  // The built-in font rasterised at the scaled size: sharp text rather than a magnified atlas.
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  ImFontConfig font;
  font.SizePixels = std::round(13.0f * scale * text);
  font.OversampleH = font.OversampleV = 1;
  font.PixelSnapH = true;
  io.Fonts->AddFontDefault(&font);
  io.FontGlobalScale = 1.0f;
}

float SettingsPanel::scale() { return g_scale; }

std::vector<PanelItem> SettingsPanel::windows() {
  std::vector<PanelItem> out;
  if (ImGuiContext* ctx = ImGui::GetCurrentContext()) {
    for (ImGuiWindow* w : ctx->Windows) {
      if (!w->Active || w->Hidden) continue;  // Active: begun in the last frame
      const ImRect r = w->Rect();
      out.push_back({w->Name, r.Min.x, r.Min.y, r.Max.x, r.Max.y});
    }
  }
  return out;
}

bool SettingsPanel::covers(float x, float y) {
  if (!ImGui::GetCurrentContext()) return false;
  if (ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) return true;
  for (const PanelItem& w : windows())
    if (x >= w.x0 && x < w.x1 && y >= w.y0 && y < w.y1) return true;
  return false;
}

PanelAction SettingsPanel::draw(grass::Settings& s, PaintTool& paint, const PanelView& view) {
  PanelAction action = PanelAction::None;
  items_.clear();
  // The last item's rectangle, under a label of its own (what automation looks for).
  auto note = [this](const char* label) {
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    items_.push_back({label, a.x, a.y, b.x, b.y});
  };
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float scale = SettingsPanel::scale();
  if (!foldDecided_) {
    folded_ = g_touch || display.x < 640.0f * scale || display.y < 400.0f * scale;
    foldDecided_ = true;
  }
  const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing;
  if (folded_) {
    ImGui::SetNextWindowPos(ImVec2(10.0f * scale, 10.0f * scale), ImGuiCond_Always);
    ImGui::Begin("Settings##folded", nullptr, fixed);
    if (ImGui::Button("Settings")) folded_ = false;
    note("Settings");
    ImGui::End();
    return action;
  }
  // The panel covers at most about half a wide window; on a narrow one (a phone held upright) it
  // may take the width, as the visitor opened it to use it.
  const bool narrow = display.x < 700.0f * scale;
  const float widest = narrow ? display.x - 20.0f * scale : std::max(display.x * 0.5f, 220.0f * scale);
  ImGui::SetNextWindowPos(ImVec2(10.0f * scale, 10.0f * scale), ImGuiCond_Appearing);
  ImGui::SetNextWindowSizeConstraints(ImVec2(std::min(220.0f * scale, display.x), 0),
                                      ImVec2(std::max(widest, 100.0f), std::max(display.y - 20.0f * scale, 100.0f)));
  ImGui::SetNextWindowSize(ImVec2(std::min(380.0f * scale * (g_touch ? kTouchTextScale : 1.0f), widest), 0),
                           ImGuiCond_Appearing);
  bool open = true;
  const bool drawn = ImGui::Begin("Grass settings", &open, ImGuiWindowFlags_NoCollapse);
  {
    // The title bar's close button (ImGui draws it FontSize wide, FramePadding in from the right).
    const ImGuiStyle& st = ImGui::GetStyle();
    const ImVec2 pos = ImGui::GetWindowPos();
    const float right = pos.x + ImGui::GetWindowWidth() - st.FramePadding.x;
    items_.push_back({"Close", right - ImGui::GetFontSize(), pos.y + st.FramePadding.y, right,
                      pos.y + st.FramePadding.y + ImGui::GetFontSize()});
  }
  if (!open) folded_ = true;
  if (!drawn) {
    ImGui::End();
    return action;
  }
  // Controls leave room for their labels at any width (ImGui's default gives them a fixed share of
  // the window, which cuts labels off in a narrow one).
  ImGui::PushItemWidth(-(ImGui::CalcTextSize("Ambient occlusion").x + ImGui::GetStyle().ItemInnerSpacing.x));
  auto hint = [](const char* text) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("%s", text);
    ImGui::PopStyleColor();
  };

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
    // A pass not measured yet (the timers answer a few frames late) shows a dash. Each figure takes
    // the same width (the font is monospaced), so the line wraps alike whatever the timers say and
    // the panel below it does not jump when they first answer.
    char ms[4][16];
    for (int i = 0; i < 4; ++i) {
      const float v = view.gpuMs[i];
      if (v < 0.0f) std::snprintf(ms[i], sizeof ms[i], "%5s", "-");
      else std::snprintf(ms[i], sizeof ms[i], "%5.1f", std::min(v, 999.9f));
    }
    // As many passes a line as the panel's width holds (a phone's takes three lines), each whole.
    static const char* const names[4] = {"shadow", "G-buffer", "lighting", "post"};
    ImGui::TextUnformatted("GPU ms:");
    for (int i = 0; i < 4; ++i) {
      char item[96];
      std::snprintf(item, sizeof item, "%s %s", names[i], ms[i]);
      ImGui::SameLine();
      if (ImGui::GetContentRegionAvail().x < ImGui::CalcTextSize(item).x) ImGui::NewLine();
      ImGui::TextUnformatted(item);
    }
  }
  if (!view.error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "%s", view.error.c_str());
  const double walked = std::sqrt(view.x * view.x + view.z * view.z);
  ImGui::Text("At x %.0f m, z %.0f m (%.2f km out)%s", view.x, view.z, walked / 1000.0,
              view.endless ? "" : ", in the report's field");
  if (walked > 200.0) {
    ImGui::SameLine();
    if (ImGui::SmallButton("Back to the start")) action = PanelAction::ReturnToStart;
  }
  if (paint.mode != PaintMode::Off)
    // As short as the other hints: switching the tool on moves nothing in the panel.
    hint(view.touch ? "One finger paints; another walks or looks" : "Drag over the ground to paint, WASD to walk");
  else if (view.touch)
    hint("Left thumb: walk (push to the rim to run); drag elsewhere: look");
  else
    hint(view.cursorLocked ? "WASD to walk, mouse to look, F frees the cursor"
                           : "Click the scene (or press F) to walk and look");
  if (view.gamepad) hint("Gamepad: left stick walks, right stick looks, LB/RB runs");

  // The quality level (the start-up probe's choice, or the visitor's): one combo over the settings
  // it fixes; 'custom' is listed only while one of them was changed by hand.
  {
    const std::string current = grass::qualityOf(s);
    if (ImGui::BeginCombo("Quality", current.c_str())) {
      for (const std::string& level : grass::qualityNames()) {
        if (level == "custom") continue;
        if (ImGui::Selectable(level.c_str(), level == current)) grass::applyQuality(s, level);
      }
      if (current == "custom") ImGui::Selectable("custom", true);
      ImGui::EndCombo();
    }
    if (s.renderScaleAuto)
      ImGui::TextDisabled("Render scale %.2f (auto, holding %.1f ms a frame)", view.sceneScale, s.targetFrameMs);
  }

  // The paint tool: a drag over the scene paints the grass map instead of turning the view.
  const bool paintOpen = ImGui::CollapsingHeader("Paint grass");
  note("Paint grass");
  if (paintOpen) {
    int mode = static_cast<int>(paint.mode);
    ImGui::RadioButton("Off", &mode, 0);
    note("Off");
    ImGui::SameLine();
    ImGui::RadioButton("Grass in", &mode, 1);
    note("Grass in");
    ImGui::SameLine();
    ImGui::RadioButton("Grass out", &mode, 2);
    note("Grass out");
    paint.mode = static_cast<PaintMode>(std::clamp(mode, 0, 2));
    if (ImGui::SliderFloat("Brush radius", &paint.radius, kMinBrushRadius, kMaxBrushRadius, "%.1f m",
                           ImGuiSliderFlags_Logarithmic))
      paint.radius = std::clamp(paint.radius, kMinBrushRadius, kMaxBrushRadius);
    note("Brush radius");
    if (ImGui::SliderFloat("Grass in density", &paint.density, 0.05f, 1.0f, "%.2f"))
      paint.density = std::clamp(paint.density, 0.05f, 1.0f);
    note("Grass in density");
    // One line either way, so that the button below stays where it was.
    if (paint.mode == PaintMode::Off) hint("Choose Grass in or out, then drag over the ground");
    else hint("The ring on the ground shows the brush");
    ImGui::BeginDisabled(!view.grassMap);
    if (ImGui::Button("Download grass map")) action = PanelAction::DownloadGrassMap;
    ImGui::EndDisabled();
    note("Download grass map");
    if (!view.grassMap) hint("Paint some grass in or out (or load a grass map) to download it as a PNG");
    if (!view.paintMessage.empty()) {
      if (view.paintMessageError) {
        ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.4f, 0.3f, 1));
        ImGui::TextWrapped("%s", view.paintMessage.c_str());
        ImGui::PopStyleColor();
      } else {
        hint(view.paintMessage.c_str());
      }
    }
  }
  if (ImGui::CollapsingHeader("Light", ImGuiTreeNodeFlags_DefaultOpen)) {
    int type = static_cast<int>(s.lightType);
    ImGui::RadioButton("Sun", &type, 0);
    ImGui::SameLine();
    ImGui::RadioButton("Point light", &type, 1);
    s.lightType = static_cast<grass::LightType>(type);
    // The clock and the latitude place the sun on the day's path; pitch and yaw move it by hand.
    const int minutes = static_cast<int>(std::lround(s.timeOfDay * 60.0f)) % (24 * 60);
    char clock[32];
    std::snprintf(clock, sizeof clock, "%02d:%02d", minutes / 60, minutes % 60);
    if (ImGui::SliderFloat("Time of day", &s.timeOfDay, 0.0f, 24.0f, clock)) {
      s.timeOfDay = std::clamp(s.timeOfDay, 0.0f, 24.0f);
      grass::placeSunOnPath(s);
    }
    note("Time of day");
    if (ImGui::SliderFloat("Latitude", &s.latitude, -89.0f, 89.0f, "%.1f deg")) {
      s.latitude = std::clamp(s.latitude, -89.0f, 89.0f);
      grass::placeSunOnPath(s);
    }
    // The day of the year moves the sun's path (its declination) and the season.
    int day = static_cast<int>(s.dayOfYear);
    if (ImGui::SliderInt("Day of year", &day, 1, 365, grass::dateOfDay(day).c_str())) {
      s.dayOfYear = std::clamp(day, 1, 365);
      grass::placeSunOnPath(s);
    }
    const grass::Daylight light = grass::daylightOf(s);
    if (light.polarDay) ImGui::TextDisabled("The sun does not set (polar day)");
    else if (light.polarNight) ImGui::TextDisabled("The sun does not rise (polar night)");
    else {
      const auto hm = [](float h) {
        const int m = static_cast<int>(std::lround(h * 60.0f));
        char t[8];
        std::snprintf(t, sizeof t, "%02d:%02d", m / 60 % 24, m % 60);
        return std::string(t);
      };
      ImGui::TextDisabled("Sunrise %s, sunset %s (solar time)", hm(light.sunrise).c_str(), hm(light.sunset).c_str());
    }
    ImGui::SliderFloat("Day speed", &s.daySpeed, 0.0f, grass::kMaxDaySpeed, "%.2f h/min", ImGuiSliderFlags_Logarithmic);
    s.daySpeed = std::clamp(s.daySpeed, 0.0f, grass::kMaxDaySpeed);
    ImGui::SliderFloat("Pitch", &s.lightPitch, -90.0f, 90.0f, "%.1f deg");
    note("Pitch");
    ImGui::SliderFloat("Yaw", &s.lightYaw, -180.0f, 180.0f, "%.1f deg");
    note("Yaw");
    ImGui::SliderFloat("Intensity", &s.lightIntensity, 0.0f, 20.0f, "%.2f");
    note("Intensity");
    ImGui::ColorEdit3("Colour", &s.lightColor.x);
    if (s.lightType == grass::LightType::Point) {
      ImGui::DragFloat3("Position (x, height, z)", &s.pointLightPosition.x, 0.1f);
      s.pointLightPosition = {std::clamp(s.pointLightPosition.x, -1000.0f, 1000.0f), std::clamp(s.pointLightPosition.y, 0.2f, 100.0f),
                            std::clamp(s.pointLightPosition.z, -1000.0f, 1000.0f)};
    }
    ImGui::SliderFloat("Ambient occlusion", &s.ambientOcclusion, 0.0f, 1.0f, "%.2f");
    ImGui::ColorEdit3("Sky colour", &s.skyColor.x);
  }
  if (ImGui::CollapsingHeader("Weather", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::SliderFloat("Cloud cover", &s.cloudCover, 0.0f, 1.0f, "%.2f");
    ImGui::SliderFloat("Fog", &s.fog, 0.0f, 1.0f, "%.2f");
    ImGui::SliderFloat("Rain", &s.rain, 0.0f, 1.0f, "%.2f");
    // The meadow wets in the rain and dries after it, on the clock: shown while it is wet.
    if (s.rain > 0.0f || view.wetness >= 0.005f) ImGui::TextDisabled("The meadow is %.0f %% wet", view.wetness * 100.0f);
    // Water over the ground below a level (metres above sea level; the hills lie within +-9.5 m).
    ImGui::Checkbox("Water", &s.water);
    note("Water");
    if (s.water) {
      ImGui::SameLine();
      ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x * 0.6f);
      if (ImGui::DragFloat("Level", &s.waterLevel, 0.1f, -grass::kMaxLandHeight, grass::kMaxLandHeight, "%.1f m"))
        s.waterLevel = std::clamp(s.waterLevel, -grass::kMaxLandHeight, grass::kMaxLandHeight);
      note("Water level");
    }
  }
  if (ImGui::CollapsingHeader("Grass", ImGuiTreeNodeFlags_DefaultOpen)) {
    int blades = static_cast<int>(s.bladeCount);
    if (ImGui::SliderInt("Blades", &blades, 0, static_cast<int>(grass::kMaxBlades), "%d",
                         ImGuiSliderFlags_Logarithmic))
      s.bladeCount = std::clamp<std::int64_t>(blades, 0, grass::kMaxBlades);
    ImGui::SliderFloat("Wind direction", &s.windDirection, -180.0f, 180.0f, "%.0f deg");
    ImGui::SliderFloat("Wind speed", &s.windSpeed, 0.0f, 20.0f, "%.1f m/s");
    ImGui::SliderFloat("Gustiness", &s.gustiness, 0.0f, 1.0f, "%.2f");
    // The meadow is endless; the blades are counted per square of this side (the density), and
    // reference mode draws a field of this size.
    if (ImGui::SliderFloat("Per square of", &s.terrainSize, grass::kMinTerrainSize, grass::kMaxTerrainSize, "%.0f m",
                           ImGuiSliderFlags_Logarithmic))
      s.terrainSize = std::clamp(s.terrainSize, grass::kMinTerrainSize, grass::kMaxTerrainSize);
    ImGui::Checkbox("Trampling (blades bend away from your feet)", &s.trampling);
    ImGui::SliderFloat("Clumping", &s.clumping, 0.0f, 1.0f, "%.2f");
    ImGui::SliderFloat("Flowers", &s.flowers, 0.0f, 1.0f, "%.2f");
    ImGui::SliderFloat("Colour variation", &s.colorVariation, 0.0f, 1.0f, "%.2f");
    ImGui::SliderFloat("Ground cover", &s.groundCover, 0.0f, 1.0f, "%.2f");
    ImGui::Checkbox("Reference mode (the report's finite field)", &s.reference);
    int seed = static_cast<int>(s.seed);
    if (ImGui::InputInt("Seed", &seed)) s.seed = std::clamp<std::int64_t>(seed, 0, grass::kMaxSeed);
  }
  if (ImGui::CollapsingHeader("Shadows and camera", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::Checkbox("Shadow map", &s.shadows);
    note("Shadow map");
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
    s.antiAliasing = static_cast<grass::AntiAliasing>(std::clamp(aa, 0, 2));
    ImGui::Checkbox("Soft blade edges (dithered)", &s.bladeTransparency);
    // Auto: the scale follows the frame time (the slider then shows the current scale); dragging the
    // slider fixes it again.
    if (ImGui::Checkbox("Auto render scale", &s.renderScaleAuto) && !s.renderScaleAuto)
      s.renderScale = std::clamp(view.sceneScale, grass::kMinRenderScale, grass::kMaxRenderScale);
    float shown = s.renderScaleAuto ? view.sceneScale : s.renderScale;
    if (ImGui::SliderFloat("Render scale", &shown, grass::kMinRenderScale, grass::kMaxRenderScale,
                           s.renderScaleAuto ? "%.2f (auto)" : "%.2f")) {
      s.renderScale = std::clamp(shown, grass::kMinRenderScale, grass::kMaxRenderScale);
      s.renderScaleAuto = false;
    }
    if (s.renderScaleAuto)
      ImGui::SliderFloat("Target frame time", &s.targetFrameMs, grass::kMinTargetFrameMs, 100.0f, "%.1f ms",
                         ImGuiSliderFlags_Logarithmic);
  }
  if (ImGui::Button("Reset to defaults")) action = PanelAction::Reset;
  note("Reset to defaults");
  hint(view.renderer.c_str());
  ImGui::PopItemWidth();
  ImGui::End();
  return action;
}

void SettingsPanel::drawBrush(const BrushOutline& brush) {
  if (!ImGui::GetCurrentContext()) return;
  ImDrawList* list = ImGui::GetBackgroundDrawList();
  const float k = scale();
  // Green where it grows grass, amber where it takes grass away; a dark edge under each line keeps
  // it visible over sunlit grass and over sky.
  const ImU32 colour = brush.mode == PaintMode::GrassIn ? IM_COL32(140, 255, 140, 235) : IM_COL32(255, 180, 70, 235);
  const ImU32 shade = IM_COL32(0, 0, 0, 150);
  auto stroke = [&](const std::vector<std::vector<PanelPoint>>& runs, bool closed, float width) {
    for (const auto& run : runs) {
      if (run.size() < 2) continue;
      std::vector<ImVec2> pts;
      pts.reserve(run.size());
      for (const PanelPoint& p : run) pts.push_back(ImVec2(p.x, p.y));
      const ImDrawFlags flags = closed ? ImDrawFlags_Closed : ImDrawFlags_None;
      list->AddPolyline(pts.data(), static_cast<int>(pts.size()), shade, flags, (width + 2.0f) * k);
      list->AddPolyline(pts.data(), static_cast<int>(pts.size()), colour, flags, width * k);
    }
  };
  stroke(brush.rim, brush.rimClosed, 2.0f);
  stroke(brush.core, brush.coreClosed, 1.0f);
  if (brush.centreShown) {
    const ImVec2 c(brush.centre.x, brush.centre.y);
    list->AddCircleFilled(c, 3.5f * k, shade);
    list->AddCircleFilled(c, 2.0f * k, colour);
  }
}

}  // namespace ui
