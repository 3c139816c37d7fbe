// grass::Meadow (include/grass/Meadow.h): the library's one door. It owns the scene (the terrain,
// the grass layout, the clipmap and the meadow's tiles around the camera), the renderer and its
// passes, and turns the caller's camera, target, clock and tramplers into a frame: the render
// origin near the eye, the scene resolution (renderScale or its automatic scale), the TAA jitter,
// the day passing with daySpeed. Everything the caller sees goes through the public header.
#include <grass/Meadow.h>

#include "render/Meshes.h"
#include "gfx/Gl.h"
#include "gfx/Program.h"
#include "render/Renderer.h"
#include "render/TrailPass.h"
#include "scene/AutoScale.h"
#include "scene/Camera.h"
#include "scene/Clipmap.h"
#include "scene/GrassField.h"
#include "scene/GrowthField.h"
#include "scene/Heightmap.h"
#include "scene/Jitter.h"
#include "scene/Light.h"
#include "scene/Meadow.h"
#include "scene/Quality.h"
#include "scene/Water.h"
#include "scene/ScreenDensity.h"
#include "scene/Settings.h"
#include "scene/Sky.h"
#include "scene/Terrain.h"
#include "scene/Trail.h"
#include "scene/Weather.h"
#include "scene/WorldOrigin.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

namespace grass {

namespace {

double nowSeconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

std::string num(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g", std::isfinite(v) ? v : 0.0);
  return buf;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') out += std::string("\\") + ch;
    else if (ch == '\n') out += "\\n";
    else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else out += ch;
  }
  return out + "\"";
}

// The caller's camera as the passes need it. The view's rotation rows are the eye's axes; its eye
// position is -R^T t. The projection's field of view, aspect and planes are read from its terms.
scene::Camera cameraOf(const View& v) {
  scene::Camera c;
  const double* m = v.view;
  const glm::dvec3 t(m[12], m[13], m[14]);
  const glm::dvec3 r0(m[0], m[4], m[8]), r1(m[1], m[5], m[9]), r2(m[2], m[6], m[10]);
  c.eye = -(r0 * t.x + r1 * t.y + r2 * t.z);
  c.side = glm::vec3(glm::normalize(r0));
  c.look = glm::vec3(-glm::normalize(r2));
  const float* p = v.projection;
  const double sy = p[5], sx = p[0], a = p[10], b = p[14];
  if (std::isfinite(sy) && sy > 0.0) c.fovY = static_cast<float>(glm::degrees(2.0 * std::atan(1.0 / sy)));
  if (std::isfinite(sx) && sx > 0.0) c.aspect = static_cast<float>(sy / sx);
  // In double: a + 1 is a small difference of floats near -1 for a far plane kilometres out.
  if (std::isfinite(a) && std::isfinite(b) && std::abs(a - 1.0) > 1e-9 && std::abs(a + 1.0) > 1e-9) {
    const double n = b / (a - 1.0), f = b / (a + 1.0);
    if (n > 0.0 && f > n) {
      c.nearPlane = static_cast<float>(n);
      c.farPlane = static_cast<float>(std::min(f, 1e7));
    }
  }
  return c;
}

// A file's bytes (a heightmap or grass map named by path, natively); false when it cannot be opened.
bool readFile(const std::string& path, std::vector<std::uint8_t>& bytes) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  std::uint8_t buf[65536];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) bytes.insert(bytes.end(), buf, buf + n);
  std::fclose(f);
  return true;
}

bool finiteView(const View& v) {
  for (double x : v.view)
    if (!std::isfinite(x)) return false;
  for (float x : v.projection)
    if (!std::isfinite(x)) return false;
  return v.projection[11] < 0.0f;  // a perspective projection looking down -Z
}

}  // namespace

class Meadow::Impl {
 public:
  Settings settings;
  Settings built;  // the settings the GPU scene was built from
  std::unique_ptr<scene::Terrain> terrain = std::make_unique<scene::Terrain>(static_cast<std::uint32_t>(settings.seed));
  // The land (scene/Land.h): its decoded grid, the PNG's bytes (decoded again when the format or
  // the range change), the settings().heightmap it came from, and how the last try went.
  std::shared_ptr<const scene::HeightGridData> landGrid;
  std::vector<std::uint8_t> landPng;
  std::string landSource;
  std::string landError;
  std::vector<std::string> landWarnings;
  std::uint64_t landGeneration = 0;
  double landLoadMs = 0.0;  // the last heightmap's decode and placement, wall clock
  // What `terrain` was made from; a change (in ensureTerrain) makes a new one, counted by
  // terrainGeneration, and syncScene then refills the clipmap and the meadow's tiles.
  struct TerrainKey {
    std::int64_t seed = -1;
    std::uint64_t land = 0;
    HeightmapFormat format = HeightmapFormat::Auto;
    Float2 range, center;
    float size = 0.0f, detail = 0.0f;
    HeightmapEdge edge = HeightmapEdge::Hills;
    bool operator==(const TerrainKey& o) const {
      return seed == o.seed && land == o.land && format == o.format && range == o.range && center == o.center &&
             size == o.size && detail == o.detail && edge == o.edge;
    }
  } terrainKey;
  std::uint64_t terrainGeneration = 0, builtTerrainGeneration = 0;
  // Where the grass grows (scene/GrowthField.h): the grass map, where it lies, its source; the
  // clearings of meshes' footprints; what tramples, remembered for grassAt().
  scene::GrowthField growth;
  std::string grassMapSource, grassMapError;
  struct MapPlace {
    double size = 0.0;
    glm::dvec2 centre{0.0};
    bool operator==(const MapPlace& o) const { return size == o.size && centre == o.centre; }
  } mapPlace;
  struct Footprint {
    glm::dvec2 lo{0.0}, hi{0.0};  // object space x, z
    ClearingId clearing = 0;
    bool visible = true;
    double model[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  };
  std::map<MeshId, Footprint> footprints;
  struct PastStamp {
    render::TrailStamp stamp;
    double clock = 0.0;
  };
  std::vector<PastStamp> pastStamps;
  scene::GrassLayout layout{0, 100.0f, 0};
  std::unique_ptr<scene::HeightGrid> field;
  std::vector<scene::MeadowTile> fieldTiles;
  scene::Meadow meadow;
  scene::Clipmap clipmap;
  std::vector<scene::SampleRect> dirty;
  glm::dvec3 origin{0.0};
  std::size_t tileCount = 0;
  render::Renderer renderer;
  render::Meshes meshes;
  render::Capture capture;
  Capture publicCapture;
  bool captureReady = false;
  bool graphicsReady = false;
  bool sceneBuilt = false;
  std::string grassError;
  std::string noError;
  // The clocks: the caller's animation clock at the last frame, and the wall clock (for
  // renderScale=auto).
  std::optional<double> lastClock;
  glm::dvec3 lastEye{0.0, 2.0, 0.0};  // the last frame's camera, world metres (lighting()'s fog)
  double lastWall = -1.0;
  // The last frame's view, for pick(): render space's view-projection (as drawn, jittered; inverted
  // only when a pixel is picked), its origin, the output's and the scene's sizes.
  struct Drawn {
    bool valid = false;
    glm::dmat4 viewProj{1.0};
    glm::dvec3 origin{0.0}, eye{0.0};
    int width = 1, height = 1, sceneWidth = 1, sceneHeight = 1;
  } drawn;
  float time = 0.0f;
  // The meadow's wetness (scene::wetnessAfter), following the rain on the caller's clock; below 0
  // until the first frame, which starts it where the rain it opens with has taken it.
  float wetness = -1.0f;
  std::uint64_t frameIndex = 0;
  scene::AutoScale autoScale;
  bool autoScaleOn = false;
  float sceneScale = 1.0f;
  Stats stats;
  std::uint64_t lodInstances[scene::kLodCount] = {0, 0, 0};
  bool multiDraw = false;
  // Tramplers: this frame's list, and where each id was at the last frame.
  std::vector<Trampler> tramplers;
  std::map<std::uint32_t, glm::dvec2> trampled;
  bool warnedView = false;
  // The start (setProgressiveStart): whether it is progressive, whether a frame of the full meadow
  // has been drawn, how far its blades have grown in, the start's frames and when it began.
  bool progressive = true;
  bool started = false;
  float grown = 1.0f;
  double createdAt = 0.0, startedPreviewAt = -1.0;
  std::string startError;
  bool captureAnyFrame = false;
  bool startLog = false;
  std::string startLogEntries;
  int startLogCount = 0, framesSinceReady = 0;

