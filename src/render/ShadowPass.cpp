#include "render/ShadowPass.h"

#include "render/Meshes.h"

#include "scene/GrassField.h"
#include "scene/GrassLod.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace render {

bool ShadowPass::create(std::string& error) {
  terrainSun_ = gfx::Program("terrain.vert", "shadow.frag");
  terrainPoint_ = gfx::Program("terrain.vert", "shadow.frag", {"POINT_SHADOW"});
  // Each program in a sun and a point-light (cube) variant: the same defines, plus POINT_SHADOW.
  const auto plus = [](std::vector<std::string> defines, const char* more) {
    defines.push_back(more);
    return defines;
  };
  const std::vector<std::string> clip = ClipmapTerrain::defines();
  clipmapSun_ = gfx::Program("clipmap.vert", "shadow.frag", clip);
  clipmapPoint_ = gfx::Program("clipmap.vert", "shadow.frag", plus(clip, "POINT_SHADOW"));
  const std::vector<std::string> look = plus(GrassRenderer::lookDefines(), "SHADOW_PASS");
  grassSun_ = gfx::Program("grass.vert", "grass_shadow.frag", look);
  grassPoint_ = gfx::Program("grass.vert", "grass_shadow.frag", plus(look, "POINT_SHADOW"));
  const std::vector<std::string> placed = plus(GrassRenderer::placementDefines(), "SHADOW_PASS");
  const std::vector<std::string> placedPoint = plus(placed, "POINT_SHADOW");
  grassSunPlaced_ = gfx::Program("grass.vert", "grass_shadow.frag", placed);
  grassPointPlaced_ = gfx::Program("grass.vert", "grass_shadow.frag", placedPoint);
  const std::vector<std::string> cached = plus(GrassRenderer::cachedDefines(), "SHADOW_PASS");
  grassSunCached_ = gfx::Program("grass.vert", "grass_shadow.frag", cached);
  grassPointCached_ = gfx::Program("grass.vert", "grass_shadow.frag", plus(cached, "POINT_SHADOW"));
  if (gfx::multiDrawAvailable()) {
    std::vector<std::string> sun = placed, point = placedPoint;
    for (const auto& d : GrassRenderer::multiDrawDefines()) {
      sun.push_back(d);
      point.push_back(d);
    }
    grassSunMulti_ = gfx::Program("grass.vert", "grass_shadow.frag", sun);
    grassPointMulti_ = gfx::Program("grass.vert", "grass_shadow.frag", point);
    std::vector<std::string> cachedSun = cached;
    for (const auto& d : GrassRenderer::multiDrawDefines()) cachedSun.push_back(d);
    grassSunCachedMulti_ = gfx::Program("grass.vert", "grass_shadow.frag", cachedSun);
    grassPointCachedMulti_ = gfx::Program("grass.vert", "grass_shadow.frag", plus(cachedSun, "POINT_SHADOW"));
    for (const gfx::Program* p : {&grassSunMulti_, &grassPointMulti_})
      if (!*p) {
        error = p->error();
        return false;
      }
  }
  for (const gfx::Program* p : {&terrainSun_, &terrainPoint_, &clipmapSun_, &clipmapPoint_, &grassSun_, &grassPoint_,
                                 &grassSunPlaced_, &grassPointPlaced_, &grassSunCached_, &grassPointCached_})
    if (!*p) {
      error = p->error();
      return false;
    }
  return true;
}

void ShadowPass::release() {
  for (gfx::Program* p : {&terrainSun_, &terrainPoint_, &clipmapSun_, &clipmapPoint_, &grassSun_, &grassPoint_, &grassSunPlaced_, &grassPointPlaced_,
                          &grassSunMulti_, &grassPointMulti_, &grassSunCached_, &grassPointCached_, &grassSunCachedMulti_,
                          &grassPointCachedMulti_})
    *p = gfx::Program(gfx::NoCreate);
  map_ = ShadowMap();
}

int ShadowPass::cascadeCount(const scene::Settings& s) {
  if (s.reference || s.lightType == scene::LightType::Point) return 1;
  return static_cast<int>(std::clamp<std::int64_t>(s.shadowCascades, 1, scene::kMaxCascades));
}

