#include "harness/gl/frame_clock.h"

#include "harness/core/input_error.h"

namespace shadebench {

GpuTimerRing::GpuTimerRing() { glGenQueries(kDepth, queries_.data()); }
GpuTimerRing::~GpuTimerRing() { glDeleteQueries(kDepth, queries_.data()); }

void GpuTimerRing::begin() {
  if (pending_[next_]) collect(next_);
  glBeginQuery(GL_TIME_ELAPSED, queries_[next_]);
}

void GpuTimerRing::end() {
  glEndQuery(GL_TIME_ELAPSED);
  pending_[next_] = true;
  next_ = (next_ + 1) % kDepth;
}

void GpuTimerRing::collect(int slot) {
  GLuint64 ns = 0;
  glGetQueryObjectui64v(queries_[slot], GL_QUERY_RESULT, &ns);
  pending_[slot] = false;
  if (results) results->push_back(static_cast<double>(ns) * 1e-6);
}

void GpuTimerRing::drain() {
  for (int k = 0; k < kDepth; ++k) {
    int slot = (next_ + k) % kDepth;  // oldest first
    if (pending_[slot]) collect(slot);
  }
}

}  // namespace shadebench