  void logStart(const char* kind, float grow, int w, int h);
  void syncScene();
  void ensureTerrain();
  void dropLand();
  MapPlace placeOf() const;
  void ensureGrowth();
  std::string useGrassMap(std::shared_ptr<scene::GrassMapData> map, const std::string& source);
  void footprintClearing(MeshId id);
  TerrainKey keyOf(const Settings& s) const;
  std::string useLand(scene::HeightmapDecode decoded, std::vector<std::uint8_t> png, const std::string& source,
                      std::vector<std::string>* warnings);
  const std::vector<scene::MeadowTile>& follow(const glm::dvec3& eye);
  float scaleFor(float frameMs);
  std::vector<render::TrailStamp> stamps(const glm::dvec3& eye);
};

Meadow::Impl::TerrainKey Meadow::Impl::keyOf(const Settings& s) const {
  TerrainKey k;
  k.seed = s.seed;
  if (landGrid) {
    k.land = landGeneration;
    k.format = s.heightmapFormat;
    k.range = s.heightmapRange;
    k.center = s.heightmapCenter;
    k.size = s.heightmapSize;
    k.detail = s.terrainDetail;
    k.edge = s.heightmapEdge;
  }
  return k;
}

// Takes a decoded land into use (or says why not, leaving the land as it was).
std::string Meadow::Impl::useLand(scene::HeightmapDecode decoded, std::vector<std::uint8_t> png, const std::string& source,
                                  std::vector<std::string>* warnings) {
  const std::string name = source.empty() ? std::string("the heightmap") : "heightmap '" + source + "'";
  if (warnings) *warnings = decoded.warnings;
  if (!decoded.ok) {
    landError = name + ": " + decoded.error + "; the land stays as it was";
    return landError;
  }
  landError.clear();
  landWarnings.clear();
  for (const std::string& w : decoded.warnings) landWarnings.push_back(name + ": " + w);
  landGrid = std::make_shared<const scene::HeightGridData>(std::move(decoded.grid));
  landPng = std::move(png);
  landSource = source;
  settings.heightmap = source;
  ++landGeneration;
  ensureTerrain();
  return {};
}

void Meadow::Impl::dropLand() {
  landGrid.reset();
  landPng.clear();
  landSource.clear();
  landError.clear();
  landWarnings.clear();
  settings.heightmap.clear();
  ++landGeneration;
}

void Meadow::Impl::ensureTerrain() {
  // A new heightmap by name (natively a file; the web's doors fetch theirs and hand the bytes over).
  if (settings.heightmap != landSource) {
    const std::string path = settings.heightmap;
    settings.heightmap = landSource;
    if (path.empty()) {
      dropLand();
    } else {
      std::vector<std::uint8_t> bytes;
      const bool f = readFile(path, bytes);
      if (!f) {
        landError = "heightmap '" + path + "': the file could not be opened; the land stays as it was";
      } else {
        std::vector<std::string> warnings;
        const double t0 = nowSeconds();
        scene::HeightmapDecode d = scene::decodeHeightmapPng(bytes.data(), bytes.size(), scene::toScene(settings.heightmapFormat),
                                                             settings.heightmapRange.x, settings.heightmapRange.y);
        useLand(std::move(d), std::move(bytes), path, &warnings);
        landLoadMs = (nowSeconds() - t0) * 1000.0;
      }
      if (!landError.empty()) std::fprintf(stderr, "[grass] %s\n", landError.c_str());
      for (const std::string& w : landWarnings) std::fprintf(stderr, "[grass] %s\n", w.c_str());
    }
  }
  TerrainKey key = keyOf(settings);
  if (terrain && key == terrainKey) return;
  // A new format or range is a new decode of the same PNG. One that does not fit it (a format
  // given for the next map, before its bytes arrive) leaves the land as it is and stays set for
  // the next map; landJson's error says so.
  if (landGrid && !landPng.empty() && (key.format != terrainKey.format || key.range != terrainKey.range) &&
      terrainKey.land == key.land) {
    scene::HeightmapDecode d = scene::decodeHeightmapPng(landPng.data(), landPng.size(), scene::toScene(key.format), key.range.x, key.range.y);
    if (!d.ok) {
      landError = "heightmap '" + landSource + "' with heightmapFormat " + heightmapFormatName(key.format) + ": " + d.error +
                  "; the land stays as it was (the format applies to the next heightmap)";
      terrainKey.format = key.format;
      terrainKey.range = key.range;
      if (terrain && key == terrainKey) return;
    } else {
      landGrid = std::make_shared<const scene::HeightGridData>(std::move(d.grid));
      landError.clear();
    }
  }
  std::shared_ptr<const scene::Land> land;
  if (landGrid) {
    scene::LandPlacement p;
    p.size = settings.heightmapSize;
    p.center = glm::dvec2(settings.heightmapCenter.x, settings.heightmapCenter.y);
    p.edge = settings.heightmapEdge;
    p.detail = settings.terrainDetail;
    land = std::make_shared<const scene::Land>(landGrid, p);
  }
  terrain = std::make_unique<scene::Terrain>(static_cast<std::uint32_t>(settings.seed), std::move(land));
  terrainKey = key;
  ++terrainGeneration;
}

// Where the grass map lies: its own size and centre, or the heightmap's (256 m round the origin
// without one).
Meadow::Impl::MapPlace Meadow::Impl::placeOf() const {
  MapPlace p;
  if (settings.grassMapSize > 0.0f) {
    p.size = settings.grassMapSize;
    p.centre = glm::dvec2(settings.grassMapCenter.x, settings.grassMapCenter.y);
  } else if (landGrid) {
    p.size = settings.heightmapSize;
    p.centre = glm::dvec2(settings.heightmapCenter.x, settings.heightmapCenter.y);
  } else {
    p.size = 256.0;
  }
  return p;
}

std::string Meadow::Impl::useGrassMap(std::shared_ptr<scene::GrassMapData> map, const std::string& source) {
  grassMapError.clear();
  grassMapSource = source;
  settings.grassMap = source;
  mapPlace = placeOf();
  growth.setMap(std::move(map), mapPlace.size, mapPlace.centre);
  return {};
}

void Meadow::Impl::ensureGrowth() {
  if (settings.grassMap != grassMapSource) {
    const std::string path = settings.grassMap;
    settings.grassMap = grassMapSource;
    if (path.empty()) {
      growth.setMap(nullptr, 0.0, glm::dvec2(0.0));
      grassMapSource.clear();
      grassMapError.clear();
    } else {
      std::vector<std::uint8_t> bytes;
      const bool f = readFile(path, bytes);
      std::string error;
      if (!f) error = "grassMap '" + path + "': the file could not be opened; the grass map stays as it was";
      else {
        const scene::PngChannels png = scene::decodePngChannels(bytes.data(), bytes.size(), 4097);
        if (!png.ok) error = "grassMap '" + path + "': " + png.error + "; the grass map stays as it was";
        else {
          auto map = std::make_shared<scene::GrassMapData>();
          map->width = png.width;
          map->height = png.height;
          const std::size_t n = static_cast<std::size_t>(png.width) * png.height;
          map->density.resize(n);
          if (png.channels == 3) { map->tall.resize(n); map->flowers.resize(n); }
          for (std::size_t i = 0; i < n; ++i) {
            map->density[i] = png.values[i * png.channels];
            if (png.channels == 3) { map->tall[i] = png.values[i * 3 + 1]; map->flowers[i] = png.values[i * 3 + 2]; }
          }
          useGrassMap(std::move(map), path);
        }
      }
      if (!error.empty()) {
        grassMapError = error;
        std::fprintf(stderr, "[grass] %s\n", error.c_str());
      }
    }
  }
  // A map follows the settings (or the heightmap) that place it.
  const MapPlace p = placeOf();
  if (growth.hasMap() && !(p == mapPlace)) {
    mapPlace = p;
    auto map = std::make_shared<scene::GrassMapData>(*growth.map());
    growth.setMap(std::move(map), p.size, p.centre);
  }
}

// A mesh's footprint as a turned rectangle where its transform puts it (or none, hidden).
void Meadow::Impl::footprintClearing(MeshId id) {
  auto it = footprints.find(id);
  if (it == footprints.end()) return;
  Footprint& f = it->second;
  if (!f.visible) {
    if (f.clearing) growth.remove(f.clearing);
    f.clearing = 0;
    return;
  }
  const double* m = f.model;
  const glm::dvec2 c = (f.lo + f.hi) * 0.5, half = (f.hi - f.lo) * 0.5;
  // Object x and z axes on the ground (column-major: column 0 is x's image, column 2 z's).
  const glm::dvec2 ax(m[0], m[2]), az(m[8], m[10]);
  scene::ClearingShape s;
  s.kind = scene::ClearingShape::Kind::Rect;
  s.centre = glm::dvec2(m[12], m[14]) + ax * c.x + az * c.y;
  s.width = 2.0 * half.x * glm::length(ax);
  s.depth = 2.0 * half.y * glm::length(az);
  s.angle = glm::degrees(std::atan2(-ax.y, ax.x));  // x towards -z
  s.margin = 0.15;
  if (f.clearing) growth.move(f.clearing, s);
  else f.clearing = growth.add(s);
}

void Meadow::Impl::syncScene() {
  ensureTerrain();
  ensureGrowth();
  const bool terrainChanged = terrainGeneration != builtTerrainGeneration;
  const bool fieldChanged = terrainChanged || settings.terrainSize != built.terrainSize || settings.reference != built.reference;
  if (terrainChanged) {
    meadow.reset();
    clipmap = scene::Clipmap();  // every level refilled on the next frame
  }
  layout = scene::GrassLayout(settings.bladeCount, settings.terrainSize, static_cast<std::uint32_t>(settings.seed));
  if (!sceneBuilt || fieldChanged) {
    if (settings.reference) {
      field = std::make_unique<scene::HeightGrid>(*terrain, layout.fieldMin(), layout.fieldSide());
      fieldTiles = scene::fieldTiles(layout, *field);
    } else {
      field.reset();
      fieldTiles.clear();
    }
    if (graphicsReady) renderer.setField(field.get());
  }
  if (!sceneBuilt) clipmap = scene::Clipmap();  // new GL objects: refill the heights
  if (graphicsReady) renderer.setMeadowSeed(static_cast<std::uint32_t>(settings.seed));
  // The optimized path needs only the new count (a uniform); the reference path rebuilds its buffer.
  const bool grassChanged = fieldChanged || settings.bladeCount != built.bladeCount;
  if (graphicsReady && (!sceneBuilt || grassChanged)) {
    if (!renderer.setGrass(layout, *terrain, settings.reference)) {
      grassError = renderer.error();
      std::fprintf(stderr, "[grass] %s\n", grassError.c_str());
    } else {
      grassError.clear();
    }
  }
  if (graphicsReady) {
    built = settings;
    builtTerrainGeneration = terrainGeneration;
    sceneBuilt = true;
  }
}

const std::vector<scene::MeadowTile>& Meadow::Impl::follow(const glm::dvec3& eye) {
  // Render space: the world relative to an origin near the eye (the finite field keeps the world's
  // origin). The endless terrain and the meadow follow the eye.
  origin = settings.reference ? glm::dvec3(0.0) : scene::renderOrigin(eye.x, eye.z);
  // The clipmap's heights follow the eye in both modes: the grass reads the lie of the land there.
  dirty.clear();
  // A land reaches to the far mountains; the hills, hidden by the haze past 3.8 km, do not.
  clipmap.setLevels(scene::levelsFor(*terrain));
  clipmap.update(eye.x, eye.z, dirty);
  renderer.updateClipmap(*terrain, clipmap, dirty);
  const std::vector<scene::MeadowTile>& tiles =
      settings.reference ? fieldTiles : meadow.around(*terrain, eye.x, eye.z, scene::kGrassDistance + scene::kBladeReach, origin);
  tileCount = tiles.size();
  return tiles;
}

float Meadow::Impl::scaleFor(float frameMs) {
  if (!settings.renderScaleAuto) {
    autoScaleOn = false;
    return std::clamp(settings.renderScale, kMinRenderScale, kMaxRenderScale);
  }
  // The range is the quality level's; a custom mix may go as low as any renderScale, up to 1.
  scene::AutoScaleConfig config;
  const Quality q = scene::qualityOf(settings);
  if (q == Quality::Custom) {
    config.minScale = kMinRenderScale;
    config.maxScale = 1.0f;
  } else {
    config.minScale = scene::qualityLevel(q).minAutoScale;
    config.maxScale = scene::qualityLevel(q).renderScale;
  }
  config.targetMs = settings.targetFrameMs;
  const auto& had = autoScale.config();
  if (!autoScaleOn || had.minScale != config.minScale || had.maxScale != config.maxScale || had.targetMs != config.targetMs) {
    // Turned on, or a new level or target: start from the top of the range and adapt down.
    autoScale.reset(config, config.maxScale);
    autoScaleOn = true;
  } else if (frameMs > 0.0f) {
    autoScale.update(frameMs);
  }
  return autoScale.scale();
}

std::vector<render::TrailStamp> Meadow::Impl::stamps(const glm::dvec3& eye) {
  std::vector<render::TrailStamp> out;
  if (!settings.trampling) {
    trampled.clear();
    return out;
  }
  std::map<std::uint32_t, glm::dvec2> now;
  for (const Trampler& t : tramplers) {
    if (!std::isfinite(t.x) || !std::isfinite(t.z) || !std::isfinite(t.radius) || t.radius <= 0.0f) continue;
    const glm::dvec2 p(t.x, t.z);
    const auto was = trampled.find(t.id);
    // A jump (over kTrailTeleport in one frame) stamps only where it lands.
    const glm::dvec2 from = was != trampled.end() && glm::distance(was->second, p) <= scene::kTrailTeleport ? was->second : p;
    out.push_back({from, p, std::min(t.radius, 5.0f)});
    now[t.id] = p;
  }
  trampled.swap(now);
  // Those whose path misses the trail's window round the eye leave nothing; of the rest the
  // nearest are drawn (render/TrailPass.h: kMaxStamps).
  const glm::dvec2 e(eye.x, eye.z);
  const auto distance = [&](const render::TrailStamp& s) {
    const glm::dvec2 seg = s.to - s.from;
    const double len2 = glm::dot(seg, seg);
    const double t = len2 > 1e-12 ? std::clamp(glm::dot(e - s.from, seg) / len2, 0.0, 1.0) : 0.0;
    return glm::distance(e, s.from + seg * t) - static_cast<double>(s.radius);
  };
  const double reach = scene::kTrailSize * 0.5 * 1.4143;  // the window's corner
  out.erase(std::remove_if(out.begin(), out.end(), [&](const render::TrailStamp& s) { return distance(s) > reach; }), out.end());
  std::stable_sort(out.begin(), out.end(), [&](const render::TrailStamp& a, const render::TrailStamp& b) { return distance(a) < distance(b); });
  if (out.size() > static_cast<std::size_t>(render::TrailPass::kMaxStamps)) out.resize(render::TrailPass::kMaxStamps);
  return out;
}

Meadow::Meadow() : impl_(std::make_unique<Impl>()) {}

Meadow::~Meadow() { destroy(); }

bool Meadow::create(std::string* error) {
  Impl& m = *impl_;
  destroy();
  std::string why;
  m.createdAt = nowSeconds();
  m.started = false;
  m.startError.clear();
  m.stats.startFrames = 0;
  m.stats.meadowReady = false;
  m.stats.meadowDrawn = false;
  m.startedPreviewAt = -1.0;
  m.startLogEntries.clear();
  m.startLogCount = m.framesSinceReady = 0;
  if (!m.renderer.create(m.settings, why, m.progressive && !m.settings.reference)) {
    m.renderer.release();
    if (error) *error = why;
    return false;
  }
  if (!m.meshes.create(why)) {
    m.renderer.release();
    if (error) *error = why;
    return false;
  }
  m.renderer.setMeshes(&m.meshes);
  m.graphicsReady = true;
  m.sceneBuilt = false;
  m.frameIndex = 0;
  m.lastWall = -1.0;  // the time without a context is no frame time
  m.syncScene();
  return true;
}

void Meadow::destroy() {
  Impl& m = *impl_;
  if (!m.graphicsReady) return;
  m.meshes.release();
  m.renderer.release();
  m.graphicsReady = false;
  m.sceneBuilt = false;
}

// Deleting objects of a lost WebGL context is a no-op; this forgets them so that nothing of the old
// context is used again.
void Meadow::contextLost() { destroy(); }

bool Meadow::created() const { return impl_->graphicsReady; }

Settings& Meadow::settings() { return impl_->settings; }
const Settings& Meadow::settings() const { return impl_->settings; }

std::vector<std::string> Meadow::set(const std::string& pairs) {
  // '&' separates pairs as a newline does (no value holds one); nothing is %-decoded.
  std::string lines = pairs;
  std::replace(lines.begin(), lines.end(), '&', '\n');
  return applySettings(impl_->settings, lines, false);
}

bool Meadow::ready(const View* view) {
  Impl& m = *impl_;
  if (!m.graphicsReady) return false;
  // While the programs compile, the terrain and the meadow round the eye are made ready.
  if (view && finiteView(*view)) {
    m.syncScene();
    m.follow(cameraOf(*view).eye);
  }
  // Without background compiles there is nothing to wait for: render() builds what it needs.
  // Before the full renderer exists, the start's picture is the next frame.
  if (!m.renderer.full()) return m.renderer.previewReady() || !gfx::Program::compilesInBackground();
  return m.renderer.prepare(m.settings) || !gfx::Program::compilesInBackground();
}

float Meadow::heightAt(double x, double z) const {
  Impl& m = *impl_;
  m.ensureTerrain();  // the next frame's ground (syncScene refills the GPU's copy before it draws)
  return m.terrain->heightAt(x, z);
}

float Meadow::surfaceAt(double x, double z) const {
  const float ground = heightAt(x, z);
  const Settings& s = impl_->settings;
  return s.water && !s.reference ? std::max(ground, s.waterLevel) : ground;
}

std::string Meadow::setHeightmapPng(const std::uint8_t* bytes, std::size_t size, const std::string& name,
                                    std::vector<std::string>* warnings) {
  Impl& m = *impl_;
  const double t0 = nowSeconds();
  std::vector<std::uint8_t> png(bytes, bytes + (bytes ? size : 0));
  scene::HeightmapDecode d =
      scene::decodeHeightmapPng(png.data(), png.size(), scene::toScene(m.settings.heightmapFormat), m.settings.heightmapRange.x,
                                m.settings.heightmapRange.y);
  const std::string error = m.useLand(std::move(d), std::move(png), name, warnings);
  m.landLoadMs = (nowSeconds() - t0) * 1000.0;
  return error;
}

std::string Meadow::setHeightmap(const float* heights, int width, int height, std::vector<std::string>* warnings) {
  return impl_->useLand(scene::heightmapFromArray(heights, width, height), {}, "", warnings);
}

void Meadow::clearHeightmap() {
  Impl& m = *impl_;
  m.settings.heightmap.clear();
  m.dropLand();
  m.ensureTerrain();
}

bool Meadow::hasHeightmap() const { return impl_->landGrid != nullptr; }

double Meadow::horizon() const {
  Impl& m = *impl_;
  m.ensureTerrain();
  scene::Clipmap c;
  c.setLevels(scene::levelsFor(*m.terrain));
  return c.horizon();
}
const std::string& Meadow::landError() const { return impl_->landError; }

std::string Meadow::landJson() const {
  Impl& m = *impl_;
  m.ensureTerrain();
  const scene::Terrain& t = *m.terrain;
  std::string warnings = "[";
  for (const std::string& w : m.landWarnings) warnings += (warnings.size() > 1 ? "," : "") + quoted(w);
  warnings += "]";
  std::string out = "{\"heightmap\":" + std::string(m.landGrid ? "true" : "false") + ",\"source\":" + quoted(m.landSource) +
                    ",\"minHeight\":" + num(t.minHeight()) + ",\"maxHeight\":" + num(t.maxHeight());
  if (const scene::Land* land = t.land()) {
    out += ",\"width\":" + std::to_string(land->grid().width) + ",\"height\":" + std::to_string(land->grid().height) +
           ",\"spacing\":" + num(land->spacing()) + ",\"mapMinHeight\":" + num(land->grid().minHeight) +
           ",\"mapMaxHeight\":" + num(land->grid().maxHeight) + ",\"west\":" + num(land->maxCorner().x) +
           ",\"east\":" + num(land->minCorner().x) + ",\"north\":" + num(land->maxCorner().y) +
           ",\"south\":" + num(land->minCorner().y) + ",\"bytes\":" +
           std::to_string(land->grid().metres.size() * sizeof(float) + m.landPng.size()) + ",\"loadMs\":" + num(m.landLoadMs);
  }
  return out + ",\"warnings\":" + warnings + ",\"error\":" + (m.landError.empty() ? "null" : quoted(m.landError)) + "}";
}

bool Meadow::fieldBounds(double* lo, double* hi) const {
  const Impl& m = *impl_;
  if (!m.settings.reference) return false;
  const scene::GrassLayout layout(m.settings.bladeCount, m.settings.terrainSize, static_cast<std::uint32_t>(m.settings.seed));
  if (lo) *lo = layout.fieldMin();
  if (hi) *hi = layout.fieldMin() + layout.fieldSide();
  return true;
}

void Meadow::setTramplers(const Trampler* tramplers, std::size_t count) {
  impl_->tramplers.assign(tramplers, tramplers + (tramplers ? count : 0));
}

MeshId Meadow::addMesh(const MeshDesc& mesh, std::string* error) {
  Impl& m = *impl_;
  const MeshId id = m.meshes.add(mesh, error);
  if (id == 0 || !mesh.clearsGrass || !mesh.positions) return id;
  // The footprint: the x, z bounds of what lies within half a metre of the mesh's lowest point.
  float lowest = 1e30f;
  for (int i = 0; i < mesh.vertexCount; ++i) lowest = std::min(lowest, mesh.positions[i * 3 + 1]);
  Impl::Footprint f;
  f.lo = glm::dvec2(1e300);
  f.hi = glm::dvec2(-1e300);
  for (int i = 0; i < mesh.vertexCount; ++i) {
    if (mesh.positions[i * 3 + 1] > lowest + 0.5f) continue;
    const glm::dvec2 p(mesh.positions[i * 3], mesh.positions[i * 3 + 2]);
    f.lo = glm::min(f.lo, p);
    f.hi = glm::max(f.hi, p);
  }
  m.footprints[id] = f;
  m.footprintClearing(id);
  return id;
}
void Meadow::setMeshTransform(MeshId id, const double objectToWorld[16]) {
  Impl& m = *impl_;
  m.meshes.setTransform(id, objectToWorld);
  auto it = m.footprints.find(id);
  if (it == m.footprints.end() || !objectToWorld) return;
  for (double v : std::vector<double>(objectToWorld, objectToWorld + 16))
    if (!std::isfinite(v)) return;
  std::copy(objectToWorld, objectToWorld + 16, it->second.model);
  m.footprintClearing(id);
}
void Meadow::setMeshVisible(MeshId id, bool visible) {
  Impl& m = *impl_;
  m.meshes.setVisible(id, visible);
  auto it = m.footprints.find(id);
  if (it == m.footprints.end()) return;
  it->second.visible = visible;
  m.footprintClearing(id);
}
void Meadow::removeMesh(MeshId id) {
  Impl& m = *impl_;
  m.meshes.remove(id);
  auto it = m.footprints.find(id);
  if (it == m.footprints.end()) return;
  if (it->second.clearing) m.growth.remove(it->second.clearing);
  m.footprints.erase(it);
}

// --- where the grass grows ------------------------------------------------------------------------

std::string Meadow::setGrassMapPng(const std::uint8_t* bytes, std::size_t size, const std::string& name,
                                   std::vector<std::string>* warnings) {
  Impl& m = *impl_;
  if (warnings) warnings->clear();
  const std::string label = name.empty() ? std::string("the grass map") : "grassMap '" + name + "'";
  const scene::PngChannels png = scene::decodePngChannels(bytes, bytes ? size : 0, 4097);
  if (!png.ok) return m.grassMapError = label + ": " + png.error + "; the grass map stays as it was";
  const std::size_t n = static_cast<std::size_t>(png.width) * png.height;
  std::vector<float> d(n), t, f;
  if (png.channels == 3) { t.resize(n); f.resize(n); }
  for (std::size_t i = 0; i < n; ++i) {
    d[i] = png.values[i * png.channels];
    if (png.channels == 3) { t[i] = png.values[i * 3 + 1]; f[i] = png.values[i * 3 + 2]; }
  }
  std::string error = setGrassMap(d.data(), png.width, png.height, t.empty() ? nullptr : t.data(), f.empty() ? nullptr : f.data());
  if (!error.empty()) return error;
  m.grassMapSource = name;
  m.settings.grassMap = name;
  return {};
}

std::string Meadow::setGrassMap(const float* density, int width, int height, const float* tall, const float* flowers,
                                std::vector<std::string>* warnings) {
  Impl& m = *impl_;
  if (warnings) warnings->clear();
  const auto fail = [&](const std::string& why) { return m.grassMapError = "the grass map: " + why + "; the grass map stays as it was"; };
  if (!density) return fail("no densities were given");
  if (width < 2 || height < 2 || width > 4097 || height > 4097)
    return fail("its size " + std::to_string(width) + " x " + std::to_string(height) + " is not 2 to 4097 samples a side");
  const std::size_t n = static_cast<std::size_t>(width) * height;
  auto map = std::make_shared<scene::GrassMapData>();
  map->width = width;
  map->height = height;
  for (const auto& [src, dst, what] : {std::make_tuple(density, &map->density, "density"), std::make_tuple(tall, &map->tall, "tall"),
                                       std::make_tuple(flowers, &map->flowers, "flowers")}) {
    if (!src) continue;
    dst->resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(src[i]))
        return fail(std::string(what) + "[row " + std::to_string(i / width) + ", column " + std::to_string(i % width) + "] is not a number");
      (*dst)[i] = std::clamp(src[i], 0.0f, 1.0f);
    }
  }
  return m.useGrassMap(std::move(map), "");
}

