#include "render/UiCache.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace render {

namespace {

// FNV-1a over 64-bit words (the tail byte by byte): fast enough for the panel's few hundred KB of
// vertices, and any change of a position, uv, colour or index changes it.
struct Fingerprint {
  std::uint64_t h = 1469598103934665603ull;
  void word(std::uint64_t w) { h = (h ^ w) * 1099511628211ull; }
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
      std::uint64_t w;
      std::memcpy(&w, p + i, 8);
      word(w);
    }
    for (; i < n; ++i) word(p[i]);
  }
  template <typename T>
  void value(const T& v) { bytes(&v, sizeof v); }
};

}  // namespace

bool UiCache::create(std::string& error) {
  composite_ = gfx::Program("fullscreen.vert", "ui_composite.frag");
  if (!composite_) {
    error = composite_.error();
    return false;
  }
  valid_ = false;
  return true;
}

void UiCache::release() {
  composite_ = gfx::Program(gfx::NoCreate);
  fbo_ = gfx::Framebuffer(gfx::NoCreate);
  texture_ = gfx::Texture(gfx::NoCreate);
  width_ = height_ = 0;
  valid_ = false;
}

bool UiCache::resize(int width, int height) {
  if (width == width_ && height == height_ && fbo_.id()) return true;
  width_ = width;
  height_ = height;
  gfx::TextureDesc d;
  d.width = width;
  d.height = height;
  d.minFilter = d.magFilter = GL_NEAREST;
  texture_ = gfx::Texture(d, "settings panel (cached)");
  fbo_ = gfx::Framebuffer("settings panel (cached)");
  fbo_.attachColor(0, texture_);
  fbo_.setDrawBuffers(1);
  const bool ok = fbo_.check();
  gfx::Framebuffer::bindDefault();
  return ok;
}

bool UiCache::changed(const ImDrawData& data) {
  Fingerprint f;
  f.value(fontGeneration_);
  f.value(data.DisplayPos);
  f.value(data.DisplaySize);
  f.value(data.FramebufferScale);
  f.value(ImGui::GetIO().Fonts->TexID);
  float x0 = 1e30f, y0 = 1e30f, x1 = -1e30f, y1 = -1e30f;
  for (int l = 0; l < data.CmdListsCount; ++l) {
    const ImDrawList* list = data.CmdLists[l];
    f.bytes(list->VtxBuffer.Data, static_cast<std::size_t>(list->VtxBuffer.Size) * sizeof(ImDrawVert));
    f.bytes(list->IdxBuffer.Data, static_cast<std::size_t>(list->IdxBuffer.Size) * sizeof(ImDrawIdx));
    for (const ImDrawCmd& c : list->CmdBuffer) {
      f.value(c.ClipRect);
      f.value(c.TextureId);
      f.value(c.VtxOffset);
      f.value(c.IdxOffset);
      f.value(c.ElemCount);
      f.value(c.UserCallback);
      if (c.ElemCount == 0 || c.UserCallback) continue;
      // What this command can touch: its clip rectangle (the backend scissors to it).
      x0 = std::min(x0, c.ClipRect.x);
      y0 = std::min(y0, c.ClipRect.y);
      x1 = std::max(x1, c.ClipRect.z);
      y1 = std::max(y1, c.ClipRect.w);
    }
  }
  // The rectangle in framebuffer pixels, y up, within the display; empty when nothing is drawn.
  const ImVec2 s = data.FramebufferScale;
  const float fbHeight = data.DisplaySize.y * s.y;
  const int fbWidth = static_cast<int>(data.DisplaySize.x * s.x);
  auto clampX = [&](float v) { return std::clamp(static_cast<int>(v), 0, fbWidth); };
  auto clampY = [&](float v) { return std::clamp(static_cast<int>(v), 0, static_cast<int>(fbHeight)); };
  if (x1 > x0 && y1 > y0) {
    pendingRect_[0] = clampX(std::floor((x0 - data.DisplayPos.x) * s.x));
    pendingRect_[2] = clampX(std::ceil((x1 - data.DisplayPos.x) * s.x));
    pendingRect_[1] = clampY(std::floor(fbHeight - (y1 - data.DisplayPos.y) * s.y));
    pendingRect_[3] = clampY(std::ceil(fbHeight - (y0 - data.DisplayPos.y) * s.y));
  } else {
    pendingRect_[0] = pendingRect_[1] = pendingRect_[2] = pendingRect_[3] = 0;
  }
  const bool same = valid_ && f.h == fingerprint_;
  fingerprint_ = f.h;
  return !same;
}

void UiCache::beginRedraw(int outWidth, int outHeight) {
  valid_ = resize(outWidth, outHeight);
  fbo_.bind();
  glViewport(0, 0, outWidth, outHeight);
  // Only the panel's rectangle is composited, so only it needs clearing: a window-sized clear on a
  // software rasterizer costs as much as the panel itself (and the panel redraws on every frame
  // its position readout changes, while walking).
  std::copy(pendingRect_, pendingRect_ + 4, rect_);
  glEnable(GL_SCISSOR_TEST);
  glScissor(rect_[0], rect_[1], std::max(rect_[2] - rect_[0], 0), std::max(rect_[3] - rect_[1], 0));
  glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  ++redraws_;
}

void UiCache::endRedraw() { gfx::Framebuffer::bindDefault(); }

void UiCache::composite(int outWidth, int outHeight) const {
  if (!valid_ || rect_[2] <= rect_[0] || rect_[3] <= rect_[1]) return;
  gfx::Framebuffer::bindDefault();
  glViewport(0, 0, outWidth, outHeight);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  glEnable(GL_SCISSOR_TEST);
  glScissor(rect_[0], rect_[1], rect_[2] - rect_[0], rect_[3] - rect_[1]);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  composite_.use();
  texture_.bind(0);
  composite_.set("uPanel", 0);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glDepthMask(GL_TRUE);
}

}  // namespace render
