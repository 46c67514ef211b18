#pragma once
// The progress line on stderr: step i of N, the case, elapsed and ETA. Redraws in place on a terminal,
// prints plain lines otherwise (CI logs).
#include <chrono>
#include <string>

namespace shadebench {
class Progress {
 public:
  Progress(size_t total_steps, bool enabled);
  void step(size_t done, const std::string& what);  // `done` steps finished before this one
  void finish();

 private:
  size_t total_;
  bool enabled_, tty_;
  std::chrono::steady_clock::time_point start_;
  size_t last_len_ = 0;
};
std::string format_duration(double seconds);  // 75 -> "1m15s"
}  // namespace shadebench
