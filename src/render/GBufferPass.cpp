#include "render/GBufferPass.h"

#include <algorithm>
#include <cmath>

namespace render {

bool GBufferPass::create(bool floatNormals, std::string& error) {
  std::vector<std::string> defines;
  if (!floatNormals) defines.push_back("NORMAL_8BIT");
  terrain_ = gfx::Program("terrain.vert", "terrain.frag", defines);
  grassReference_ = gfx::Program("grass.vert", "grass.frag", defines);
  defines.push_back("GPU_PLACEMENT");
  grassPlaced_ = gfx::Program("grass.vert", "grass.frag", defines);
  if (gfx::multiDrawAvailable()) {
    auto multi = defines;
    for (const auto& d : GrassRenderer::multiDrawDefines()) multi.push_back(d);
    grassMulti_ = gfx::Program("grass.vert", "grass.frag", multi);
    if (!grassMulti_) {
      error = grassMulti_.error();
      return false;
    }
  }
  for (const gfx::Program* p : {&terrain_, &grassReference_, &grassPlaced_})
    if (!*p) {
      error = p->error();
      return false;
    }
  return true;
}

void GBufferPass::release() {
  terrain_ = gfx::Program(gfx::NoCreate);
  grassReference_ = gfx::Program(gfx::NoCreate);
  grassPlaced_ = gfx::Program(gfx::NoCreate);
  grassMulti_ = gfx::Program(gfx::NoCreate);
}

void GBufferPass::render(FrameContext& ctx, const GBuffer& gbuffer, const TerrainMesh& terrain,
                         const GrassRenderer& grass) {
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
  const bool multi = !ctx.reference() && ctx.settings.multiDraw && grassMulti_;
  const gfx::Program& g = ctx.reference() ? grassReference_ : multi ? grassMulti_ : grassPlaced_;
  ctx.multiDraw = multi;
  g.use();
  g.set("uViewProj", ctx.viewProj);
  g.set("uGrassAlbedo", 0);
  g.set("uGrassMaterial", 1);
  grass.setUniforms(g, ctx.settings, ctx.time);
  // bladeTransparency: dithered coverage (soft edges and tips) and, for thin far blades, a width of
  // at least about a pixel whose coverage fades instead (geometric anti-aliasing, grass.vert).
  const bool soft = ctx.settings.bladeTransparency;
  g.set("uDither", soft ? 1 : 0);
  g.set("uPixelScale", soft ? 2.0f / (ctx.projection[1][1] * static_cast<float>(ctx.height)) : 0.0f);
  // With TAA the dither pattern moves every frame, so the history averages it into smooth coverage.
  const bool taa = ctx.settings.antiAliasing == scene::AntiAliasing::Taa;
  g.set("uDitherOffset", taa ? static_cast<float>(std::fmod(static_cast<double>(ctx.frameIndex) * 0.6180339887, 1.0)) : 0.0f);
  grass.bindMaterials(0, 1);
  if (ctx.reference()) {
    ctx.bladesDrawn += grass.drawReference(ctx.counters);
  } else {
    g.set("uHeightMap", 2);
    terrain.bindHeightMap(2);
    grass.setPlacementUniforms(g, ctx.layout, ctx.terrain, ctx.camera.position());
    auto tiles = scene::planTiles(ctx.layout, ctx.tileBounds, frustum, ctx.camera.position(), 1e30f, -1);
    const std::uint64_t before = ctx.counters.instances;
    grass.drawTiles(g, ctx.layout, tiles, ctx.counters, multi);
    ctx.bladesDrawn += ctx.counters.instances - before;
  }

  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  terrain_.use();
  terrain_.set("uViewProj", ctx.viewProj);
  terrain_.set("uAlbedoMap", 0);
  terrain_.set("uNormalMap", 1);
  terrain_.set("uRoughnessMap", 2);
  terrain_.set("uOcclusionMap", 3);
  terrain_.set("uCameraPos", ctx.camera.position());
  // The tint grows with the meadow's density (about 30 blades per square metre hide the soil).
  const float perSquareMetre = static_cast<float>(ctx.layout.count) / (ctx.layout.fieldSize * ctx.layout.fieldSize);
  terrain_.set("uGrassTint", ctx.reference() ? 0.0f : std::clamp(perSquareMetre / 30.0f, 0.0f, 1.0f));
  terrain.bindMaterials();
  terrain.drawVisible(ctx.reference(), ctx.tileBounds, frustum, ctx.counters);
}

}  // namespace render