void Meadow::clearGrassMap() {
  Impl& m = *impl_;
  m.settings.grassMap.clear();
  m.grassMapSource.clear();
  m.grassMapError.clear();
  m.growth.setMap(nullptr, 0.0, glm::dvec2(0.0));
}

std::vector<std::uint8_t> Meadow::grassMapPng() const {
  const Impl& m = *impl_;
  const scene::GrassMapData* map = m.growth.map();
  if (!map) return {};
  const bool shares = !map->tall.empty();
  std::vector<std::uint8_t> px(static_cast<std::size_t>(map->width) * map->height * (shares ? 4 : 1));
  const auto byte = [](float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  for (std::size_t i = 0; i < map->density.size(); ++i) {
    if (!shares) { px[i] = byte(map->density[i]); continue; }
    px[i * 4] = byte(map->density[i]);
    px[i * 4 + 1] = byte(map->tall[i]);
    px[i * 4 + 2] = byte(map->flowers[i]);
    px[i * 4 + 3] = 255;
  }
  return scene::encodePng(map->width, map->height, shares ? 4 : 1, px);
}

void Meadow::paintGrass(double x, double z, float radius, float density) {
  Impl& m = *impl_;
  if (!std::isfinite(x) || !std::isfinite(z) || !std::isfinite(radius) || !std::isfinite(density) || radius <= 0.0f) return;
  m.ensureGrowth();
  if (!m.growth.hasMap() && !m.landGrid && m.settings.grassMapSize <= 0.0f) {
    // No land to paint over: a field of 512 m round the first stroke, kept in the settings so
    // that the map (grassMapPng) and they give the same meadow again.
    m.settings.grassMapSize = 512.0f;
    m.settings.grassMapCenter = Float2{static_cast<float>(std::round(x)), static_cast<float>(std::round(z))};
  }
  const Impl::MapPlace p = m.growth.hasMap() ? m.mapPlace : m.placeOf();
  const bool made = !m.growth.hasMap();
  m.growth.paint(x, z, radius, density, p.size, p.centre, std::max(0.25, p.size / 4096.0));
  if (made) m.mapPlace = p;
}

ClearingId Meadow::addClearing(const Clearing& c, std::string* error) {
  Impl& m = *impl_;
  const auto fail = [&](const std::string& why) {
    if (error) *error = why;
    return ClearingId{0};
  };
  scene::ClearingShape s;
  s.centre = glm::dvec2(c.x, c.z);
  s.margin = c.margin;
  if (!std::isfinite(c.x) || !std::isfinite(c.z) || !std::isfinite(c.margin) || c.margin < 0.0f)
    return fail("a clearing's x, z and margin must be finite numbers (margin 0 or more)");
  if (c.shape == Clearing::Shape::Circle) {
    if (!(c.radius > 0.0f) || !std::isfinite(c.radius)) return fail("a circle's radius must be more than 0 metres");
    s.kind = scene::ClearingShape::Kind::Circle;
    s.radius = c.radius;
  } else if (c.shape == Clearing::Shape::Rect) {
    if (!(c.width > 0.0f) || !(c.depth > 0.0f) || !std::isfinite(c.width) || !std::isfinite(c.depth) || !std::isfinite(c.angle))
      return fail("a rectangle's width and depth must be more than 0 metres and its angle a number");
    s.kind = scene::ClearingShape::Kind::Rect;
    s.width = c.width;
    s.depth = c.depth;
    s.angle = c.angle;
  } else {
    if (c.points.size() < 2 || c.points.size() % 2) return fail("a path needs points as x, z pairs, at least one");
    if (!(c.pathWidth > 0.0f) || !std::isfinite(c.pathWidth)) return fail("a path's width must be more than 0 metres");
    s.kind = scene::ClearingShape::Kind::Path;
    s.pathWidth = c.pathWidth;
    for (std::size_t i = 0; i + 1 < c.points.size(); i += 2) {
      if (!std::isfinite(c.points[i]) || !std::isfinite(c.points[i + 1])) return fail("a path's points must be finite numbers");
      s.points.emplace_back(c.points[i], c.points[i + 1]);
    }
  }
  if (error) error->clear();
  return m.growth.add(s);
}

bool Meadow::removeClearing(ClearingId id) { return impl_->growth.remove(id); }

GrassSample Meadow::grassAt(double x, double z) const {
  Impl& m = *impl_;
  GrassSample out;
  if (!std::isfinite(x) || !std::isfinite(z)) return out;
  m.ensureTerrain();
  m.ensureGrowth();
  const scene::Terrain& t = *m.terrain;
  const float h = t.heightAt(x, z);
  const glm::vec3 n = t.normalAt(x, z);
  const float slopeTan = std::sqrt(n.x * n.x + n.z * n.z) / std::max(n.y, 0.05f);
  const auto smooth = [](float a, float b, float v) {
    const float k = std::clamp((v - a) / (b - a), 0.0f, 1.0f);
    return k * k * (3.0f - 2.0f * k);
  };
  // The land's rules and rock, as shaders/land.glsl has them.
  const float lo = m.settings.grassHeightRange.x, hi = m.settings.grassHeightRange.y;
  const float margin = std::clamp(0.05f * (hi - lo), 2.0f, 50.0f);
  float rule = smooth(lo, lo + margin, h) * (1.0f - smooth(hi - margin, hi, h));
  const float maxSlope = std::clamp(m.settings.grassMaxSlope, 0.0f, 90.0f);
  if (maxSlope < 90.0f) {
    const float t0 = std::tan(glm::radians(std::max(maxSlope - 5.0f, 0.0f)));
    rule *= 1.0f - smooth(t0, std::max(std::tan(glm::radians(maxSlope)), t0 + 1e-4f), slopeTan);
  }
  if (t.land()) rule *= 1.0f - smooth(0.84f, 1.19f, slopeTan);
  rule *= scene::shoreGrowth(m.settings.water, m.settings.waterLevel, h);
  const scene::Growth g = m.growth.at(x, z);
  out.density = m.settings.bladeCount > 0 ? std::clamp(rule * g.density, 0.0f, 1.0f) : 0.0f;
  // The blades' mean height: the base height, taller where the map asks for tall grass.
  const float tall = g.tall >= 0.0f ? g.tall : 0.1f;
  out.height = out.density > 0.0f ? scene::kBladeBaseHeight * (1.0f + 0.7f * tall) : 0.0f;
  // Trampled: the strongest push left of what walked here lately, sprung back since.
  const double now = m.lastClock ? *m.lastClock : 0.0;
  const glm::dvec2 p(x, z);
  for (const Impl::PastStamp& ps : m.pastStamps) {
    const glm::dvec2 seg = ps.stamp.to - ps.stamp.from;
    const double len2 = glm::dot(seg, seg);
    const double k = len2 > 1e-12 ? std::clamp(glm::dot(p - ps.stamp.from, seg) / len2, 0.0, 1.0) : 0.0;
    const float d = static_cast<float>(glm::distance(p, ps.stamp.from + seg * k));
    const float strength = 1.0f - smooth(0.45f * ps.stamp.radius, ps.stamp.radius, d);
    out.trampled = std::max(out.trampled, strength * std::exp(-static_cast<float>(now - ps.clock) / scene::kTrailSpringTime));
  }
  if (out.density <= 0.0f) out.trampled = 0.0f;
  return out;
}

Pick Meadow::pick(double x, double y) {
  Impl& m = *impl_;
  Pick out;
  const Impl::Drawn& d = m.drawn;
  if (!m.graphicsReady || !d.valid || !std::isfinite(x) || !std::isfinite(y) || x < 0.0 || y < 0.0 || x >= d.width ||
      y >= d.height)
    return out;
  // The scene's texel under the output's pixel (the scene may be drawn at another resolution).
  const int sx = std::min(static_cast<int>(x * d.sceneWidth / d.width), d.sceneWidth - 1);
  const int sy = std::min(static_cast<int>(y * d.sceneHeight / d.height), d.sceneHeight - 1);
  const int row = d.sceneHeight - 1 - sy;  // GL counts rows from the bottom
  const double depth = m.renderer.depthAt(sx, row);
  if (depth < 0.0 || depth >= 1.0) return out;
  const glm::dvec4 ndc((sx + 0.5) / d.sceneWidth * 2.0 - 1.0, (row + 0.5) / d.sceneHeight * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
  const glm::dvec4 p = glm::inverse(d.viewProj) * ndc;
  if (std::abs(p.w) < 1e-300) return out;
  const glm::dvec3 world = glm::dvec3(p) / p.w + d.origin;
  out.hit = true;
  out.x = world.x;
  out.y = world.y;
  out.z = world.z;
  out.distance = glm::distance(world, d.eye);
  return out;
}

void Meadow::render(const View& view, const Target& target, double seconds) {
  Impl& m = *impl_;
  if (!m.graphicsReady) return;
  if (!finiteView(view)) {
    if (!m.warnedView)
      std::fprintf(stderr, "[grass] render: the view or projection holds a value that is not finite, or the projection "
                           "is not a perspective one; the frame was not drawn\n");
    m.warnedView = true;
    return;
  }
  // The clocks: the wall time between frames for renderScale=auto, the caller's clock for the rest.
  const double wall = nowSeconds();
  const float frameMs = m.lastWall >= 0.0 ? static_cast<float>((wall - m.lastWall) * 1000.0) : 0.0f;
  m.lastWall = wall;
  const double clock = std::isfinite(seconds) ? seconds : 0.0;
  const float dt = m.lastClock ? static_cast<float>(std::clamp(clock - *m.lastClock, 0.0, static_cast<double>(scene::kTrailMaxDt))) : 0.0f;
  // The wetness follows the clock's whole step (drying takes minutes; a caller may jump the clock
  // ahead). The first frame, or a clock set back (a caller starting its clock over), starts it where
  // the rain now takes it: the meadow cannot know the weather before.
  if (m.wetness < 0.0f || !m.lastClock || clock < *m.lastClock) m.wetness = scene::wetnessFor(m.settings.rain);
  else m.wetness = scene::wetnessAfter(m.wetness, m.settings.rain, std::max(clock - *m.lastClock, 0.0));
  m.lastClock = clock;
  m.time = static_cast<float>(clock);

  // The day passes on the caller's clock (a clock held still stops it).
  if (m.settings.daySpeed > 0.0f && dt > 0.0f) {
    m.settings.timeOfDay = scene::advanceClock(m.settings.timeOfDay, m.settings.daySpeed, dt);
    scene::placeSunOnPath(m.settings);
  }
  m.syncScene();

  const int w = std::max(target.width, 1), h = std::max(target.height, 1);
  // The scene resolution: the output size x renderScale (or the auto scale), within what a texture
  // may be.
  const float scale = m.scaleFor(frameMs);
  m.sceneScale = scale;
  const int sw = std::clamp(static_cast<int>(std::lround(w * scale)), 1, m.renderer.maxFramebufferSize());
  const int sh = std::clamp(static_cast<int>(std::lround(h * scale)), 1, m.renderer.maxFramebufferSize());

  const scene::Camera world = cameraOf(view);
  m.lastEye = world.eye;
  const std::vector<scene::MeadowTile>& tiles = m.follow(world.eye);
  const scene::Camera camera = world.relativeTo(m.origin);
  render::FrameContext ctx{m.settings, camera, *m.terrain, m.layout, tiles, m.clipmap, m.origin,
                           scene::makeLight(m.settings, *m.terrain, m.origin), {}, {}, {}, sw, sh, m.time, {}};
  ctx.dt = dt;
  ctx.wetness = m.wetness;
  ctx.terrainGeneration = m.terrainGeneration;
  ctx.growthShares = m.growth.sharesGeneration();
  ctx.writeDepth = target.depth;
  m.renderer.updateGrowth(m.growth, world.eye.x, world.eye.z);
  ctx.stamps = m.stamps(world.eye);
  // What trampled lately, for grassAt() (a push springs back to under 1 % in five spring times).
  m.pastStamps.erase(std::remove_if(m.pastStamps.begin(), m.pastStamps.end(),
                                    [&](const Impl::PastStamp& p) { return clock - p.clock > 5.0 * scene::kTrailSpringTime || p.clock > clock; }),
                     m.pastStamps.end());
  for (const render::TrailStamp& st : ctx.stamps) m.pastStamps.push_back({st, clock});
  ctx.screenDensity = scene::ScreenDensity::forScreen(m.layout.density(), sh, camera.fovY);
  // The view in render space: the caller's (double) view with the origin moved into it.
  glm::dmat4 v;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) v[c][r] = view.view[c * 4 + r];
  ctx.view = glm::mat4(v * glm::translate(glm::dmat4(1.0), m.origin));
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) ctx.projection[c][r] = view.projection[c * 4 + r];
  ctx.unjitteredViewProj = ctx.projection * ctx.view;
  ctx.frameIndex = m.frameIndex;
  if (m.settings.antiAliasing == AntiAliasing::Taa)
    ctx.projection = scene::jitteredProjection(ctx.projection, scene::jitterPixels(m.frameIndex), sw, sh);
  ctx.viewProj = ctx.projection * ctx.view;

  // What the passes take for granted and never set: whatever the caller left enabled is turned off.
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_RASTERIZER_DISCARD);
  glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glDisable(GL_SAMPLE_COVERAGE);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glFrontFace(GL_CCW);
  glDepthRangef(0.0f, 1.0f);
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
  glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
  gfx::Framebuffer::setOutput(target.framebuffer);
  // The start (setProgressiveStart): the first frame is the start's picture (render/PreviewPass.h);
  // the next makes the full renderer's objects and starts its programs' compiles, and shows the
  // picture again; it stays while the driver compiles in the background (at most 8 s); then the
  // meadow's frame takes over and its blades grow in.
  bool preview = false;
  if (!m.started) {
    const bool wanted = m.progressive && !target.depth && !m.settings.reference && m.startError.empty() && m.renderer.canPreview();
    if (!wanted || m.stats.startFrames > 0) {
      std::string why;
      if (!m.renderer.full() && !m.renderer.startFull(m.settings, why)) {
        if (m.startError != why) std::fprintf(stderr, "[grass] the meadow's renderer could not be made: %s\n", why.c_str());
        m.startError = why;
        gfx::Framebuffer::setOutput(0);
        return;
      }
    }
    if (wanted) {
      if (m.startedPreviewAt < 0.0) m.startedPreviewAt = wall;
      const bool waiting = m.stats.startFrames < 2 ||
                           (gfx::Program::compilesInBackground() && !m.renderer.prepare(m.settings) && wall - m.startedPreviewAt < 8.0);
      preview = waiting;
    }
  }
  const bool wantCapture = m.capture.requested;
  if (preview) {
    if (!m.renderer.renderPreview(ctx, w, h)) {
      // No start's picture (its target could not be made): the full meadow from now on.
      std::fprintf(stderr, "[grass] the start's picture could not be drawn: %s\n", m.renderer.error().c_str());
      m.startError = m.renderer.error();
    }
    ++m.stats.startFrames;
    if (wantCapture && m.captureAnyFrame) m.renderer.readOutput(m.capture, w, h);
    m.logStart("start", 0.0f, w, h);
  } else {
    if (!m.started) {
      m.started = true;
      m.grown = m.stats.startFrames > 0 ? 0.0f : 1.0f;
    }
    // The blades grow in over about half a second of the wall clock, in at most a few frames of a
    // slow one (a frame of its own for each step of at most a half).
    const float grow = m.grown * m.grown * (3.0f - 2.0f * m.grown);
    ctx.growIn = grow;
    const bool full = m.grown >= 1.0f;
    m.renderer.render(ctx, w, h, full || m.captureAnyFrame ? &m.capture : nullptr);
    m.logStart(full ? "meadow" : "growing", grow, w, h);
    if (!full) m.grown = std::min(1.0f, m.grown + std::clamp(frameMs / 600.0f, 1.0f / 40.0f, 0.5f));
    if (full && m.stats.meadowReady) ++m.framesSinceReady;
    if (full) m.stats.meadowReady = true;
    m.stats.meadowDrawn = true;
    m.drawn = {true, glm::dmat4(ctx.viewProj), m.origin, world.eye, w, h, sw, sh};
  }
  // What the caller finds (docs/EMBEDDING.md): its target bound, no blending, depth test, culling
  // or scissor, depth writes on, no program or vertex array bound.
  gfx::Framebuffer::bindDefault();
  glViewport(0, 0, w, h);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glUseProgram(0);
  glBindVertexArray(0);
  gfx::Framebuffer::setOutput(0);
  if (m.capture.ready) {
    // Moved, not copied: one read-back buffer is alive at a time.
    m.publicCapture.width = m.capture.width;
    m.publicCapture.height = m.capture.height;
    m.publicCapture.rgba = std::move(m.capture.rgba);
    m.capture.rgba.clear();
    m.capture.ready = false;
    m.captureReady = true;
  }

  Stats& s = m.stats;
  s.instances = ctx.counters.instances;
  s.vertices = ctx.counters.vertices;
  s.drawCalls = ctx.counters.drawCalls;
  s.bladesDrawn = ctx.bladesDrawn;
  s.sceneWidth = sw;
  s.sceneHeight = sh;
  s.renderScale = scale;
  s.gpuTimers = m.renderer.timer().available();
  for (int p = 0; p < render::kPassCount; ++p) s.gpuMs[p] = m.renderer.timer().ms(p);
  std::copy(ctx.counters.lodInstances, ctx.counters.lodInstances + scene::kLodCount, m.lodInstances);
  m.multiDraw = ctx.multiDraw;
  ++m.frameIndex;
}