bool ShadowPass::prepare(const scene::Light& light, int cascades) {
  const scene::LightType type = light.type;
  const int resolution = light.shadowResolution;
  const int layers = type == scene::LightType::Point ? 1 : std::clamp(cascades, 1, scene::kMaxCascades);
  if (map_.depth && map_.type == type && map_.resolution == resolution && map_.layers == layers) return true;
  map_ = ShadowMap();
  terrainKept_ = keptFailed_ = false;
  map_.type = type;
  map_.resolution = resolution;
  map_.layers = layers;
  gfx::TextureDesc d;
  d.target = type == scene::LightType::Point ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D_ARRAY;
  d.width = d.height = resolution;
  d.layers = layers;
  d.internalFormat = GL_DEPTH_COMPONENT24;
  d.format = GL_DEPTH_COMPONENT;
  d.type = GL_UNSIGNED_INT;
  d.shadowCompare = true;  // sampler*Shadow: the hardware compares and filters bilinearly
  map_.depth = gfx::Texture(d, type == scene::LightType::Point ? "point light shadow cube" : "sun shadow map");
  const bool point = type == scene::LightType::Point;
  const int faces = point ? 6 : layers;
  bool ok = true;
  for (int f = 0; f < faces; ++f) {
    map_.faces[f] = gfx::Framebuffer(std::string(map_.depth.label()) + (point ? " face " : " cascade ") + std::to_string(f));
    if (point) map_.faces[f].attachDepth(map_.depth, GL_TEXTURE_CUBE_MAP_POSITIVE_X + f);
    else map_.faces[f].attachDepthLayer(map_.depth, f);
    map_.faces[f].setDrawBuffers(0);
    ok = map_.faces[f].check() && ok;
  }
  gfx::Framebuffer::bindDefault();
  return ok;
}

