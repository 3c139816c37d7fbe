#include "render/GrassRenderer.h"

#include "render/AtmospherePass.h"

#include "render/ClipmapTerrain.h"
#include "scene/Clumps.h"
#include "scene/Materials.h"
#include "scene/Sky.h"
#include "scene/Trail.h"
#include "scene/Water.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace render {

namespace {
struct BladeVertex {
  glm::vec3 position;  // x across [-0.5, 0.5], y along [0, 1]
  glm::vec2 texCoord;
};
}  // namespace

void GrassRenderer::create() {
  // The report's blade: 5 vertices, position + texture coordinate, 3 triangles.
  const std::vector<BladeVertex> vertices = {
      {{-0.5f, 0.0f, 0.0f}, {0.0f, 0.0f}},  {{0.5f, 0.0f, 0.0f}, {1.0f, 0.0f}},
      {{-0.36f, 0.55f, 0.0f}, {0.14f, 0.55f}}, {{0.36f, 0.55f, 0.0f}, {0.86f, 0.55f}},
      {{0.0f, 1.0f, 0.0f}, {0.5f, 1.0f}},
  };
  const std::vector<std::uint16_t> indices = {0, 1, 2, 1, 3, 2, 2, 3, 4};
  gfx::VertexFormat vertexFormat;
  vertexFormat.add<float>(3);  // position
  vertexFormat.add<float>(2);  // texCoord
  gfx::VertexFormat instanceFormat;
  instanceFormat.add<float>(3);  // position (root)
  instanceFormat.add<float>(1);  // rotation
  instanceFormat.add<float>(1);  // heightMultiplier
  reference_ = std::make_unique<gfx::Mesh>("grass (reference)");
  reference_->addSubmesh(vertexFormat, vertices, indices, instanceFormat, std::vector<scene::BladeInstance>{});

  // The levels of detail: the same attributes, no instance stream.
  lods_ = std::make_unique<gfx::Mesh>("grass LODs");
  for (int lod = 0; lod < scene::kLodCount; ++lod) {
    std::vector<scene::BladeVertex2D> v2;
    std::vector<std::uint16_t> idx;
    scene::makeBlade(scene::kLodSegments[lod], v2, idx);
    std::vector<BladeVertex> v;
    for (const auto& p : v2) v.push_back({{p.x, p.y, 0.0f}, {p.u, p.v}});
    lodVertices_[lod] = static_cast<int>(v.size());
    // kBladesPerInstance blades an instance, the blade's slot in its position's z.
    std::vector<BladeVertex> bundle;
    std::vector<std::uint16_t> bundleIdx;
    for (int slot = 0; slot < kBladesPerInstance; ++slot) {
      for (auto b : v) {
        b.position.z = static_cast<float>(slot);
        bundle.push_back(b);
      }
      for (auto i : idx) bundleIdx.push_back(static_cast<std::uint16_t>(i + slot * v.size()));
    }
    lods_->addSubmesh(vertexFormat, bundle, bundleIdx);
  }
  cache_.create();

  scene::GrassMaterial m = scene::makeGrassMaterial(16, 64);
  gfx::TextureDesc d;
  d.width = m.albedo.width;
  d.height = m.albedo.height;
  d.internalFormat = GL_SRGB8_ALPHA8;
  d.minFilter = GL_LINEAR_MIPMAP_LINEAR;
  d.mipmaps = true;
  albedo_ = gfx::Texture(d, "grass albedo", m.albedo.rgba.data());
  d.internalFormat = GL_RGBA8;
  material_ = gfx::Texture(d, "grass material", m.material.rgba.data());
}

void GrassRenderer::setSeed(std::uint32_t seed) {
  if (clumpMap_ && seed == mapSeed_) return;
  const scene::MeadowMaps maps = scene::makeMeadowMaps(seed);
  gfx::TextureDesc d;
  d.width = d.height = scene::kClumpMapTexels;
  d.wrap = GL_REPEAT;
  d.minFilter = d.magFilter = GL_NEAREST;  // a texel is one clump's: never blend two
  clumpMap_ = gfx::Texture(d, "meadow clump map", maps.clumps.data());
  d.width = d.height = scene::kPatchMapTexels;
  d.minFilter = d.magFilter = GL_LINEAR;   // smooth noise
  patchMap_ = gfx::Texture(d, "meadow patch map", maps.patches.data());
  mapSeed_ = seed;
}

void GrassRenderer::release() {
  cache_.release();
  clumpMap_ = gfx::Texture(gfx::NoCreate);
  patchMap_ = gfx::Texture(gfx::NoCreate);
  reference_.reset();
  lods_.reset();
  albedo_ = gfx::Texture(gfx::NoCreate);
  material_ = gfx::Texture(gfx::NoCreate);
  referenceBlades_ = 0;
}