const Stats& Meadow::stats() const { return impl_->stats; }
float Meadow::wetness() const { return std::max(impl_->wetness, 0.0f); }
const std::string& Meadow::rendererName() const { return impl_->renderer.rendererName(); }
int Meadow::maxFramebufferSize() const { return impl_->renderer.maxFramebufferSize(); }
const std::string& Meadow::error() const {
  const Impl& m = *impl_;
  if (!m.startError.empty() && !m.renderer.full()) return m.startError;
  if (!m.renderer.shaderError().empty()) return m.renderer.shaderError();
  if (!m.grassError.empty()) return m.grassError;
  return m.meshes.error().empty() ? m.noError : m.meshes.error();
}
const std::string& Meadow::shaderError() const { return impl_->renderer.shaderError(); }

void Meadow::setProgressiveStart(bool on) { impl_->progressive = on; }
void Meadow::setStartLog(bool on) { impl_->startLog = on; }
std::string Meadow::startLogJson() const { return "[" + impl_->startLogEntries + "]"; }

void Meadow::Impl::logStart(const char* kind, float grow, int w, int h) {
  if (!startLog || startLogCount >= 64 || framesSinceReady >= 3) return;
  ++startLogCount;
  std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * h * 4);
  gfx::Framebuffer::bindDefault();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  // GL's rows start at the bottom: the top third is the last rows.
  double top[3] = {0, 0, 0}, bottom[3] = {0, 0, 0};
  std::size_t nTop = 0, nBottom = 0, black = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint8_t* p = px.data() + (static_cast<std::size_t>(y) * w + x) * 4;
      if (p[0] < 8 && p[1] < 8 && p[2] < 8) ++black;
      double* sum = y >= h - h / 3 ? top : y < h / 3 ? bottom : nullptr;
      if (!sum) continue;
      for (int c = 0; c < 3; ++c) sum[c] += p[c];
      ++(sum == top ? nTop : nBottom);
    }
  const auto rgb = [](const double* v, std::size_t n) {
    const double d = static_cast<double>(std::max<std::size_t>(n, 1));
    return "[" + num(v[0] / d) + "," + num(v[1] / d) + "," + num(v[2] / d) + "]";
  };
  if (!startLogEntries.empty()) startLogEntries += ",";
  startLogEntries += "{\"frame\":" + std::to_string(startLogCount - 1) + ",\"ms\":" + num((nowSeconds() - createdAt) * 1000.0) +
                     ",\"kind\":\"" + kind + "\",\"grow\":" + num(grow) + ",\"top\":" + rgb(top, nTop) +
                     ",\"bottom\":" + rgb(bottom, nBottom) + ",\"black\":" +
                     num(static_cast<double>(black) / static_cast<double>(std::max(w * h, 1))) + "}";
}

