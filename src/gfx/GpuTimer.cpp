#include "gfx/GpuTimer.h"

#include <algorithm>

namespace gfx {

#ifndef GL_TIME_ELAPSED_EXT
#define GL_TIME_ELAPSED_EXT 0x88BF
#endif
#ifndef GL_GPU_DISJOINT_EXT
#define GL_GPU_DISJOINT_EXT 0x8FBB
#endif

GpuTimer::~GpuTimer() { release(); }

void GpuTimer::release() {
  for (auto& q : queries_)
    for (GLuint id : q)
      if (id) glDeleteQueries(1, &id);
  queries_.clear();
  pending_.clear();
  next_.clear();
  samples_.clear();
  sampleNext_.clear();
  available_ = false;
  active_ = -1;
}

void GpuTimer::init(const std::vector<std::string>& passNames) {
  release();
  names_ = passNames;
  available_ = hasExtension("EXT_disjoint_timer_query_webgl2") || hasExtension("EXT_disjoint_timer_query");
  samples_.assign(names_.size(), {});
  sampleNext_.assign(names_.size(), 0);
  if (!available_) return;
  queries_.resize(names_.size());
  pending_.resize(names_.size());
  next_.assign(names_.size(), 0);
  for (std::size_t p = 0; p < names_.size(); ++p) {
    glGenQueries(kLatency, queries_[p].data());
    pending_[p].fill(false);
  }
}

void GpuTimer::begin(int pass) {
  if (!available_ || active_ >= 0 || pass >= static_cast<int>(queries_.size())) return;
  int slot = next_[pass];
  if (pending_[pass][slot]) return;  // all slots busy: skip this frame's measurement
  glBeginQuery(GL_TIME_ELAPSED_EXT, queries_[pass][slot]);
  active_ = pass;
}

void GpuTimer::end(int pass) {
  if (!available_ || active_ != pass) return;
  glEndQuery(GL_TIME_ELAPSED_EXT);
  pending_[pass][next_[pass]] = true;
  next_[pass] = (next_[pass] + 1) % kLatency;
  active_ = -1;
}

void GpuTimer::collect() {
  if (!available_) return;
  GLint disjoint = 0;
  glGetIntegerv(GL_GPU_DISJOINT_EXT, &disjoint);
  for (std::size_t p = 0; p < queries_.size(); ++p)
    for (int s = 0; s < kLatency; ++s) {
      if (!pending_[p][s]) continue;
      GLuint ready = 0;
      glGetQueryObjectuiv(queries_[p][s], GL_QUERY_RESULT_AVAILABLE, &ready);
      if (!ready) continue;
      GLuint ns = 0;
      glGetQueryObjectuiv(queries_[p][s], GL_QUERY_RESULT, &ns);
      pending_[p][s] = false;
      if (disjoint) continue;
      float v = static_cast<float>(ns) * 1e-6f;
      auto& ring = samples_[p];
      if (static_cast<int>(ring.size()) < kWindow) ring.push_back(v);
      else ring[sampleNext_[p]] = v;
      sampleNext_[p] = (sampleNext_[p] + 1) % kWindow;
    }
}

float GpuTimer::ms(int pass) const {
  if (pass < 0 || pass >= static_cast<int>(samples_.size()) || samples_[pass].empty()) return -1.0f;
  std::vector<float> v = samples_[pass];
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace gfx
