#include "ui/UiCache.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace ui {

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

// One triangle over the screen, and one texel of the panel's picture per pixel, premultiplied
// (blended with ONE / ONE_MINUS_SRC_ALPHA, within the panel's rectangle: a scissor).
const char* const kCompositeVertex = R"glsl(#version 300 es
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
})glsl";
const char* const kCompositeFragment = R"glsl(#version 300 es
precision mediump float;
uniform sampler2D uPanel;
out vec4 outColor;
void main() { outColor = texelFetch(uPanel, ivec2(gl_FragCoord.xy), 0); })glsl";

GLuint compile(GLenum stage, const char* source, std::string& error) {
  GLuint s = glCreateShader(stage);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = GL_FALSE;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = "";
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    error = std::string("the panel's composite ") + (stage == GL_VERTEX_SHADER ? "vertex" : "fragment") +
            " shader did not compile: " + log;
    glDeleteShader(s);
    return 0;
  }
  return s;
}

}  // namespace

bool UiCache::create(std::string& error) {
  release();
  const GLuint vs = compile(GL_VERTEX_SHADER, kCompositeVertex, error);
  const GLuint fs = vs ? compile(GL_FRAGMENT_SHADER, kCompositeFragment, error) : 0;
  if (!fs) {
    if (vs) glDeleteShader(vs);
    return false;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[1024] = "";
    glGetProgramInfoLog(program_, sizeof log, nullptr, log);
    error = std::string("the panel's composite program did not link: ") + log;
    release();
    return false;
  }
  panelUniform_ = glGetUniformLocation(program_, "uPanel");
  glGenVertexArrays(1, &vertexArray_);
  valid_ = false;
  return true;
}

void UiCache::release() {
  if (program_) glDeleteProgram(program_);
  if (vertexArray_) glDeleteVertexArrays(1, &vertexArray_);
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (texture_) glDeleteTextures(1, &texture_);
  program_ = vertexArray_ = fbo_ = texture_ = 0;
  width_ = height_ = 0;
  valid_ = false;
}

void UiCache::forget() {
  program_ = vertexArray_ = fbo_ = texture_ = 0;
  width_ = height_ = 0;
  valid_ = false;
}

bool UiCache::resize(int width, int height) {
  if (width == width_ && height == height_ && fbo_) return true;
  width_ = width;
  height_ = height;
  if (!texture_) glGenTextures(1, &texture_);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  if (!fbo_) glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  const GLenum buffer = GL_COLOR_ATTACHMENT0;
  glDrawBuffers(1, &buffer);
  const bool ok = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (!ok) std::fprintf(stderr, "[ui] the panel's %dx%d cache framebuffer is incomplete\n", width, height);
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
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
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

void UiCache::endRedraw() { glBindFramebuffer(GL_FRAMEBUFFER, 0); }

void UiCache::composite(int outWidth, int outHeight) const {
  if (!valid_ || !program_ || rect_[2] <= rect_[0] || rect_[3] <= rect_[1]) return;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, outWidth, outHeight);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glDisable(GL_CULL_FACE);
  glEnable(GL_SCISSOR_TEST);
  glScissor(rect_[0], rect_[1], rect_[2] - rect_[0], rect_[3] - rect_[1]);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFuncSeparate(GL_ONE, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glUseProgram(program_);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glUniform1i(panelUniform_, 0);
  glBindVertexArray(vertexArray_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glDepthMask(GL_TRUE);
}

}  // namespace ui
