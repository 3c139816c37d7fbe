#include "render/GBufferPass.h"

#include "render/Meshes.h"

#include "render/AtmospherePass.h"

#include <algorithm>
#include <cmath>

namespace render {

bool GBufferPass::create(bool floatNormals, std::string& error) {
  std::vector<std::string> defines;
  if (!floatNormals) defines.push_back("NORMAL_8BIT");
  {
    auto t = defines;
    for (const auto& d : GrassRenderer::lookDefines()) t.push_back(d);
    terrain_ = gfx::Program("terrain.vert", "terrain.frag", t);
  }
  {
    auto look = defines;
    for (const auto& d : GrassRenderer::lookDefines()) look.push_back(d);
    grassReference_ = gfx::Program("grass.vert", "grass.frag", look);
  }
  {
    auto clip = defines;
    for (const auto& d : GrassRenderer::lookDefines()) clip.push_back(d);
    clipmap_ = gfx::Program("clipmap.vert", "terrain.frag", clip);
    auto bare = clip, meadow = clip;
    bare.push_back("TERRAIN_BARE");
    meadow.push_back("TERRAIN_MEADOW");
    clipmapBare_ = gfx::Program("clipmap.vert", "terrain.frag", bare);
    clipmapMeadow_ = gfx::Program("clipmap.vert", "terrain.frag", meadow);
  }
  auto cachedDefines = defines;
  for (const auto& d : GrassRenderer::cachedDefines()) cachedDefines.push_back(d);
  grassCached_ = gfx::Program("grass.vert", "grass.frag", cachedDefines);
  for (const auto& d : GrassRenderer::placementDefines()) defines.push_back(d);
  grassPlaced_ = gfx::Program("grass.vert", "grass.frag", defines);
  if (gfx::multiDrawAvailable()) {
    auto multi = defines;
    for (const auto& d : GrassRenderer::multiDrawDefines()) multi.push_back(d);
    grassMulti_ = gfx::Program("grass.vert", "grass.frag", multi);
    auto cachedMulti = cachedDefines;
    for (const auto& d : GrassRenderer::multiDrawDefines()) cachedMulti.push_back(d);
    grassCachedMulti_ = gfx::Program("grass.vert", "grass.frag", cachedMulti);
    if (!grassMulti_) {
      error = grassMulti_.error();
      return false;
    }
  }
  for (const gfx::Program* p : {&terrain_, &clipmap_, &clipmapBare_, &clipmapMeadow_, &grassReference_, &grassPlaced_, &grassCached_})
    if (!*p) {
      error = p->error();
      return false;
    }
  return true;
}

void GBufferPass::release() {
  terrain_ = gfx::Program(gfx::NoCreate);
  clipmap_ = gfx::Program(gfx::NoCreate);
  clipmapBare_ = gfx::Program(gfx::NoCreate);
  clipmapMeadow_ = gfx::Program(gfx::NoCreate);
  grassReference_ = gfx::Program(gfx::NoCreate);
  grassPlaced_ = gfx::Program(gfx::NoCreate);
  grassMulti_ = gfx::Program(gfx::NoCreate);
  grassCached_ = gfx::Program(gfx::NoCreate);
  grassCachedMulti_ = gfx::Program(gfx::NoCreate);
}

const gfx::Program& GBufferPass::grassProgram(const scene::Settings& s) const {
  if (s.reference) return grassReference_;
  return s.multiDraw && grassMulti_ ? grassMulti_ : grassPlaced_;
}

const gfx::Program& GBufferPass::cachedProgram(const scene::Settings& s) const {
  return s.multiDraw && grassCachedMulti_ ? grassCachedMulti_ : grassCached_;
}

float GBufferPass::grassTint(const scene::Settings& s) {
  if (s.reference) return 0.0f;
  const double perSquareMetre = scene::GrassLayout(s.bladeCount, s.terrainSize, 0).density();
  return std::clamp(static_cast<float>(perSquareMetre) / 30.0f, 0.0f, 1.0f);
}

GBufferPass::Ground GBufferPass::groundPrograms(const scene::Settings& s) const {
  if (s.reference) return {&terrain_, &terrain_};
  // legacyPasses keeps the one program for all of the ground, as it was.
  const float tint = grassTint(s);
  // The meadow-only program assumes the meadow everywhere past the blades: not so where the land's
  // rules or its rock leave bare ground.
  const bool rules = land_ || s.water || s.grassMaxSlope < 90.0f || s.grassHeightRange != scene::Settings{}.grassHeightRange;
  if (s.legacyPasses || (tint > 0.0f && tint < 1.0f) || (tint > 0.0f && rules)) return {&clipmap_, &clipmap_};
  if (tint == 0.0f) return {&clipmapBare_, &clipmapBare_};
  return {&clipmap_, &clipmapMeadow_};
}

void GBufferPass::listPrograms(const scene::Settings& s, gfx::ProgramList& out) const {
  out.push_back(&grassProgram(s));
  if (s.bladeCache && !s.reference) out.push_back(&cachedProgram(s));
  const Ground g = groundPrograms(s);
  out.push_back(g.near);
  if (g.far != g.near) out.push_back(g.far);
}

void GBufferPass::render(FrameContext& ctx, const GBuffer& gbuffer, const TerrainMesh& field,
                         const ClipmapTerrain& clipmap, GrassRenderer& grass) {
  land_ = ctx.terrain.land() != nullptr || grass.growthActive();
  gbuffer.bindForWriting();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  // Albedo alpha 0 and depth 1 mark the sky for the lighting pass.
  glClearColor(0, 0, 0, 0);
  glClearDepthf(1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  const scene::Frustum frustum(ctx.viewProj);

  // Grass first: it covers most of the near ground, so the terrain behind it fails the depth test.
  glDisable(GL_CULL_FACE);  // blades are two-sided
  // What every grass program of the pass is given.
  const auto setup = [&](const gfx::Program& g) {
    g.use();
    g.set("uViewProj", ctx.viewProj);
    g.set("uGrassAlbedo", 0);
    g.set("uGrassMaterial", 1);
    grass.setUniforms(g, ctx.settings, ctx.time, ctx.origin, ctx.camera.position(), static_cast<float>(ctx.layout.density()));
    clipmap.bind(g, 2, ctx.clipmap, ctx.origin);
    // bladeTransparency: dithered coverage (soft edges and tips) and, for thin far blades, a width of
    // at least about a pixel whose coverage fades instead (geometric anti-aliasing, grass.vert).
    const bool soft = ctx.settings.bladeTransparency;
    g.set("uDither", soft ? 1 : 0);
    g.set("uPixelScale", soft ? 2.0f / (ctx.projection[1][1] * static_cast<float>(ctx.height)) : 0.0f);
    // With TAA the dither pattern moves every frame, so the history averages it into smooth coverage.
    const bool taa = ctx.settings.antiAliasing == scene::AntiAliasing::Taa;
    g.set("uDitherOffset", taa ? static_cast<float>(std::fmod(static_cast<double>(ctx.frameIndex) * 0.6180339887, 1.0)) : 0.0f);
    grass.bindMaterials(0, 1);
    if (!ctx.reference()) grass.setPlacementUniforms(g, ctx.layout, ctx.screenDensity);
  };
  const gfx::Program& g = grassProgram(ctx.settings);
  const bool multi = &g == &grassMulti_;
  ctx.multiDraw = multi;
  if (ctx.reference()) {
    setup(g);
    ctx.bladesDrawn += grass.drawReference(ctx.counters);
  } else {
    auto tiles = scene::planTiles(ctx.layout, ctx.tiles, ctx.origin, frustum, ctx.camera.position(), scene::kGrassDistance, -1, ctx.screenDensity);
    scene::sortNearFirst(tiles, ctx.camera.position());
    // The tiles the blade cache holds (or builds now) are drawn from it, the rest as placed.
    BladeCache::Draws cached;
    std::vector<scene::TileDraw> direct;
    grass.cache().split(ctx, tiles, cached, direct);
    const std::uint64_t before = ctx.counters.instances;
    if (!cached.empty()) {
      const gfx::Program& c = cachedProgram(ctx.settings);
      setup(c);
      grass.drawCached(c, cached, ctx.counters, &c == &grassCachedMulti_);
    }
    if (!direct.empty()) {
      setup(g);
      grass.drawTiles(g, ctx.layout, direct, ctx.counters, multi);
    }
    ctx.bladesDrawn += ctx.counters.instances - before;
  }

  // The embedding program's meshes, before the ground they stand on.
  if (ctx.meshes) ctx.meshes->drawGBuffer(ctx);

  // The clipmap's morph makes slivers of the triangles it is collapsing; snapped to the rasterizer's
  // sub-pixel grid a sliver can turn over, and culled it would leave a pinhole of sky. So the
  // endless terrain is drawn two-sided (its back faces are hidden behind front faces anyway).
  if (ctx.reference()) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
  } else {
    glDisable(GL_CULL_FACE);
  }
  // The ground (terrain.frag) in up to two programs, split by distance: each gives exactly the full
  // program's picture where it is used and reads no more than shows there.
  const float tint = grassTint(ctx.settings);
  const auto setupGround = [&](const gfx::Program& t) {
    t.use();
    t.set("uViewProj", ctx.viewProj);
    t.set("uAlbedoMap", 0);
    t.set("uNormalMap", 1);
    t.set("uCameraPos", ctx.camera.position());
    // The material maps repeat every 3 m and 21.9 m: the origin's phase in each, so texture
    // coordinates stay small (render space) and continuous across origin steps.
    const double a = 3.0, b = 3.0 * 7.3;
    t.set("uTexOrigin", glm::vec4(static_cast<float>(std::fmod(ctx.origin.x / a, 1.0)), static_cast<float>(std::fmod(ctx.origin.z / a, 1.0)),
                                  static_cast<float>(std::fmod(ctx.origin.x / b, 1.0)), static_cast<float>(std::fmod(ctx.origin.z / b, 1.0))));
    // The meadow floor's tint grows with the meadow's density (about 30 blades per square metre hide
    // the soil), and far away the ground wears the meadow's look where blades are no longer drawn.
    t.set("uGrassTint", tint);
    // Wherever blades grow, the ground under them is the meadow's floor (terrain.frag).
    t.set("uFloorCover", tint > 0.0f ? std::clamp(ctx.settings.groundCover, 0.0f, 1.0f) : 0.0f);
    t.set("uGrassDistance", ctx.reference() ? 1e30f : scene::kGrassDistance);
    field.bindMaterials();
    grass.setPatchUniforms(t, 6, ctx.settings, ctx.origin);
    // The gusts over the far meadow (wind.glsl).
    t.set("uWindDir", glm::vec2(scene::windHeading(ctx.settings)));
    t.set("uWindSpeed", ctx.settings.windSpeed);
    AtmospherePass::setGustUniforms(t, ctx.settings, ctx.time, ctx.origin);
  };
  const Ground ground = groundPrograms(ctx.settings);
  if (ctx.reference()) {
    setupGround(*ground.near);
    field.draw(ctx.counters);
    return;
  }
  const glm::vec3 eye = ctx.camera.position();
  for (int side = 0; side < 2; ++side) {
    const gfx::Program& t = side == 0 ? *ground.near : *ground.far;
    if (side == 1 && &t == ground.near) break;
    const ClipmapTerrain::Band band{glm::vec2(eye.x, eye.z), kMeadowOnly, side == 1};
    setupGround(t);
    clipmap.bind(t, 4, ctx.clipmap, ctx.origin);
    clipmap.draw(t, ctx.clipmap, ctx.origin, frustum, ctx.counters, 0, scene::kClipmapLevels - 1,
                 ground.far != ground.near ? &band : nullptr);
  }
}

}  // namespace render