void Meadow::requestCapture(bool coverage, bool anyFrame) {
  Impl& m = *impl_;
  m.captureAnyFrame = anyFrame;
  m.capture.requested = true;
  m.capture.coverage = coverage;
  m.capture.ready = false;
  m.captureReady = false;
}

const Capture* Meadow::capture() const { return impl_->captureReady ? &impl_->publicCapture : nullptr; }

bool Meadow::takeCapture(Capture* out) {
  Impl& m = *impl_;
  if (!m.captureReady || !out) return false;
  *out = std::move(m.publicCapture);
  m.publicCapture = Capture();
  m.captureReady = false;
  return true;
}

void Meadow::setEagerShaders(bool eager) { gfx::Program::setEager(eager); }

// The blade cache (render/BladeCache.h): its pool, what this frame built and drew from it.
std::string Meadow::bladeCacheJson() const {
  const Impl& m = *impl_;
  const render::BladeCache& c = m.renderer.grass().cache();
  const auto& pool = c.poolStats();
  const auto& f = c.frameStats();
  const auto u = [](std::uint64_t v) { return std::to_string(v); };
  return std::string("{\"on\":") + (m.settings.bladeCache && !m.settings.reference && c.error().empty() ? "true" : "false") +
         ",\"budgetBytes\":" + u(render::BladeCache::kBudgetBytes) + ",\"bytesUsed\":" + u(c.bytesUsed()) +
         ",\"tiles\":" + u(pool.tiles) + ",\"builds\":" + u(pool.builds) + ",\"recordsBuilt\":" + u(pool.built) +
         ",\"evictions\":" + u(pool.evictions) + ",\"frameBuilds\":" + u(f.builds) + ",\"frameRecordsBuilt\":" + u(f.built) +
         ",\"cachedDraws\":" + u(f.cachedDraws) + ",\"directDraws\":" + u(f.directDraws) +
         ",\"tilesWanted\":" + u(f.tilesWanted) + ",\"tilesHeld\":" + u(f.tilesHeld) + "}";
}

