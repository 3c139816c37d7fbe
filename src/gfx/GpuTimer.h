// GPU time per named pass from timer queries (EXT_disjoint_timer_query_webgl2 in the browser,
// GL_EXT_disjoint_timer_query natively). Results arrive a few frames late; a disjoint event (the
// GPU was interrupted) discards them. Where the extension is missing, available() is false and
// every call is a no-op.
#pragma once

#include "gfx/Gl.h"

#include <array>
#include <string>
#include <vector>

namespace gfx {

class GpuTimer {
 public:
  static constexpr int kMaxPasses = 8;
  static constexpr int kLatency = 4;  // frames of queries in flight per pass

  GpuTimer() = default;
  ~GpuTimer();
  GpuTimer(const GpuTimer&) = delete;
  GpuTimer& operator=(const GpuTimer&) = delete;

  // Call once per context (after creation or restoration).
  void init(const std::vector<std::string>& passNames);
  void release();
  bool available() const { return available_; }

  void begin(int pass);
  void end(int pass);
  // Collects finished queries; call once per frame, outside any begin/end.
  void collect();

  // Median milliseconds per pass over the last kWindow results (negative until one arrived): a
  // median, because one frame's shader compilation or a busy machine must not skew it.
  static constexpr int kWindow = 8;
  float ms(int pass) const;
  const std::vector<std::string>& names() const { return names_; }

 private:
  bool available_ = false;
  std::vector<std::string> names_;
  std::vector<std::array<GLuint, kLatency>> queries_;
  std::vector<std::array<bool, kLatency>> pending_;
  std::vector<int> next_;
  std::vector<std::vector<float>> samples_;  // ring of the last kWindow results per pass
  std::vector<int> sampleNext_;
  int active_ = -1;
};

}  // namespace gfx
