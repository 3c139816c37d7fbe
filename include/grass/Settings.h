// grass/Settings.h: every setting of the meadow, as plain data with default member initialisers,
// and the one parser that reads them from "name=value" pairs (the page's URL, <grass-meadow>'s
// attributes, the desktop program's --set). A default-constructed Settings is the meadow the
// project's page shows; change fields directly or through setSetting()/applySettings(), which check
// and clamp. docs/EMBEDDING.md lists every name with its range. Part of the library's public API.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace grass {

// Three floats: a colour (r, g, b in 0..1, sRGB) or a position (x, y, z in metres).
struct Float3 {
  float x = 0.0f, y = 0.0f, z = 0.0f;
  bool operator==(const Float3& o) const { return x == o.x && y == o.y && z == o.z; }
  bool operator!=(const Float3& o) const { return !(*this == o); }
};

// Two floats: a range (min, max) or a point on the ground (x, z), in metres.
struct Float2 {
  float x = 0.0f, y = 0.0f;
  bool operator==(const Float2& o) const { return x == o.x && y == o.y; }
  bool operator!=(const Float2& o) const { return !(*this == o); }
};

enum class LightType : int { Sun = 0, Point = 1 };
// How a heightmap PNG encodes its heights (docs/EMBEDDING.md, "Your own land"): Auto tells by the
// PNG's type (16-bit grey: Gray16; 8-bit grey: 256 levels, with a warning; 8-bit colour:
// Terrain-RGB or Terrarium by its red channel, with a warning).
enum class HeightmapFormat : int { Auto = 0, Gray16 = 1, TerrainRgb = 2, Terrarium = 3 };
// What lies past a heightmap's edge: the procedural hills, blended in over a margin, or the edge's
// own height carried on.
enum class HeightmapEdge : int { Hills = 0, Flat = 1 };
// Post-process anti-aliasing of the lit picture (WebGL2 cannot sample multisampled targets).
enum class AntiAliasing : int { Off = 0, Fxaa = 1, Taa = 2 };
// The quality levels (scene/Quality.h), cheapest first; Custom: one of their settings set by hand.
enum class Quality : int { Low = 0, Medium = 1, High = 2, Ultra = 3, Custom = 4 };

struct Settings {
  // Light (the report's menu).
  // The sun's direction. timeOfDay and latitude place it on the day's path (scene/Sky.h) by setting
  // these two; set directly they move the sun off the path until the clock moves it again. The
  // defaults are the path's at the default time and latitude.
  float lightPitch = 31.8166580f;                // degrees above the horizon (below it: night)
  float lightYaw = -36.0446587f;                 // degrees, azimuth from south (-Z) towards west (+X)
  float lightIntensity = 3.2f;                   // multiplier of the light colour
  Float3 lightColor{1.0f, 1.0f, 1.0f};           // the sun above the air (#rrggbb); the air colours it
  float ambientOcclusion = 0.75f;                // 0..1: strength of the AO-scaled indirect light
  std::int64_t bladeCount = 250000;
  Float3 skyColor{0.45f, 0.64f, 0.90f};
  float mouseSensitivity = 0.12f;                // degrees per pixel
  bool shadows = true;
  // Beyond the report.
  float windDirection = 30.0f;                   // degrees, direction the wind blows towards
  float windSpeed = 3.0f;                        // m/s
  std::int64_t seed = 1337;
  LightType lightType = LightType::Sun;
  Float3 pointLightPosition{0.0f, 2.5f, -6.0f};     // x, height above the ground, z (metres)
  std::int64_t shadowMapSize = 2048;             // texels per side of each shadow map (face)
  bool ui = true;                                // show the settings panel
  // The day and the year (scene/Sky.h): the sun's path, the day passing, the season; the weather.
  float timeOfDay = 10.0f;                       // hours, local solar time, 0..24
  float latitude = 52.5f;                        // degrees north (negative: south)
  std::int64_t dayOfYear = 80;                   // 1..365: the sun's declination and the season (80: the March equinox)
  float daySpeed = 0.0f;                         // hours of the day per minute (0: the clock stands)
  float cloudCover = 0.35f;                      // 0..1: the share of the sky the cloud layer covers
  float gustiness = 0.6f;                        // 0..1: how much the wind comes in travelling gusts
  float fog = 0.0f;                              // 0..1: height fog pooling in the valleys (0: none)
  float rain = 0.0f;                             // 0..1: rain (the sky closes over, streaks fall, the meadow gets wet)
  // Scale.
  float terrainSize = 100.0f;                    // side of the square field, metres
  bool reference = false;                        // draw like the report (per-blade buffer, no culling/LOD)
  bool multiDraw = true;                         // batch tile draws with WEBGL_multi_draw where available
  bool bladeCache = true;                        // compute each blade's placement and look once (render/BladeCache.h)
  // Image quality.
  AntiAliasing antiAliasing = AntiAliasing::Fxaa;
  bool bladeTransparency = true;                 // dithered (screen-door) soft blade edges, tips and far fades
  float renderScale = 1.0f;                      // scene resolution / output resolution
  bool renderScaleAuto = false;                  // renderScale=auto: the scale follows the frame time
                                                 // (scene/AutoScale.h), within the quality level's range
  float targetFrameMs = 1000.0f / 60.0f;         // the frame time renderScale=auto holds
  // Sun shadow cascades and grass that reacts to the walker.
  std::int64_t shadowCascades = 1;               // 1..4 sun shadow maps along the view (1 = one map; see
                                                 // docs/BENCHMARKS.md for why one is the default on llvmpipe)
  bool shadowDebug = false;                      // tint each cascade in the lit picture
  bool trampling = true;                         // blades near the camera's feet bend away, spring back
  // The meadow's look (scene/Clumps.h).
  float clumping = 0.7f;                         // 0..1: how strongly blades gather in tufts that share facing, lean, height, hue
  float flowers = 0.4f;                          // 0..1: how many wildflowers grow (0: none)
  float colorVariation = 0.7f;                   // 0..1: patches of drier and lusher grass, clump and blade hues
  float groundCover = 0.9f;                      // 0..1: how much of the ground between the blades is low green growth (0: bare soil)
  bool contactShadows = true;                    // screen-space shadows of the blades on each other and the ground
  // The land (docs/EMBEDDING.md, "Your own land"): a heightmap instead of the procedural hills.
  std::string heightmap;                         // a PNG's URL (page, element) or file path (natively); empty: the hills
  HeightmapFormat heightmapFormat = HeightmapFormat::Auto;
  Float2 heightmapRange{0.0f, 1000.0f};          // metres that black and white stand for (greyscale maps)
  float heightmapSize = 2000.0f;                 // metres the map's width spans (its height in proportion)
  Float2 heightmapCenter{0.0f, 0.0f};            // world (x, z) of the map's centre
  HeightmapEdge heightmapEdge = HeightmapEdge::Hills;
  float terrainDetail = 0.5f;                    // 0..1: fine procedural detail below a coarse map's spacing
  // Water where the ground dips below waterLevel (metres, world y): a lake in a valley, the sea past a
  // coast. waterLevel=off (water false) has none.
  bool water = false;
  float waterLevel = 0.0f;
  // Where the grass grows (docs/EMBEDDING.md): none outside a height range or on slopes steeper
  // than a limit, each faded over a margin (the defaults limit nothing).
  Float2 grassHeightRange{-12000.0f, 12000.0f};  // metres above sea level (world y)
  float grassMaxSlope = 90.0f;                   // degrees: blades thin out over the 5 degrees below it
  std::string grassMap;                          // a grass map PNG's URL or file path (Meadow::setGrassMapPng); empty: none
  float grassMapSize = 0.0f;                     // metres its width spans; 0: the heightmap's (256 m without one)
  Float2 grassMapCenter{0.0f, 0.0f};             // world (x, z) of its centre, when grassMapSize is above 0
  // The benchmark's yardstick: the fixed full-screen passes as they were before they were made
  // cheaper (lighting over every pixel, FXAA and the present as two passes, the panel drawn every frame).
  bool legacyPasses = false;

