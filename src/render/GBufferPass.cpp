#include "render/GBufferPass.h"

namespace render {

bool GBufferPass::create(bool floatNormals, std::string& error) {
  std::vector<std::string> defines;
  if (!floatNormals) defines.push_back("NORMAL_8BIT");
  terrain_ = gfx::Program("terrain.vert", "terrain.frag", defines);
  grass_ = gfx::Program("grass.vert", "grass.frag", defines);
  for (const gfx::Program* p : {&terrain_, &grass_})
    if (!*p) {
      error = p->error();
      return false;
    }
  return true;
}

void GBufferPass::release() {
  terrain_ = gfx::Program(gfx::NoCreate);
  grass_ = gfx::Program(gfx::NoCreate);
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

  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  terrain_.use();
  terrain_.set("uViewProj", ctx.viewProj);
  terrain_.set("uAlbedoMap", 0);
  terrain_.set("uNormalMap", 1);
  terrain_.set("uRoughnessMap", 2);
  terrain_.set("uOcclusionMap", 3);
  terrain.bindMaterials();
  terrain.draw();
  ctx.counters.add(1, terrain.vertexCount());

  glDisable(GL_CULL_FACE);
  grass_.use();
  grass_.set("uViewProj", ctx.viewProj);
  grass_.set("uGrassAlbedo", 0);
  grass_.set("uGrassMaterial", 1);
  grass.setUniforms(grass_, ctx.settings, ctx.time);
  grass.bindMaterials(0, 1);
  grass.draw();
  if (grass.bladeCount() > 0) ctx.counters.add(grass.bladeCount(), grass.bladeCount() * GrassRenderer::kBladeVertices);
}

}  // namespace render
