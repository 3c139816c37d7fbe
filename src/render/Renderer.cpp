#include "render/Renderer.h"

#include "render/Meshes.h"
#include "scene/Jitter.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

namespace render {

bool Renderer::create(const scene::Settings& first, std::string& error, bool progressive) {
  gfx::resetExtensionCache();
  gfx::Program::resetBuildLog();
  const char* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  rendererName_ = name ? name : "unknown";
  GLint maxTexture = 0, maxRenderbuffer = 0, maxViewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxRenderbuffer);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, maxViewport);
  maxFramebufferSize_ = std::max(1, std::min({maxTexture, maxRenderbuffer, maxViewport[0], maxViewport[1]}));
  // RGBA16F normals need float colour rendering; without it the G-buffer stores 8-bit normals.
  floatNormals_ = gfx::hasExtension("EXT_color_buffer_float");
  if (!floatNormals_)
    std::printf("[renderer] EXT_color_buffer_float missing: G-buffer normals and the atmosphere's LUTs fall back to RGBA8\n");
  full_ = false;
  seed_.reset();
  // What the start's picture needs: the terrain's heights and two small programs.
  clipmap_.create();
  preview_.create();
  if (progressive) {
    preview_.prepare();
    glFlush();
    return true;
  }
  return startFull(first, error);
}

bool Renderer::startFull(const scene::Settings& first, std::string& error) {
  if (full_) return true;
  if (!atmosphere_.create(floatNormals_, error) || !trail_.create(floatNormals_, error) || !shadow_.create(error) || !gbufferPass_.create(floatNormals_, error) ||
      !water_.create(floatNormals_, error) || !depthOut_.create(error) ||
      !lighting_.create(floatNormals_, error) || !rain_.create(error) || !post_.create(error))
    return false;
  full_ = true;
  prepare(first);
  terrain_.createMaterials();
  growth_.create();
  grass_.create();
  if (seed_) grass_.setSeed(*seed_);
  timer_.init({"shadow", "gbuffer", "lighting", "post"});
  return true;
}

void Renderer::release() {
  full_ = false;
  preview_.release();
  timer_.release();
  atmosphere_.release();
  trail_.release();
  shadow_.release();
  gbufferPass_.release();
  water_.release();
  lighting_.release();
  rain_.release();
  post_.release();
  gbuffer_.release();
  probe_.release();
  depthOut_.release();
  probeTried_ = false;
  terrain_.release();
  clipmap_.release();
  growth_.release();
  grass_.release();
}

void Renderer::setField(const scene::HeightGrid* grid) {
  if (grid) terrain_.build(*grid);
  else terrain_.drop();
}

bool Renderer::setGrass(const scene::GrassLayout& layout, const scene::Terrain& terrain, bool reference) {
  error_.clear();
  if (!reference) {
    grass_.dropReferenceBlades();
    return true;
  }
  bool ok = grass_.setReferenceBlades(layout, terrain);
  error_ = grass_.error();
  return ok;
}

