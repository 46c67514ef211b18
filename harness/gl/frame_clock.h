#pragma once
// Which clock a frame time comes from. On software rasterisers GL timer queries do not cover
// rasterisation (docs/machine.md), so `auto` uses the wall clock there and timer queries elsewhere.
#include <array>
#include <string>
#include <vector>

#include <glad/gl.h>

#include "harness/core/gl_choices.h"

namespace shadebench {

// GL_TIME_ELAPSED queries in a ring, read back kDepth frames after they were issued, so that reading a
// result never waits on the frame just submitted (on real GPUs, where frames are not glFinish'ed
// before the result is needed).
class GpuTimerRing {
 public:
  static constexpr int kDepth = 4;
  GpuTimerRing();
  ~GpuTimerRing();
  GpuTimerRing(const GpuTimerRing&) = delete;
  GpuTimerRing& operator=(const GpuTimerRing&) = delete;
  void begin();  // starts the next query
  void end();    // ends it; reads back the one issued kDepth frames ago into the results
  void drain();  // reads back every query still in flight
  // Results in issue order, in milliseconds; `results` is reserved by the caller (no allocation).
  std::vector<double>* results = nullptr;

 private:
  void collect(int slot);
  std::array<GLuint, kDepth> queries_{};
  std::array<bool, kDepth> pending_{};
  int next_ = 0;
};

}  // namespace shadebench
