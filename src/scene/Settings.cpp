// The public settings' parser and JSON (grass/Settings.h).
#include "scene/Settings.h"

#include "scene/Quality.h"
#include "scene/Sky.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sstream>

namespace grass {

using scene::applyQuality;
using scene::parseQuality;
using scene::placeSunOnPath;
using scene::qualityName;
using scene::qualityOf;

bool Settings::operator==(const Settings& o) const {
  return lightPitch == o.lightPitch && lightYaw == o.lightYaw && lightIntensity == o.lightIntensity &&
         lightColor == o.lightColor && ambientOcclusion == o.ambientOcclusion && bladeCount == o.bladeCount &&
         skyColor == o.skyColor && mouseSensitivity == o.mouseSensitivity && shadows == o.shadows &&
         windDirection == o.windDirection && windSpeed == o.windSpeed && seed == o.seed && lightType == o.lightType &&
         pointLightPosition == o.pointLightPosition && shadowMapSize == o.shadowMapSize && ui == o.ui &&
         terrainSize == o.terrainSize && reference == o.reference && multiDraw == o.multiDraw && bladeCache == o.bladeCache &&
         antiAliasing == o.antiAliasing && bladeTransparency == o.bladeTransparency && renderScale == o.renderScale &&
         renderScaleAuto == o.renderScaleAuto && targetFrameMs == o.targetFrameMs &&
         shadowCascades == o.shadowCascades && shadowDebug == o.shadowDebug && trampling == o.trampling &&
         clumping == o.clumping && flowers == o.flowers && colorVariation == o.colorVariation && groundCover == o.groundCover &&
         contactShadows == o.contactShadows && legacyPasses == o.legacyPasses && timeOfDay == o.timeOfDay &&
         latitude == o.latitude && dayOfYear == o.dayOfYear && daySpeed == o.daySpeed && cloudCover == o.cloudCover &&
         gustiness == o.gustiness && fog == o.fog && rain == o.rain && heightmap == o.heightmap &&
         heightmapFormat == o.heightmapFormat && heightmapRange == o.heightmapRange && heightmapSize == o.heightmapSize &&
         heightmapCenter == o.heightmapCenter && heightmapEdge == o.heightmapEdge && terrainDetail == o.terrainDetail &&
         grassHeightRange == o.grassHeightRange && grassMaxSlope == o.grassMaxSlope && grassMap == o.grassMap &&
         grassMapSize == o.grassMapSize && grassMapCenter == o.grassMapCenter && water == o.water &&
         waterLevel == o.waterLevel;
}

namespace {

std::string trim(const std::string& s) {
  auto a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return {};
  auto b = s.find_last_not_of(" \t\r\n");
  return s.substr(a, b - a + 1);
}

// Strict number parsing: the whole string must be a finite number.
bool parseDouble(const std::string& text, double& out) {
  std::string t = trim(text);
  if (t.empty() || t.size() > 64) return false;
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(t.c_str(), &end);
  if (end != t.c_str() + t.size() || errno == ERANGE || !std::isfinite(v)) return false;
  out = v;
  return true;
}

bool parseBool(const std::string& text, bool& out) {
  std::string t = trim(text);
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
  if (t == "true" || t == "1" || t == "on" || t == "yes") { out = true; return true; }
  if (t == "false" || t == "0" || t == "off" || t == "no") { out = false; return true; }
  return false;
}

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::string quote(const std::string& s) { return "\"" + s + "\""; }

// A JSON string of any text (a URL or a path may hold quotes, backslashes, control characters).
std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') out += std::string("\\") + ch;
    else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else out += ch;
  }
  return out + "\"";
}

// One entry per setting: how to parse it into Settings, how to print it.
struct Field {
  const char* name;
  std::function<SetResult(Settings&, const std::string&, std::string&)> set;
  std::function<std::string(const Settings&)> json;
};

template <typename T>
Field floatField(const char* name, T Settings::*member, double lo, double hi) {
  return {name,
          [=](Settings& s, const std::string& v, std::string& why) {
            double d;
            if (!parseDouble(v, d)) {
              why = "expected a number";
              return SetResult::Invalid;
            }
            double c = std::clamp(d, lo, hi);
            s.*member = static_cast<T>(c);
            if (c != d) {
              why = "out of range [" + fmt(lo) + ", " + fmt(hi) + "], clamped to " + fmt(c);
              return SetResult::Clamped;
            }
            return SetResult::Applied;
          },
          [=](const Settings& s) { return fmt(static_cast<double>(s.*member)); }};
}