namespace {
glm::mat4 lightView(const glm::vec3& lightDir, const glm::vec3& centre, float back) {
  glm::vec3 up = std::abs(lightDir.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
  return glm::lookAt(centre + lightDir * back, centre, up);
}

scene::Aabb fieldBox(const scene::GrassLayout& layout, float bottom, float top) {
  const float lo = static_cast<float>(layout.fieldMin()), hi = static_cast<float>(layout.fieldMin() + layout.fieldSide());
  return {glm::vec3(lo, bottom, lo), glm::vec3(hi, top, hi)};
}
}  // namespace

glm::vec2 ShadowPass::groundRange(const FrameContext& ctx, float cover) {
  if (ctx.reference()) {
    const double half = ctx.layout.fieldSide() * 0.5;
    const double c = ctx.layout.fieldMin() + half;
    return ctx.terrain.rangeAround(c, c, half);
  }
  const glm::vec3 eye = ctx.camera.position();
  return ctx.terrain.rangeAround(eye.x + ctx.origin.x, eye.z + ctx.origin.z, cover + kShadowCasterReach);
}

// The highest caster: the tallest blade on the highest ground near, or the embedding program's
// tallest mesh (render/Meshes.h), whichever is higher.
float ShadowPass::casterTop(const FrameContext& ctx, float cover) {
  const float ground = groundRange(ctx, cover).y + scene::kBladeReach;
  return ctx.meshes ? std::max(ground, ctx.meshes->top(ctx.origin)) : ground;
}

glm::mat4 ShadowPass::fitSunToField(const glm::vec3& lightDir, const scene::GrassLayout& layout, float bottom, float top) {
  const scene::Aabb box = fieldBox(layout, bottom, top);
  const glm::vec3 centre = (box.lo + box.hi) * 0.5f;
  glm::mat4 view = lightView(lightDir, centre, (box.hi.x - box.lo.x) * 2.0f);
  glm::vec3 a(1e30f), b(-1e30f);
  for (int i = 0; i < 8; ++i) {
    glm::vec3 c((i & 1) ? box.hi.x : box.lo.x, (i & 2) ? box.hi.y : box.lo.y, (i & 4) ? box.hi.z : box.lo.z);
    glm::vec3 v = glm::vec3(view * glm::vec4(c, 1.0f));
    a = glm::min(a, v);
    b = glm::max(b, v);
  }
  return glm::ortho(a.x, b.x, a.y, b.y, -b.z - 1.0f, -a.z + 1.0f) * view;
}

scene::Aabb ShadowPass::casterBox(const FrameContext& ctx, float cover) {
  const glm::vec3 eye = ctx.camera.position();
  const float r = cover + kShadowCasterReach;
  return {glm::vec3(eye.x - r, groundRange(ctx, cover).x, eye.z - r), glm::vec3(eye.x + r, casterTop(ctx, cover), eye.z + r)};
}

glm::mat4 ShadowPass::fitSunToSlice(const glm::vec3& lightDir, const scene::Camera& camera, float aspect, float nearDist,
                                    float farDist, const scene::Aabb& casters, int resolution, const glm::dvec3& origin) {
  const float tanY = std::tan(glm::radians(camera.fovY) * 0.5f), tanX = tanY * aspect;
  return scene::fitSunToSlice(lightDir, camera.position(), camera.forward(), tanX, tanY, nearDist, farDist, casters,
                              resolution, origin);
}

const gfx::Program& ShadowPass::terrainProgram(const scene::Settings& s, bool point) const {
  if (s.reference) return point ? terrainPoint_ : terrainSun_;
  return point ? clipmapPoint_ : clipmapSun_;
}

const gfx::Program& ShadowPass::grassProgram(const scene::Settings& s, bool point) const {
  if (s.reference) return point ? grassPoint_ : grassSun_;
  if (s.multiDraw && grassSunMulti_) return point ? grassPointMulti_ : grassSunMulti_;
  return point ? grassPointPlaced_ : grassSunPlaced_;
}

void ShadowPass::listPrograms(const scene::Settings& s, gfx::ProgramList& out) const {
  if (!s.shadows) return;
  const bool point = s.lightType == scene::LightType::Point;
  out.push_back(&terrainProgram(s, point));
  out.push_back(&grassProgram(s, point));
  if (s.bladeCache && !s.reference) out.push_back(&cachedProgram(s, point));
}

const gfx::Program& ShadowPass::cachedProgram(const scene::Settings& s, bool point) const {
  if (s.multiDraw && grassSunCachedMulti_) return point ? grassPointCachedMulti_ : grassSunCachedMulti_;
  return point ? grassPointCached_ : grassSunCached_;
}

void ShadowPass::drawTerrain(FrameContext& ctx, const glm::mat4& viewProj, bool point, const TerrainMesh& field,
                             const ClipmapTerrain& clipmap) {
  const scene::Light& light = ctx.light;
  const bool reference = ctx.reference();
  // Two-sided for the clipmap, as in the G-buffer pass (GBufferPass.cpp: morphing slivers).
  if (reference) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
  } else {
    glDisable(GL_CULL_FACE);
  }
  const gfx::Program& tp = terrainProgram(ctx.settings, point);
  tp.use();
  tp.set("uViewProj", viewProj);
  if (point) {
    tp.set("uLightPos", light.position);
    tp.set("uLightFar", light.range);
  }
  if (reference) {
    field.draw(ctx.counters);
    return;
  }
  // The morph follows the camera, as on screen, so the shadow's terrain is the drawn terrain.
  tp.set("uCameraPos", ctx.camera.position());
  clipmap.bind(tp, 2, ctx.clipmap, ctx.origin);
  // Levels beyond the first one that holds every caster the map needs add nothing to it.
  const scene::Aabb casters = casterBox(ctx, map_.coverDistance);
  int last = 0;
  while (last + 1 < ctx.clipmap.levels()) {
    const scene::Aabb b = ClipmapTerrain::levelBox(ctx.clipmap, last, ctx.origin, casters.lo.y, casters.hi.y);
    if (b.lo.x <= casters.lo.x && b.lo.z <= casters.lo.z && b.hi.x >= casters.hi.x && b.hi.z >= casters.hi.z) break;
    ++last;
  }
  clipmap.draw(tp, ctx.clipmap, ctx.origin, scene::Frustum(viewProj), ctx.counters, 0,
               point ? ctx.clipmap.levels() - 1 : last);
}

std::vector<scene::TileDraw> ShadowPass::grassTiles(const FrameContext& ctx, const glm::mat4& cull, bool point) const {
  // Density follows the camera (what is thinned on screen is thinned in the shadow too).
  const float reach = point ? std::min(ctx.light.range, scene::kGrassShadowDistance) : scene::kGrassShadowDistance;
  return scene::planTiles(ctx.layout, ctx.tiles, ctx.origin, scene::Frustum(cull), ctx.camera.position(), reach,
                          scene::kLodCount - 1, ctx.screenDensity);
}