// The sky (scene/Sky.h, render/AtmospherePass.h): where the sun stands, the light and exposure the
// frame used, and how often the atmosphere's LUTs were drawn.
std::string Meadow::skyJson() const {
  const Impl& m = *impl_;
  const scene::SkyLight sky = scene::skyLight(m.settings);
  const glm::vec2 sun = scene::pitchYawOf(sky.sunDirection);
  const auto& counts = m.renderer.atmosphere().counts();
  return "{\"timeOfDay\":" + num(m.settings.timeOfDay) + ",\"sunPitch\":" + num(sun.x) + ",\"sunYaw\":" + num(sun.y) +
         ",\"exposure\":" + num(sky.exposure) + ",\"illuminance\":" + num(sky.illuminance) +
         ",\"moonLights\":" + (sky.moonLights ? "true" : "false") + ",\"airLuts\":" + std::to_string(counts.air) +
         ",\"skyLuts\":" + std::to_string(counts.sky) + ",\"cloudCover\":" + num(scene::cloudCoverOf(m.settings)) +
         ",\"overcast\":" + num(scene::overcastOf(m.settings.rain)) + ",\"wetness\":" + num(wetness()) +
         ",\"rainDrops\":" + std::to_string(m.renderer.rain().dropsDrawn()) + "}";
}