Field intField(const char* name, std::int64_t Settings::*member, std::int64_t lo, std::int64_t hi) {
  return {name,
          [=](Settings& s, const std::string& v, std::string& why) {
            double d;
            if (!parseDouble(v, d) || d != std::floor(d)) {
              why = "expected a whole number";
              return SetResult::Invalid;
            }
            // Clamp in double first: values like 1e300 must not overflow the integer conversion.
            double c = std::clamp(d, static_cast<double>(lo), static_cast<double>(hi));
            s.*member = static_cast<std::int64_t>(c);
            if (c != d) {
              why = "out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "], clamped to " +
                    std::to_string(s.*member);
              return SetResult::Clamped;
            }
            return SetResult::Applied;
          },
          [=](const Settings& s) { return std::to_string(s.*member); }};
}

Field boolField(const char* name, bool Settings::*member) {
  return {name,
          [=](Settings& s, const std::string& v, std::string& why) {
            bool b;
            if (!parseBool(v, b)) {
              why = "expected true or false";
              return SetResult::Invalid;
            }
            s.*member = b;
            return SetResult::Applied;
          },
          [=](const Settings& s) { return std::string(s.*member ? "true" : "false"); }};
}

Field colorField(const char* name, Float3 Settings::*member) {
  return {name,
          [=](Settings& s, const std::string& v, std::string& why) {
            if (!parseColor(v, s.*member)) {
              why = "expected a colour as #rrggbb";
              return SetResult::Invalid;
            }
            return SetResult::Applied;
          },
          [=](const Settings& s) { return quote(formatColor(s.*member)); }};
}

// "a,b": two finite numbers.
bool parsePair(const std::string& v, double& a, double& b) {
  const auto comma = v.find(',');
  if (comma == std::string::npos || v.find(',', comma + 1) != std::string::npos) return false;
  return parseDouble(v.substr(0, comma), a) && parseDouble(v.substr(comma + 1), b);
}

// "a,b" metres within [-limit, limit] (clamped, with a warning); with `ordered`, a range whose
// minimum may not be above its maximum.
Field pairField(const char* name, Float2 Settings::*member, double limit, bool ordered, const char* shape) {
  return {name,
          [=](Settings& s, const std::string& v, std::string& why) {
            double a, b;
            if (!parsePair(v, a, b)) {
              why = std::string("expected ") + shape + " (two numbers of metres)";
              return SetResult::Invalid;
            }
            if (ordered && a > b) {
              why = "the minimum is above the maximum";
              return SetResult::Invalid;
            }
            const double ca = std::clamp(a, -limit, limit), cb = std::clamp(b, -limit, limit);
            s.*member = Float2{static_cast<float>(ca), static_cast<float>(cb)};
            if (ca != a || cb != b) {
              why = "out of range [" + fmt(-limit) + ", " + fmt(limit) + "] metres, clamped to " + fmt(ca) + "," + fmt(cb);
              return SetResult::Clamped;
            }
            return SetResult::Applied;
          },
          [=](const Settings& s) { return quote(fmt((s.*member).x) + "," + fmt((s.*member).y)); }};
}

// A setting of the sun's path: once applied (clamped or not), the sun moves to the path's point.
Field onPath(Field f) {
  auto set = f.set;
  f.set = [set](Settings& s, const std::string& v, std::string& why) {
    const SetResult r = set(s, v, why);
    if (r != SetResult::Invalid) placeSunOnPath(s);
    return r;
  };
  return f;
}