void ShadowPass::drawGrass(FrameContext& ctx, const glm::mat4& viewProj, bool point,
                           const std::vector<scene::TileDraw>& tiles, const ClipmapTerrain& clipmap,
                           GrassRenderer& grass) {
  const scene::Light& light = ctx.light;
  glDisable(GL_CULL_FACE);  // blades are two-sided
  const auto setup = [&](const gfx::Program& gp) {
    gp.use();
    gp.set("uViewProj", viewProj);
    gp.set("uGrassAlbedo", 0);
    if (point) {
      gp.set("uLightPos", light.position);
      gp.set("uLightFar", light.range);
    }
    grass.setUniforms(gp, ctx.settings, ctx.time, ctx.origin, ctx.camera.position(), static_cast<float>(ctx.layout.density()));
    clipmap.bind(gp, 2, ctx.clipmap, ctx.origin);
    grass.bindMaterials(0, 1);
    if (!ctx.reference()) grass.setPlacementUniforms(gp, ctx.layout, ctx.screenDensity);
  };
  const gfx::Program& gp = grassProgram(ctx.settings, point);
  const bool multi = &gp == &grassSunMulti_ || &gp == &grassPointMulti_;
  if (ctx.reference()) {
    setup(gp);
    grass.drawReference(ctx.counters);
    return;
  }
  BladeCache::Draws cached;
  std::vector<scene::TileDraw> direct;
  grass.cache().split(ctx, tiles, cached, direct);
  if (!cached.empty()) {
    const gfx::Program& cp = cachedProgram(ctx.settings, point);
    setup(cp);
    grass.drawCached(cp, cached, ctx.counters, &cp == &grassSunCachedMulti_ || &cp == &grassPointCachedMulti_);
  }
  if (!direct.empty()) {
    setup(gp);
    grass.drawTiles(gp, ctx.layout, direct, ctx.counters, multi);
  }
}

bool ShadowPass::renderKept(FrameContext& ctx, const glm::mat4& grassCull, const TerrainMesh& field,
                            const ClipmapTerrain& clipmap, GrassRenderer& grass) {
  if (keptFailed_) return false;
  if (!map_.terrainFace.id()) {
    gfx::TextureDesc d;
    d.target = GL_TEXTURE_2D_ARRAY;
    d.width = d.height = map_.resolution;
    d.layers = 1;
    d.internalFormat = GL_DEPTH_COMPONENT24;
    d.format = GL_DEPTH_COMPONENT;
    d.type = GL_UNSIGNED_INT;
    d.shadowCompare = true;
    map_.terrainDepth = gfx::Texture(d, "sun shadow map (terrain, kept)");
    map_.terrainFace = gfx::Framebuffer("sun shadow map (terrain, kept)");
    map_.terrainFace.attachDepthLayer(map_.terrainDepth, 0);
    map_.terrainFace.setDrawBuffers(0);
    terrainKept_ = false;
    if (!map_.terrainFace.check()) {
      // (check() printed why.) Without the kept map, the terrain is drawn every frame.
      map_.terrainFace = gfx::Framebuffer(gfx::NoCreate);
      map_.terrainDepth = gfx::Texture(gfx::NoCreate);
      keptFailed_ = true;
      return false;
    }
  }
  const TerrainKey key{map_.viewProj[0], ctx.origin, ctx.terrain.seed(), ctx.terrainGeneration};
  if (!terrainKept_ || !(key == terrainKey_)) {
    map_.terrainFace.bind();
    glClear(GL_DEPTH_BUFFER_BIT);
    drawTerrain(ctx, map_.viewProj[0], false, field, clipmap);
    terrainKey_ = key;
    terrainKept_ = true;
    ++terrainRenders_;
  }
  const std::vector<scene::TileDraw> tiles = grassTiles(ctx, grassCull, false);
  const bool meshes = ctx.meshes && ctx.meshes->anyVisible();
  map_.terrainOnly = tiles.empty() && !meshes;
  if (map_.terrainOnly) return true;
  // The blades over a copy of the terrain's depth (a blit obeys the scissor test).
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, map_.terrainFace.id());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, map_.faces[0].id());
  glBlitFramebuffer(0, 0, map_.resolution, map_.resolution, 0, 0, map_.resolution, map_.resolution,
                    GL_DEPTH_BUFFER_BIT, GL_NEAREST);
  map_.faces[0].bind();
  if (!tiles.empty()) drawGrass(ctx, map_.viewProj[0], false, tiles, clipmap, grass);
  if (meshes) ctx.meshes->drawShadow(ctx, map_.viewProj[0], false, ctx.light.range);
  return true;
}