void Renderer::readBack(Capture& c, int w, int h) const {
  c.width = w;
  c.height = h;
  c.rgba.resize(static_cast<std::size_t>(w) * h * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, c.rgba.data());
  // GL's rows start at the bottom; images start at the top.
  const std::size_t row = static_cast<std::size_t>(w) * 4;
  std::vector<std::uint8_t> tmp(row);
  for (int y = 0; y < h / 2; ++y) {
    std::uint8_t* a = c.rgba.data() + y * row;
    std::uint8_t* b = c.rgba.data() + (h - 1 - y) * row;
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
  c.ready = true;
  c.requested = false;
}

double Renderer::depthAt(int x, int y) {
  if (!probeTried_) {
    probeTried_ = true;
    std::string error;
    if (!probe_.create(error)) std::fprintf(stderr, "[renderer] the depth probe could not be made: %s\n", error.c_str());
  }
  return probe_.depthAt(gbuffer_, x, y);
}

gfx::ProgramList Renderer::programs(const scene::Settings& s) const {
  gfx::ProgramList programs;
  atmosphere_.listPrograms(s, programs);
  trail_.listPrograms(s, programs);
  grass_.cache().listPrograms(s, programs);
  shadow_.listPrograms(s, programs);
  gbufferPass_.listPrograms(s, programs);
  water_.listPrograms(s, programs);
  lighting_.listPrograms(s, programs);
  rain_.listPrograms(s, programs);
  post_.listPrograms(s, programs);
  if (meshes_) meshes_->listPrograms(s.lightType == scene::LightType::Point, programs);
  return programs;
}

bool Renderer::prepare(const scene::Settings& s) const {
  if (!full_) return false;
  const gfx::ProgramList programs = this->programs(s);
  // Every compile is started before any status is asked for.
  for (const gfx::Program* p : programs) p->request();
  glFlush();  // the driver starts on them now, not when the frame's draws are flushed
  bool ready = true;
  for (const gfx::Program* p : programs) ready = p->ready() && ready;
  return ready;
}

bool Renderer::renderPreview(const FrameContext& ctx, int outWidth, int outHeight) {
  if (!preview_.render(ctx, clipmap_, outWidth, outHeight)) {
    error_ = preview_.error();
    return false;
  }
  return true;
}

void Renderer::render(FrameContext& ctx, int outWidth, int outHeight, Capture* capture) {
  preview_.dropTarget();
  // Every program of the frame is built (and its uniforms looked up) before the first draw: in a
  // browser, asking about a program waits until the GPU process has done all that was queued
  // before the question, so asking between passes would wait for the earlier passes to be drawn.
  for (const gfx::Program* p : programs(ctx.settings)) p->id();

  ctx.meshes = meshes_;
  timer_.collect();
  if (!gbuffer_.resize(ctx.width, ctx.height, floatNormals_)) error_ = gbuffer_.error();
  if (!post_.resize(ctx.width, ctx.height)) error_ = post_.error();
  shadow_.prepare(ctx.light, ShadowPass::cascadeCount(ctx.settings));

  // 0. The atmosphere's LUTs (when the sun, the air or the exposure moved) and the weather map, read
  //    by the sky, the lighting and the wind; then the trampling trail, read by the grass below.
  atmosphere_.render(ctx);
  trail_.render(ctx);
  grass_.setTrail(trail_.current(), trail_.origin());
  grass_.setWetness(ctx.wetness);
  grass_.setRelief(ctx.terrain.land() ? 0.0f : 1.0f);
  grass_.setGrowIn(std::clamp(ctx.growIn, 0.0f, 1.0f));
  grass_.setGrowth(&growth_);

  // 1. The blade cache: tiles coming into reach get their blades' placement and look computed once.
  grass_.cache().update(ctx, [&](const gfx::Program& p) {
    grass_.setUniforms(p, ctx.settings, ctx.time, ctx.origin, ctx.camera.position(), static_cast<float>(ctx.layout.density()));
    grass_.setPlacementUniforms(p, ctx.layout, ctx.screenDensity);
    clipmap_.bind(p, 2, ctx.clipmap, ctx.origin);
  });

  // 2. Shadow map(s) of the light.
  if (ctx.settings.shadows) {
    timer_.begin(kPassShadow);
    shadow_.render(ctx, terrain_, clipmap_, grass_);
    timer_.end(kPassShadow);
  }

  // 3. Geometry into the G-buffer.
  timer_.begin(kPassGBuffer);
  gbufferPass_.render(ctx, gbuffer_, terrain_, clipmap_, grass_);
  water_.render(ctx, clipmap_);
  timer_.end(kPassGBuffer);
  if (capture && capture->requested && capture->coverage) {
    gbuffer_.bindAlbedoForReading();
    readBack(*capture, ctx.width, ctx.height);
    gfx::Framebuffer::bindDefault();
  }

  // 4. Deferred lighting into the scene target.
  timer_.begin(kPassLighting);
  lighting_.render(ctx, gbuffer_, shadow_.map(), atmosphere_, post_.sceneTarget(), ctx.width, ctx.height);
  // The rain's streaks over the lit scene, hidden by what stands in front of them.
  rain_.render(ctx, gbuffer_, atmosphere_, post_.sceneTarget(), ctx.width, ctx.height);
  timer_.end(kPassLighting);

  // 5. Anti-aliasing, then the present into the default framebuffer at the output size.
  timer_.begin(kPassPost);
  post_.render(ctx, gbuffer_, outWidth, outHeight);
  if (ctx.writeDepth) {
    // The G-buffer holds this frame's picture shifted by its TAA jitter (scene/Jitter.h): each
    // output pixel reads the texel its unjittered point fell on.
    glm::vec2 jitter(0.0f);
    if (ctx.settings.antiAliasing == scene::AntiAliasing::Taa)
      jitter = scene::jitterPixels(ctx.frameIndex) / glm::vec2(static_cast<float>(ctx.width), static_cast<float>(ctx.height));
    depthOut_.render(gbuffer_, outWidth, outHeight, jitter);
  }
  timer_.end(kPassPost);
  if (capture && capture->requested && !capture->coverage) readBack(*capture, outWidth, outHeight);
}

}  // namespace render