Lighting Meadow::lighting() const {
  const Impl& m = *impl_;
  const scene::SkyLight sky = scene::skyLight(m.settings);
  Lighting l;
  const glm::vec3 dir = sky.moonLights ? sky.moonDirection : sky.sunDirection;
  const glm::vec3 color = (sky.moonLights ? sky.moonGround : sky.sunGround) * sky.exposure;
  // The sky's light: its illuminance on a level surface (relative to the sun above the air, as the
  // sun's colours are) over pi, in the clear sky's blue, greyer as the rain's overcast closes it.
  const float overcast = scene::overcastOf(m.settings.rain);
  const glm::vec3 tint = glm::mix(glm::vec3(0.78f, 0.92f, 1.3f), glm::vec3(1.0f), overcast);
  glm::vec3 skyLight = tint * ((sky.skyIlluminance + sky.twilightFill) * sky.exposure * m.settings.lightIntensity / 3.14159265f);
  // Better, once the GPU has worked it out: the atmosphere's own (the sky's colour as it lights the
  // meadow), under the overcast as sky.glsl's skyAmbient() has it, plus the twilight's fill.
  glm::vec3 clear;
  if (m.graphicsReady && m.renderer.atmosphere().readAmbient(&clear)) {
    const scene::Overcast deck = scene::overcastFor(m.settings, sky);
    skyLight = glm::mix(clear, deck.zenith * (5.0f / 6.0f), deck.amount) +
               glm::vec3(0.80f, 1.01f, 1.45f) * (sky.twilightFill * sky.exposure / 3.14159265f);
  }
  // From below: the lit meadow, as lighting.frag has it (its green, a sixth of what falls on it).
  const glm::vec3 groundLight = (skyLight + color * std::max(dir.y, 0.0f) / 3.14159265f) * glm::vec3(0.16f, 0.18f, 0.08f);
  for (int i = 0; i < 3; ++i) {
    l.direction[i] = dir[i];
    l.color[i] = color[i];
    l.sky[i] = skyLight[i];
    l.ground[i] = groundLight[i];
  }
  l.exposure = sky.exposure;
  l.ambientOcclusion = m.settings.ambientOcclusion;
  l.moon = sky.moonLights;
  // The height fog as shaders/fog.glsl has it, along a level line near the camera: the mist thinning
  // every 3 m above its base, the haze every 120 m; its light the sky's from all round and the
  // light's (3 % of it all round, the rest by the phase function), dimmed under the overcast.
  // The height taken: half way down from the camera to the ground under it (at most 1.5 m down),
  // where the line to a thing standing near the camera runs.
  const scene::HeightFog fog = scene::heightFog(m.settings, *m.terrain, m.lastEye);
  const double below = std::max(m.lastEye.y - m.terrain->heightAt(m.lastEye.x, m.lastEye.z), 0.0);
  const double h0 = m.lastEye.y - std::min(below * 0.5, 1.5) - fog.base;
  l.fogExtinction = static_cast<float>(fog.mist * std::exp(std::clamp(-h0 / 3.0, -60.0, 10.0)) +
                                       fog.haze * std::exp(std::clamp(-h0 / 120.0, -60.0, 10.0)));
  const scene::Overcast deck = scene::overcastFor(m.settings, sky);
  const glm::vec3 glow = color * ((dir.y > 0.0f ? 1.0f : 0.0f) * (1.0f - deck.block * deck.amount));
  for (int i = 0; i < 3; ++i) {
    l.fogColor[i] = skyLight[i] + 0.03f * glow[i];
    l.fogGlow[i] = glow[i];
  }
  return l;
}