bool GrassRenderer::setReferenceBlades(const scene::GrassLayout& layout, const scene::Terrain& terrain) {
  error_.clear();
  referenceBlades_ = 0;
  constexpr std::uint64_t kBladeBytes = sizeof(scene::BladeInstance);
  std::uint64_t bytes = 0;
  const std::int64_t count = layout.fieldBlades();
  if (!scene::checkedBytes(count, kBladeBytes, scene::kMaxReferenceBytes, bytes)) {
    const std::uint64_t maxBlades = scene::kMaxReferenceBytes / kBladeBytes;
    error_ = "reference mode holds at most " + std::to_string(maxBlades) + " blades (" +
             std::to_string(scene::kMaxReferenceBytes >> 20) + " MiB); " + std::to_string(count) +
             " asked for: no grass drawn. Lower the blade count or leave reference mode.";
    reference_->setInstances(0, std::vector<scene::BladeInstance>{});
    return false;
  }
  if (!reference_->reserveInstances(0, static_cast<std::size_t>(bytes), static_cast<std::size_t>(count))) {
    error_ = "the GPU could not allocate " + std::to_string(bytes >> 20) + " MiB for " +
             std::to_string(count) + " reference grass blades: no grass drawn";
    return false;
  }
  // A few tiles at a time: the CPU copy stays small however many blades there are.
  std::vector<scene::BladeInstance> chunk;
  std::size_t offset = 0;
  constexpr int kTilesPerUpload = 16;
  for (int t = 0; t < layout.fieldTileCount(); t += kTilesPerUpload) {
    chunk.clear();
    scene::appendTileBlades(layout, terrain, t, t + kTilesPerUpload, chunk);
    const std::size_t n = chunk.size() * sizeof(scene::BladeInstance);
    if (offset + n > bytes) break;  // never past the buffer, whatever the layout says
    if (n) reference_->writeInstances(0, offset, chunk.data(), n);
    offset += n;
  }
  referenceBlades_ = offset / sizeof(scene::BladeInstance);
  return true;
}

void GrassRenderer::dropReferenceBlades() {
  if (referenceBlades_ == 0) return;
  reference_->setInstances(0, std::vector<scene::BladeInstance>{});
  referenceBlades_ = 0;
}

// The season (scene::seasonOf; shaders/season.glsl) and the wetness, for the blades and the far
// meadow alike.
void GrassRenderer::setSeasonUniforms(const gfx::Program& p, const scene::Settings& s) const {
  const scene::Season season = scene::seasonOf(static_cast<float>(s.dayOfYear), s.latitude);
  p.set("uSeason", glm::vec4(season.straw, season.autumn, season.winter, season.bloom));
  p.set("uFlush", season.flush);
  p.set("uWet", wet_);
}

void GrassRenderer::setPatchUniforms(const gfx::Program& p, int unit, const scene::Settings& s,
                                     const glm::dvec3& origin) const {
  patchMap_.bind(unit);
  p.set("uPatchMap", unit);
  const double pm = scene::kPatchMapMetres;
  p.set("uMapOrigin", glm::vec4(0.0f, 0.0f, static_cast<float>(std::fmod(origin.x, pm)), static_cast<float>(std::fmod(origin.z, pm))));
  p.set("uVariety", s.colorVariation);
  p.set("uRelief", relief_);
  setLandUniforms(p, s, origin);
  if (growth_) growth_->bind(p, kGrowthUnit, origin);
  setSeasonUniforms(p, s);
}

void GrassRenderer::setLandUniforms(const gfx::Program& p, const scene::Settings& s, const glm::dvec3& origin) const {
  const float lo = s.grassHeightRange.x, hi = s.grassHeightRange.y;
  const float margin = std::clamp(0.05f * (hi - lo), 2.0f, 50.0f);
  const auto y = [&](float h) { return static_cast<float>(h - origin.y); };
  // Without water a level far below any ground (and well inside float precision, so the shore's
  // smoothstep edges stay apart).
  p.set("uGrassRules", glm::vec4(y(lo), y(hi), margin, s.water ? y(s.waterLevel) : -1.0e5f));
  // Thinning over the 5 degrees below the limit; 90 degrees limits nothing.
  const float maxSlope = std::clamp(s.grassMaxSlope, 0.0f, 90.0f);
  const auto tanOf = [](float degrees) { return std::tan(glm::radians(degrees)); };
  if (maxSlope >= 90.0f) p.set("uGrassSlope", glm::vec2(1e20f, 2e20f));
  else p.set("uGrassSlope", glm::vec2(tanOf(std::max(maxSlope - 5.0f, 0.0f)), std::max(tanOf(maxSlope), tanOf(std::max(maxSlope - 5.0f, 0.0f)) + 1e-4f)));
  p.set("uRock", 1.0f - relief_);
}

