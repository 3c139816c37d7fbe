#include "render/BladeCache.h"

#include "render/GrassRenderer.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace render {

namespace {
// What the records depend on besides the tile: the seed, the ground, the look and the land's rules.
std::uint64_t lookKeyOf(const FrameContext& ctx) {
  std::uint64_t key = ctx.layout.seed ^ (ctx.terrainGeneration * 0x9E3779B97F4A7C15ull) ^ (ctx.growthShares * 0xC2B2AE3D27D4EB4Full);
  const auto& s = ctx.settings;
  for (float v : {s.clumping, s.flowers, s.colorVariation, s.grassHeightRange.x, s.grassHeightRange.y, s.grassMaxSlope,
                  s.water ? s.waterLevel : -1.0e30f}) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, 4);
    key = key * 0x100000001B3ull ^ bits;
  }
  return key;
}

}  // namespace

void BladeCache::create() {
  auto defines = GrassRenderer::placementDefines();
  defines.push_back("BLADE_CACHE_BUILD");
  defines.push_back("CACHE_WIDTH " + std::to_string(kWidth));
  defines.push_back("CACHE_HEIGHT " + std::to_string(kHeight));
  build_ = gfx::Program("grass.vert", "blade_cache.frag", defines);
  created_ = failed_ = false;
  error_.clear();
  pool_.clear();
  lookKey_ = 0;
}

void BladeCache::release() {
  build_ = gfx::Program(gfx::NoCreate);
  for (auto& t : records_) t = gfx::Texture(gfx::NoCreate);
  target_ = gfx::Framebuffer(gfx::NoCreate);
  empty_ = gfx::VertexArray(gfx::NoCreate);
  pool_.clear();
  created_ = false;
}

void BladeCache::listPrograms(const scene::Settings& s, gfx::ProgramList& out) const {
  if (active(s)) out.push_back(&build_);
}

bool BladeCache::ensureTargets() {
  if (failed_) return false;
  if (created_) return true;
  // Made on first use: a session that never draws from the cache never pays for it.
  while (glGetError() != GL_NO_ERROR) {}
  gfx::TextureDesc d;
  d.width = kWidth;
  d.height = kHeight;
  d.internalFormat = GL_RGBA32UI;
  d.format = GL_RGBA_INTEGER;
  d.type = GL_UNSIGNED_INT;
  d.minFilter = d.magFilter = GL_NEAREST;
  const char* names[4] = {"blade cache 0", "blade cache 1", "blade cache 2", "blade cache 3"};
  for (int i = 0; i < 4; ++i) records_[i] = gfx::Texture(d, names[i]);
  target_ = gfx::Framebuffer("blade cache");
  target_.bind();
  for (int i = 0; i < 4; ++i) target_.attachColor(i, records_[i]);
  target_.setDrawBuffers(4);
  gfx::Framebuffer::bindDefault();
  empty_ = gfx::VertexArray("blade cache build");
  const GLenum err = glGetError();
  if (err != GL_NO_ERROR || !target_.check()) {
    failed_ = true;
    error_ = std::string("the blade cache's ") + std::to_string(kBudgetBytes >> 20) + " MiB of textures could not be made (" +
             (err != GL_NO_ERROR ? gfx::glEnumName(err) : target_.error().c_str()) + "): grass is drawn without it";
    std::fprintf(stderr, "[grass] %s\n", error_.c_str());
    for (auto& t : records_) t = gfx::Texture(gfx::NoCreate);
    return false;
  }
  created_ = true;
  return true;
}

void BladeCache::update(const FrameContext& ctx, const std::function<void(const gfx::Program&)>& setup) {
  frameIndex_ += 1;
  frame_ = FrameStats();
  if (!active(ctx.settings) || !build_) return;
  const std::uint64_t key = lookKeyOf(ctx);
  if (key != lookKey_) {
    pool_.clear();
    lookKey_ = key;
  }
  // Every draw any pass may make this frame: the camera's plan without its frustum (the shadows'
  // plans are within it, with the same counts), so that turning round builds nothing.
  const glm::vec3 eye = ctx.camera.position();
  const auto plan = scene::planTiles(ctx.layout, ctx.tiles, ctx.origin, scene::Frustum::everything(), eye,
                                     scene::kGrassDistance, -1, ctx.screenDensity);
  const std::vector<scene::BladeNeed> needs = scene::bladeNeeds(plan, glm::vec2(eye.x, eye.z), GrassRenderer::kBladesPerInstance);
  frame_.tilesWanted = needs.size();
  if (needs.empty() || !ensureTargets()) return;
  const std::vector<scene::BladeBuild> builds = pool_.reserve(needs, frameIndex_, kBuildRecordsPerFrame, &frame_.tilesHeld);
  if (builds.empty()) return;

  // One point per record, into its texel of the four textures; nothing else is touched.
  target_.bind();
  glViewport(0, 0, kWidth, kHeight);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  build_.use();
  setup(build_);
  const GLint origin = build_.uniform("uTileOrigin"), hash = build_.uniform("uTileHash");
  const GLint first = build_.uniform("uRunFirst");
  empty_.bind();
  for (const auto& b : builds) {
    glUniform2f(origin, b.origin.x, b.origin.y);
    glUniform1ui(hash, scene::tileHash(b.key, ctx.layout.seed));
    glUniform1ui(first, b.first);
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(b.records));
    frame_.builds += 1;
    frame_.built += b.records;
  }
  gfx::VertexArray::unbind();
  gfx::Framebuffer::bindDefault();
}

void BladeCache::split(const FrameContext& ctx, const std::vector<scene::TileDraw>& tiles, Draws& cached,
                       std::vector<scene::TileDraw>& direct) {
  cached.tiles.clear();
  cached.firstRecords.clear();
  direct.clear();
  if (!active(ctx.settings) || !created_) {
    direct = tiles;
  } else {
    for (const auto& t : tiles) {
      const scene::BladeRun* run = pool_.find(t.key);
      if (run && run->records >= scene::recordsRead(t, GrassRenderer::kBladesPerInstance)) {
        cached.tiles.push_back(t);
        cached.firstRecords.push_back(run->first);
      } else {
        direct.push_back(t);
      }
    }
  }
  frame_.cachedDraws += cached.tiles.size();
  frame_.directDraws += direct.size();
}

void BladeCache::bind(const gfx::Program& p) const {
  const char* names[4] = {"uBlades0", "uBlades1", "uBlades2", "uBlades3"};
  for (int i = 0; i < 4; ++i) {
    records_[i].bind(kFirstUnit + i);
    p.set(names[i], kFirstUnit + i);
  }
}

}  // namespace render