const std::vector<Field>& fields() {
  static const std::vector<Field> table = {
      // First: a stored record or a link applies the level before the settings changed after it.
      {"quality",
       [](Settings& s, const std::string& v, std::string& why) {
         const auto q = parseQuality(trim(v));
         if (!q) {
           why = "expected low, medium, high, ultra or custom";
           return SetResult::Invalid;
         }
         applyQuality(s, *q);  // custom: keeps the settings as they are
         return SetResult::Applied;
       },
       [](const Settings& s) { return quote(qualityName(qualityOf(s))); }},
      // Before lightPitch and lightYaw: the clock places the sun, then a stored or linked pitch and
      // yaw (the same values, or a sun moved off the path by hand) apply over it.
      onPath(floatField("timeOfDay", &Settings::timeOfDay, 0.0, 24.0)),
      onPath(floatField("latitude", &Settings::latitude, -89.0, 89.0)),
      onPath(intField("dayOfYear", &Settings::dayOfYear, 1, 365)),
      floatField("daySpeed", &Settings::daySpeed, 0.0, kMaxDaySpeed),
      floatField("lightPitch", &Settings::lightPitch, -90.0, 90.0),
      floatField("lightYaw", &Settings::lightYaw, -180.0, 180.0),
      floatField("lightIntensity", &Settings::lightIntensity, 0.0, 20.0),
      colorField("lightColor", &Settings::lightColor),
      floatField("ambientOcclusion", &Settings::ambientOcclusion, 0.0, 1.0),
      intField("bladeCount", &Settings::bladeCount, 0, kMaxBlades),
      colorField("skyColor", &Settings::skyColor),
      floatField("mouseSensitivity", &Settings::mouseSensitivity, 0.01, 2.0),
      boolField("shadows", &Settings::shadows),
      floatField("windDirection", &Settings::windDirection, -360.0, 360.0),
      floatField("windSpeed", &Settings::windSpeed, 0.0, 20.0),
      floatField("gustiness", &Settings::gustiness, 0.0, 1.0),
      floatField("cloudCover", &Settings::cloudCover, 0.0, 1.0),
      floatField("fog", &Settings::fog, 0.0, 1.0),
      floatField("rain", &Settings::rain, 0.0, 1.0),
      intField("seed", &Settings::seed, 0, kMaxSeed),
      {"lightType",
       [](Settings& s, const std::string& v, std::string& why) {
         std::string t = trim(v);
         if (t == "sun" || t == "directional") s.lightType = LightType::Sun;
         else if (t == "point") s.lightType = LightType::Point;
         else {
           why = "expected sun or point";
           return SetResult::Invalid;
         }
         return SetResult::Applied;
       },
       [](const Settings& s) { return quote(s.lightType == LightType::Point ? "point" : "sun"); }},
      {"pointLightPosition",
       [](Settings& s, const std::string& v, std::string& why) {
         // "x,y,z": x and z in metres on the field, y in metres above the ground there.
         std::stringstream in(v);
         std::string part;
         double c[3];
         int n = 0;
         while (std::getline(in, part, ',')) {
           if (n == 3 || !parseDouble(part, c[n])) { n = -1; break; }
           ++n;
         }
         if (n != 3) {
           why = "expected x,y,z (three numbers)";
           return SetResult::Invalid;
         }
         glm::vec3 want(c[0], c[1], c[2]);
         glm::vec3 got = glm::clamp(want, glm::vec3(-1000.0f, 0.2f, -1000.0f), glm::vec3(1000.0f, 100.0f, 1000.0f));
         s.pointLightPosition = scene::toFloat3(got);
         if (got != want) {
           why = "out of range (x, z in [-1000, 1000], y in [0.2, 100]), clamped";
           return SetResult::Clamped;
         }
         return SetResult::Applied;
       },
       [](const Settings& s) {
         const auto& p = s.pointLightPosition;
         return quote(fmt(p.x) + "," + fmt(p.y) + "," + fmt(p.z));
       }},
      intField("shadowMapSize", &Settings::shadowMapSize, 256, 4096),
      boolField("ui", &Settings::ui),
      floatField("terrainSize", &Settings::terrainSize, kMinTerrainSize, kMaxTerrainSize),
      boolField("reference", &Settings::reference),
      boolField("multiDraw", &Settings::multiDraw),
      boolField("bladeCache", &Settings::bladeCache),
      {"antiAliasing",
       [](Settings& s, const std::string& v, std::string& why) {
         std::string t = trim(v);
         if (t == "off" || t == "none") s.antiAliasing = AntiAliasing::Off;
         else if (t == "fxaa") s.antiAliasing = AntiAliasing::Fxaa;
         else if (t == "taa") s.antiAliasing = AntiAliasing::Taa;
         else {
           why = "expected off, fxaa or taa";
           return SetResult::Invalid;
         }
         return SetResult::Applied;
       },
       [](const Settings& s) { return quote(antiAliasingName(s.antiAliasing)); }},
      boolField("bladeTransparency", &Settings::bladeTransparency),
      {"renderScale",
       [](Settings& s, const std::string& v, std::string& why) {
         if (trim(v) == "auto") {
           s.renderScaleAuto = true;
           return SetResult::Applied;
         }
         const auto fixed = floatField("renderScale", &Settings::renderScale, kMinRenderScale, kMaxRenderScale);
         const SetResult r = fixed.set(s, v, why);
         if (r != SetResult::Invalid) s.renderScaleAuto = false;
         else why = "expected a number or auto";
         return r;
       },
       [](const Settings& s) { return s.renderScaleAuto ? quote("auto") : fmt(s.renderScale); }},
      floatField("targetFrameMs", &Settings::targetFrameMs, kMinTargetFrameMs, kMaxTargetFrameMs),
      intField("shadowCascades", &Settings::shadowCascades, 1, 4),
      boolField("shadowDebug", &Settings::shadowDebug),
      boolField("trampling", &Settings::trampling),
      floatField("clumping", &Settings::clumping, 0.0, 1.0),
      floatField("flowers", &Settings::flowers, 0.0, 1.0),
      floatField("colorVariation", &Settings::colorVariation, 0.0, 1.0),
      floatField("groundCover", &Settings::groundCover, 0.0, 1.0),
      boolField("contactShadows", &Settings::contactShadows),
      boolField("legacyPasses", &Settings::legacyPasses),
      // The land. Its parts come before the map itself: a link or a record that gives them all
      // lays the map where they say from the first.
      {"heightmapFormat",
       [](Settings& s, const std::string& v, std::string& why) {
         const std::string t = trim(v);
         for (HeightmapFormat f : {HeightmapFormat::Auto, HeightmapFormat::Gray16, HeightmapFormat::TerrainRgb, HeightmapFormat::Terrarium})
           if (t == heightmapFormatName(f)) {
             s.heightmapFormat = f;
             return SetResult::Applied;
           }
         why = "expected auto, gray16, terrain-rgb or terrarium";
         return SetResult::Invalid;
       },
       [](const Settings& s) { return quote(heightmapFormatName(s.heightmapFormat)); }},
      pairField("heightmapRange", &Settings::heightmapRange, kMaxLandHeight, true, "min,max"),
      {"heightmapSize",
       [](Settings& s, const std::string& v, std::string& why) {
         double d;
         if (!parseDouble(v, d)) {
           why = "expected a number of metres";
           return SetResult::Invalid;
         }
         if (d <= 0.0) {
           why = "a map must span more than 0 metres";
           return SetResult::Invalid;
         }
         const double c = std::clamp(d, static_cast<double>(kMinHeightmapSize), static_cast<double>(kMaxHeightmapSize));
         s.heightmapSize = static_cast<float>(c);
         if (c != d) {
           why = "out of range [" + fmt(kMinHeightmapSize) + ", " + fmt(kMaxHeightmapSize) + "] metres, clamped to " + fmt(c);
           return SetResult::Clamped;
         }
         return SetResult::Applied;
       },
       [](const Settings& s) { return fmt(s.heightmapSize); }},
      pairField("heightmapCenter", &Settings::heightmapCenter, 1000000.0, false, "x,z"),
      {"heightmapEdge",
       [](Settings& s, const std::string& v, std::string& why) {
         const std::string t = trim(v);
         if (t == "hills") s.heightmapEdge = HeightmapEdge::Hills;
         else if (t == "flat") s.heightmapEdge = HeightmapEdge::Flat;
         else {
           why = "expected hills or flat";
           return SetResult::Invalid;
         }
         return SetResult::Applied;
       },
       [](const Settings& s) { return quote(heightmapEdgeName(s.heightmapEdge)); }},
      floatField("terrainDetail", &Settings::terrainDetail, 0.0, 1.0),
      {"waterLevel",
       [](Settings& s, const std::string& v, std::string& why) {
         if (trim(v) == "off") {
           s.water = false;
           return SetResult::Applied;
         }
         const auto level = floatField("waterLevel", &Settings::waterLevel, -kMaxLandHeight, kMaxLandHeight);
         const SetResult r = level.set(s, v, why);
         if (r != SetResult::Invalid) s.water = true;
         else why = "expected metres (a number) or off";
         return r;
       },
       [](const Settings& s) { return s.water ? fmt(s.waterLevel) : quote("off"); }},
      pairField("grassHeightRange", &Settings::grassHeightRange, kMaxLandHeight, true, "min,max"),
      floatField("grassMaxSlope", &Settings::grassMaxSlope, 0.0, 90.0),
      floatField("grassMapSize", &Settings::grassMapSize, 0.0, kMaxHeightmapSize),
      pairField("grassMapCenter", &Settings::grassMapCenter, 1000000.0, false, "x,z"),
      {"heightmap",
       [](Settings& s, const std::string& v, std::string&) {
         s.heightmap = trim(v);
         return SetResult::Applied;
       },
       [](const Settings& s) { return jsonString(s.heightmap); }},
      {"grassMap",
       [](Settings& s, const std::string& v, std::string&) {
         s.grassMap = trim(v);
         return SetResult::Applied;
       },
       [](const Settings& s) { return jsonString(s.grassMap); }},
  };
  return table;
}

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string urlDecode(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '+') out += ' ';
    else if (s[i] == '%' && i + 2 < s.size() && hexDigit(s[i + 1]) >= 0 && hexDigit(s[i + 2]) >= 0) {
      out += static_cast<char>(hexDigit(s[i + 1]) * 16 + hexDigit(s[i + 2]));
      i += 2;
    } else out += s[i];
  }
  return out;
}

}  // namespace