void GrassRenderer::bindMaterials(int albedoUnit, int materialUnit) const {
  albedo_.bind(albedoUnit);
  material_.bind(materialUnit);
}

void GrassRenderer::setUniforms(const gfx::Program& p, const scene::Settings& s, float time, const glm::dvec3& origin,
                                const glm::vec3& eye, float density) const {
  p.set("uCameraPos", eye);
  // Dense meadows shade their own roots (about 60 blades per square metre and up: fully).
  p.set("uCanopy", std::clamp(density / 60.0f, 0.0f, 1.0f) * 0.8f);
  const glm::dvec2 windDir = scene::windHeading(s);
  p.set("uTime", time);
  p.set("uWindDir", glm::vec2(windDir));
  // The origin's share of the gust phases (shaders/wind.glsl), in double and wrapped to a period.
  const double twoPi = 6.283185307179586;
  const double travel = (origin.x * windDir.x + origin.z * windDir.y) * 0.18;
  p.set("uWindPhase", glm::vec2(static_cast<float>(std::fmod(travel, twoPi)),
                                static_cast<float>(std::fmod(travel * 0.41 + origin.x * 0.05, twoPi))));
  p.set("uWindSpeed", s.windSpeed);
  AtmospherePass::setGustUniforms(p, s, time, origin);
  p.set("uBladeHeight", scene::kBladeBaseHeight * growIn_);
  p.set("uBladeWidth", scene::kBladeBaseWidth);
  p.set("uTrail", kTrailUnit);
  p.set("uTrample", trail_ && s.trampling ? scene::kTrailMaxBend : 0.0f);
  p.set("uTrailArea", glm::vec3(trailOrigin_, scene::kTrailSize));
  // The unit holds the trail or nothing, never what a pass before left there: after TAA it held the
  // G-buffer's depth, which the G-buffer pass draws into, a feedback loop that WebGL rejects
  // (INVALID_OPERATION: no grass) in every browser when trampling was off.
  if (trail_) {
    trail_->bind(kTrailUnit);
  } else {
    glActiveTexture(GL_TEXTURE0 + kTrailUnit);
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  // The meadow's look: the maps tile the world, so the origin enters as its phase in each period.
  p.set("uClumpMap", kClumpUnit);
  p.set("uPatchMap", kPatchUnit);
  clumpMap_.bind(kClumpUnit);
  patchMap_.bind(kPatchUnit);
  const double cm = scene::kClumpMapMetres, pm = scene::kPatchMapMetres;
  p.set("uMapOrigin", glm::vec4(static_cast<float>(std::fmod(origin.x, cm)), static_cast<float>(std::fmod(origin.z, cm)),
                                static_cast<float>(std::fmod(origin.x, pm)), static_cast<float>(std::fmod(origin.z, pm))));
  p.set("uLook", glm::vec3(s.clumping, s.flowers, s.colorVariation));
  p.set("uRelief", relief_);
  setLandUniforms(p, s, origin);
  if (growth_) growth_->bind(p, kGrowthUnit, origin);
  setSeasonUniforms(p, s);
}

void GrassRenderer::setPlacementUniforms(const gfx::Program& p, const scene::GrassLayout& layout,
                                         const scene::ScreenDensity& screen) const {
  p.setUint("uSeed", layout.seed);
  p.set("uDensity", glm::vec4(scene::kFullDensityDistance, scene::kMinDensity, scene::kFadeBand, scene::kGrassDistance));
  p.set("uDensityCap", glm::vec2(screen.canopy, screen.pixel));
  p.set("uGrassFade", scene::kGrassFadeLength);
}

std::vector<std::string> GrassRenderer::lookDefines() {
  std::vector<std::string> d = ClipmapTerrain::defines();
  auto f = [](float v) { return std::to_string(v); };
  d.push_back("CLUMP_METRES " + f(scene::kClumpMapMetres));
  d.push_back("CLUMP_OFFSET_RANGE " + f(scene::kClumpOffsetRange));
  d.push_back("PATCH_METRES " + f(scene::kPatchMapMetres));
  d.push_back("SHORE_BARE " + f(scene::kShoreBare));
  d.push_back("SHORE_GRASS " + f(scene::kShoreGrass));
  d.push_back("SHORE_WET " + f(scene::kShoreWet));
  return d;
}

std::vector<std::string> GrassRenderer::placementDefines() {
  std::vector<std::string> d = lookDefines();
  d.insert(d.begin(), "GPU_PLACEMENT");
  d.push_back("BLADES_PER_INSTANCE " + std::to_string(kBladesPerInstance));
  return d;
}

std::size_t GrassRenderer::drawReference(DrawCounters& counters) const {
  if (!reference_ || referenceBlades_ == 0) return 0;
  reference_->draw(0);
  counters.add(referenceBlades_, referenceBlades_ * kReferenceVertices);
  return referenceBlades_;
}

std::vector<std::string> GrassRenderer::cachedDefines() {
  std::vector<std::string> d = placementDefines();
  d.push_back("BLADE_CACHE");
  d.push_back("CACHE_WIDTH " + std::to_string(BladeCache::kWidth));
  d.push_back("CACHE_HEIGHT " + std::to_string(BladeCache::kHeight));
  return d;
}

std::vector<std::string> GrassRenderer::multiDrawDefines() {
  return {"#extension GL_ANGLE_multi_draw : require", "MULTI_DRAW " + std::to_string(kMultiDrawBatch)};
}

void GrassRenderer::drawTiles(const gfx::Program& p, const scene::GrassLayout& layout,
                              const std::vector<scene::TileDraw>& tiles, DrawCounters& counters, bool multi) const {
  std::vector<std::uint32_t> hashes;
  hashes.reserve(tiles.size());
  for (const auto& t : tiles) hashes.push_back(scene::tileHash(t.key, layout.seed));
  drawBatch(p, tiles, hashes, false, counters, multi);
}

void GrassRenderer::drawCached(const gfx::Program& p, const BladeCache::Draws& draws, DrawCounters& counters,
                               bool multi) const {
  cache_.bind(p);
  drawBatch(p, draws.tiles, draws.firstRecords, true, counters, multi);
}

void GrassRenderer::drawBatch(const gfx::Program& p, const std::vector<scene::TileDraw>& tiles,
                              const std::vector<std::uint32_t>& z, bool cached, DrawCounters& counters, bool multi) const {
  if (!lods_) return;
  if (multi) {
    const GLint table = p.uniform("uDraws");
    std::vector<glm::uvec4> draws;
    std::vector<GLsizei> instances;
    for (int lod = 0; lod < scene::kLodCount; ++lod) {
      auto flush = [&] {
        if (draws.empty()) return;
        glUniform4uiv(table, static_cast<GLsizei>(draws.size()), &draws[0].x);
        lods_->bind(static_cast<std::size_t>(lod));
        gfx::multiDrawElementsInstanced(lods_->indexType(static_cast<std::size_t>(lod)),
                                        static_cast<GLsizei>(lods_->indexCount(static_cast<std::size_t>(lod))),
                                        instances.data(), static_cast<GLsizei>(draws.size()));
        counters.drawCalls += 1;
        draws.clear();
        instances.clear();
      };
      for (std::size_t i = 0; i < tiles.size(); ++i) {
        const auto& t = tiles[i];
        if (t.lod != lod) continue;
        std::uint32_t ox, oz;
        std::memcpy(&ox, &t.origin.x, 4);
        std::memcpy(&oz, &t.origin.y, 4);
        draws.emplace_back(ox, oz, z[i], static_cast<std::uint32_t>(t.tileBlades) * 32u + static_cast<std::uint32_t>(t.subCell + 1));
        instances.push_back(static_cast<GLsizei>(instancesFor(t.count)));
        counters.instances += static_cast<std::uint64_t>(t.count);
        counters.vertices += static_cast<std::uint64_t>(t.count) * lodVertices_[lod];
        counters.lodInstances[lod] += static_cast<std::uint64_t>(t.count);
        if (static_cast<int>(draws.size()) == kMultiDrawBatch) flush();
      }
      flush();
    }
    gfx::VertexArray::unbind();
    return;
  }
  const GLint origin = p.uniform("uTileOrigin"), blades = p.uniform("uTileBlades"), subCell = p.uniform("uSubCell");
  const GLint which = p.uniform(cached ? "uRunFirst" : "uTileHash");
  for (std::size_t i = 0; i < tiles.size(); ++i) {
    const auto& t = tiles[i];
    glUniform2f(origin, t.origin.x, t.origin.y);
    glUniform1ui(which, z[i]);
    glUniform1f(blades, static_cast<float>(t.tileBlades));
    glUniform1i(subCell, t.subCell);
    lods_->drawInstances(static_cast<std::size_t>(t.lod), static_cast<std::size_t>(instancesFor(t.count)));
    counters.add(static_cast<std::uint64_t>(t.count), static_cast<std::uint64_t>(t.count) * lodVertices_[t.lod]);
    counters.lodInstances[t.lod] += static_cast<std::uint64_t>(t.count);
  }
}

}  // namespace render