  bool operator==(const Settings& o) const;
  bool operator!=(const Settings& o) const { return !(*this == o); }
};

// Limits shared by the parser, the panel and the renderer.
inline constexpr std::int64_t kMaxBlades = 16777216;  // 2^24
inline constexpr float kMinTerrainSize = 20.0f;
inline constexpr float kMaxTerrainSize = 1000.0f;
inline constexpr std::int64_t kMaxSeed = 2147483647;
inline constexpr float kMinRenderScale = 0.25f;
inline constexpr float kMaxRenderScale = 2.0f;
inline constexpr float kMinTargetFrameMs = 4.0f;
inline constexpr float kMaxTargetFrameMs = 1000.0f;  // a software GPU may take that long
inline constexpr float kMaxDaySpeed = 60.0f;         // hours a minute: a day in 24 seconds
inline constexpr float kMinHeightmapSize = 1.0f;      // metres a heightmap's width may span
inline constexpr float kMaxHeightmapSize = 2000000.0f;
inline constexpr float kMaxLandHeight = 12000.0f;     // |metres| a greyscale map's range may reach

enum class SetResult { Applied, Clamped, Invalid, Unknown };

// Applies one "name" = "value" pair. Out-of-range values are clamped (Clamped); values that do not
// parse leave the setting unchanged (Invalid); unknown names change nothing (Unknown). `warning`
// receives one human-readable line for anything but Applied.
SetResult setSetting(Settings& s, const std::string& name, const std::string& value, std::string* warning);

// Applies "name=value" pairs separated by newlines or '&' (URL query syntax, with %XX decoding when
// `urlDecode`); returns the warnings, one per rejected or clamped pair.
std::vector<std::string> applySettings(Settings& s, const std::string& pairs, bool urlDecode);

// All settings as one flat JSON object with the public names.
std::string toJson(const Settings& s);

// The names, in panel order (for the URL builder and tests).
std::vector<std::string> settingNames();

// "off" / "fxaa" / "taa": the names the parser accepts and toJson writes.
const char* antiAliasingName(AntiAliasing a);
// "auto" / "gray16" / "terrain-rgb" / "terrarium", and "hills" / "flat".
const char* heightmapFormatName(HeightmapFormat f);
const char* heightmapEdgeName(HeightmapEdge e);

// "#rrggbb" <-> colour. parseColor returns false (and leaves `out`) for anything else.
bool parseColor(const std::string& text, Float3& out);
std::string formatColor(const Float3& c);

}  // namespace grass