const char* heightmapFormatName(HeightmapFormat f) {
  switch (f) {
    case HeightmapFormat::Gray16: return "gray16";
    case HeightmapFormat::TerrainRgb: return "terrain-rgb";
    case HeightmapFormat::Terrarium: return "terrarium";
    default: return "auto";
  }
}

const char* heightmapEdgeName(HeightmapEdge e) { return e == HeightmapEdge::Flat ? "flat" : "hills"; }

const char* antiAliasingName(AntiAliasing a) {
  return a == AntiAliasing::Taa ? "taa" : a == AntiAliasing::Fxaa ? "fxaa" : "off";
}

bool parseColor(const std::string& text, Float3& out) {
  std::string t = trim(text);
  if (t.size() == 6) t = "#" + t;  // URL-friendly: "ffcc88" as well as "#ffcc88"
  if (t.size() != 7 || t[0] != '#') return false;
  int v[6];
  for (int i = 0; i < 6; ++i)
    if ((v[i] = hexDigit(t[i + 1])) < 0) return false;
  out = Float3{(v[0] * 16 + v[1]) / 255.0f, (v[2] * 16 + v[3]) / 255.0f, (v[4] * 16 + v[5]) / 255.0f};
  return true;
}

std::string formatColor(const Float3& c) {
  auto byte = [](float f) { return static_cast<int>(std::lround(std::clamp(f, 0.0f, 1.0f) * 255.0f)); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.x), byte(c.y), byte(c.z));
  return buf;
}