std::string Meadow::lightingJson() const {
  const Lighting l = lighting();
  const auto v3 = [](const float* v) { return "[" + num(v[0]) + "," + num(v[1]) + "," + num(v[2]) + "]"; };
  return "{\"direction\":" + v3(l.direction) + ",\"color\":" + v3(l.color) + ",\"sky\":" + v3(l.sky) + ",\"ground\":" +
         v3(l.ground) + ",\"exposure\":" + num(l.exposure) + ",\"ambientOcclusion\":" + num(l.ambientOcclusion) +
         ",\"moon\":" + (l.moon ? "true" : "false") + ",\"fogExtinction\":" + num(l.fogExtinction) +
         ",\"fogColor\":" + v3(l.fogColor) + ",\"fogGlow\":" + v3(l.fogGlow) + "}";
}

std::string Meadow::statsJson() const {
  const Impl& m = *impl_;
  const Stats& s = m.stats;
  std::string gpu = "null";
  if (s.gpuTimers) {
    gpu = "{";
    for (int p = 0; p < render::kPassCount; ++p) {
      if (p) gpu += ",";
      gpu += "\"" + m.renderer.timer().names()[p] + "\":" + (s.gpuMs[p] < 0 ? std::string("null") : num(s.gpuMs[p]));
    }
    gpu += "}";
  }
  std::string renderer;
  for (char ch : m.renderer.rendererName())
    if (ch != '"' && ch != '\\' && static_cast<unsigned char>(ch) >= 0x20) renderer += ch;
  const auto u = [](std::uint64_t v) { return std::to_string(v); };
  return "{\"instancesDrawn\":" + u(s.instances) + ",\"verticesDrawn\":" + u(s.vertices) + ",\"drawCalls\":" + u(s.drawCalls) +
         ",\"bladeCount\":" + u(static_cast<std::uint64_t>(m.layout.count)) + ",\"bladesDrawn\":" + u(s.bladesDrawn) +
         ",\"mode\":\"" + (m.settings.reference ? "reference" : "optimized") + "\"" +
         ",\"terrainSize\":" + num(m.settings.terrainSize) + ",\"tiles\":" + u(m.tileCount) +
         ",\"bytesPerBlade\":" + u(m.settings.reference ? m.renderer.grass().referenceBytesPerBlade() : 0) +
         ",\"lodInstances\":[" + u(m.lodInstances[0]) + "," + u(m.lodInstances[1]) + "," + u(m.lodInstances[2]) + "]" +
         ",\"multiDraw\":" + (m.multiDraw ? "true" : "false") + ",\"floatNormals\":" + (m.renderer.floatNormals() ? "true" : "false") +
         ",\"gpuMs\":" + gpu + ",\"bladeCache\":" + bladeCacheJson() + ",\"sky\":" + skyJson() +
         ",\"shadowTerrainRenders\":" + u(m.renderer.shadowTerrainRenders()) +
         ",\"meshes\":" + u(m.meshes.count()) +
         ",\"sceneWidth\":" + std::to_string(s.sceneWidth) + ",\"sceneHeight\":" + std::to_string(s.sceneHeight) +
         ",\"renderScale\":" + num(m.sceneScale) + ",\"autoScale\":" + (m.autoScaleOn ? "true" : "false") +
         ",\"autoScaleChanges\":" + u(m.autoScaleOn ? m.autoScale.changes() : 0) +
         ",\"autoScaleRange\":" +
         (m.autoScaleOn ? "[" + num(m.autoScale.config().minScale) + "," + num(m.autoScale.config().maxScale) + "]" : std::string("null")) +
         ",\"autoScaleGoalMs\":" + (m.autoScaleOn ? num(m.autoScale.goalMs()) : std::string("null")) +
         ",\"targetFrameMs\":" + num(m.settings.targetFrameMs) + ",\"time\":" + num(m.time) +
         ",\"renderer\":\"" + renderer + "\"" + ",\"programsCompiled\":" + u(gfx::Program::compiledCount()) +
         ",\"shaders\":\"" + (gfx::Program::eager() ? "eager" : "lazy") + "\"" +
         ",\"parallelShaderCompile\":" + (gfx::Program::compilesInBackground() ? "true" : "false") +
         ",\"startFrames\":" + std::to_string(s.startFrames) + ",\"meadowReady\":" + (s.meadowReady ? "true" : "false") +
         ",\"error\":" + (error().empty() ? "null" : quoted(error())) + "}";
}

// --- settings helpers of the public API ------------------------------------------------------------

std::vector<std::string> qualityNames() {
  std::vector<std::string> out;
  for (const auto& level : scene::qualityLevels()) out.push_back(level.name);
  out.push_back(scene::qualityName(Quality::Custom));
  return out;
}

bool applyQuality(Settings& s, const std::string& name) {
  const std::optional<Quality> q = scene::parseQuality(name);
  if (!q) return false;
  scene::applyQuality(s, *q);
  return true;
}

std::string qualityOf(const Settings& s) { return scene::qualityName(scene::qualityOf(s)); }
std::string qualityLevelsJson() { return scene::qualityLevelsJson(); }
void placeSunOnPath(Settings& s) { scene::placeSunOnPath(s); }

Daylight daylightOf(const Settings& s) {
  const scene::Daylight d = scene::daylight(s.latitude, scene::solarDeclination(static_cast<float>(s.dayOfYear)));
  Daylight out;
  out.sunrise = d.sunrise;
  out.sunset = d.sunset;
  out.polarDay = d.polarDay;
  out.polarNight = d.polarNight;
  return out;
}

std::string dateOfDay(std::int64_t dayOfYear) {
  static const int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  static const char* kMonths[12] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
  int d = static_cast<int>(std::clamp<std::int64_t>(dayOfYear, 1, 365));
  int m = 0;
  while (d > kDays[m]) d -= kDays[m++];
  return std::to_string(d) + " " + kMonths[m];
}

}  // namespace grass