void ShadowPass::render(FrameContext& ctx, const TerrainMesh& field, const ClipmapTerrain& clipmap,
                        GrassRenderer& grass) {
  const scene::Light& light = ctx.light;
  if (!prepare(light, cascadeCount(ctx.settings))) return;
  const bool point = light.type == scene::LightType::Point;

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(2.0f, 4.0f);  // slope-scaled: more offset where the surface is steep to the light
  glViewport(0, 0, map_.resolution, map_.resolution);

  // Cube face orientations in the order of GL_TEXTURE_CUBE_MAP_POSITIVE_X + i.
  static const glm::vec3 kFaceDir[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  static const glm::vec3 kFaceUp[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};

  const int faces = point ? 6 : map_.layers;
  bool grassIn[6] = {true, true, true, true, true, true};
  map_.terrainOnly = false;
  glm::mat4 grassCull(1.0f);
  if (point) {
    glm::mat4 proj = glm::perspective(glm::radians(90.0f), 1.0f, 0.05f, light.range);
    for (int f = 0; f < 6; ++f)
      map_.viewProj[f] = proj * glm::lookAt(light.position, light.position + kFaceDir[f], kFaceUp[f]);
    map_.coverDistance = 1e30f;
  } else if (ctx.reference()) {
    map_.viewProj[0] = fitSunToField(light.direction, ctx.layout, groundRange(ctx, 0.0f).x, casterTop(ctx, 0.0f));
    map_.coverDistance = 1e30f;
    map_.splits[0] = 0.0f;
    map_.splits[1] = map_.coverDistance;
  } else if (map_.layers == 1) {
    map_.viewProj[0] = scene::fitSunAroundEye(light.direction, ctx.camera.position(), kShadowDistance,
                                              groundRange(ctx, kShadowDistance).x, casterTop(ctx, kShadowDistance),
                                              ctx.origin);
    // The blades that cast are those a map fitted to the view's slice would hold.
    const float aspect = static_cast<float>(ctx.width) / static_cast<float>(std::max(ctx.height, 1));
    grassCull = fitSunToSlice(light.direction, ctx.camera, aspect, 0.0f, kShadowDistance,
                              casterBox(ctx, kShadowDistance), map_.resolution, ctx.origin);
    map_.coverDistance = kShadowDistance;
    map_.splits[0] = 0.0f;
    map_.splits[1] = kShadowDistance;
  } else {
    const float aspect = static_cast<float>(ctx.width) / static_cast<float>(std::max(ctx.height, 1));
    const std::vector<float> splits =
        scene::cascadeSplits(ctx.camera.nearPlane, scene::cascadeFar(ctx.settings.terrainSize), map_.layers);
    for (int c = 0; c <= map_.layers; ++c) map_.splits[c] = splits[static_cast<std::size_t>(c)];
    for (int c = 0; c < map_.layers; ++c) {
      // Each slice reaches over the blend band into the next cascade, so both hold the band.
      const float band = c + 1 < map_.layers ? scene::cascadeBlendBand(splits[c], splits[c + 1]) : 0.0f;
      const float farEnd = splits[c + 1] + band;
      map_.viewProj[c] = fitSunToSlice(light.direction, ctx.camera, aspect, splits[c], farEnd,
                                       casterBox(ctx, splits.back()), map_.resolution, ctx.origin);
      grassIn[c] = splits[c] < scene::kGrassShadowDistance;
    }
    map_.coverDistance = splits.back();
  }

  // The single sun map of optimized mode keeps its terrain (legacyPasses draws it every frame).
  const bool single = !point && !ctx.reference() && map_.layers == 1;
  if (!(single && !ctx.settings.legacyPasses && renderKept(ctx, grassCull, field, clipmap, grass))) {
    for (int f = 0; f < faces; ++f) {
      map_.faces[f].bind();
      glClear(GL_DEPTH_BUFFER_BIT);
      drawTerrain(ctx, map_.viewProj[f], point, field, clipmap);
      if (ctx.meshes) ctx.meshes->drawShadow(ctx, map_.viewProj[f], point, light.range);
      if (!grassIn[f]) continue;
      // Reference mode draws its own buffer of every blade, no tiles.
      const std::vector<scene::TileDraw> tiles =
          ctx.reference() ? std::vector<scene::TileDraw>() : grassTiles(ctx, single ? grassCull : map_.viewProj[f], point);
      drawGrass(ctx, map_.viewProj[f], point, tiles, clipmap, grass);
    }
  }

  glDisable(GL_POLYGON_OFFSET_FILL);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gfx::Framebuffer::bindDefault();
}

}  // namespace render