SetResult setSetting(Settings& s, const std::string& name, const std::string& value, std::string* warning) {
  // A heightmap's URL may be long (a signed link, a data: URL of a small map).
  const std::size_t kMaxValue = name == "heightmap" || name == "grassMap" ? 65536 : 256;
  std::string shownValue = value.size() > 40 ? value.substr(0, 40) + "..." : value;
  for (const auto& f : fields()) {
    if (name != f.name) continue;
    std::string why;
    SetResult r;
    if (value.size() > kMaxValue) {
      why = "value is too long";
      r = SetResult::Invalid;
    } else {
      r = f.set(s, value, why);
    }
    if (r != SetResult::Applied && warning)
      *warning = std::string("setting '") + f.name + "': " + (r == SetResult::Invalid ? "ignored '" : "'") +
                 shownValue + "': " + why;
    return r;
  }
  if (warning) {
    std::string shownName = name.size() > 40 ? name.substr(0, 40) + "..." : name;
    *warning = "unknown setting '" + shownName + "' ignored";
  }
  return SetResult::Unknown;
}

std::vector<std::string> applySettings(Settings& s, const std::string& pairs, bool decode) {
  std::vector<std::string> warnings;
  std::string item;
  auto flush = [&] {
    std::string t = trim(item);
    item.clear();
    if (t.empty()) return;
    auto eq = t.find('=');
    std::string name = decode ? urlDecode(t.substr(0, eq)) : t.substr(0, eq);
    std::string value = eq == std::string::npos ? "" : (decode ? urlDecode(t.substr(eq + 1)) : t.substr(eq + 1));
    std::string w;
    if (setSetting(s, trim(name), value, &w) != SetResult::Applied) warnings.push_back(w);
  };
  for (char c : pairs) {
    if (c == '\n' || (decode && c == '&')) flush();
    else item += c;
  }
  flush();
  return warnings;
}

std::string toJson(const Settings& s) {
  std::string out = "{";
  bool first = true;
  for (const auto& f : fields()) {
    if (!first) out += ",";
    first = false;
    out += quote(f.name) + ":" + f.json(s);
  }
  return out + "}";
}

std::vector<std::string> settingNames() {
  std::vector<std::string> names;
  for (const auto& f : fields()) names.push_back(f.name);
  return names;
}

}  // namespace grass
