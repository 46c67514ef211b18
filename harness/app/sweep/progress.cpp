#include "harness/app/sweep/progress.h"

#include <unistd.h>
#include <cstdio>

namespace shadebench {

std::string format_duration(double s) {
  char buf[32];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  else
    std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s) / 3600, (static_cast<int>(s) / 60) % 60);
  return buf;
}

Progress::Progress(size_t total, bool enabled)
    : total_(total), enabled_(enabled), tty_(isatty(STDERR_FILENO)), start_(std::chrono::steady_clock::now()) {}

void Progress::step(size_t done, const std::string& what) {
  if (!enabled_) return;
  double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string eta = done > 0 ? format_duration(elapsed / done * (total_ - done)) : "?";
  char head[96];
  std::snprintf(head, sizeof head, "[%zu/%zu] elapsed %s, ETA %s: ", done + 1, total_, format_duration(elapsed).c_str(), eta.c_str());
  std::string line = head + what;
  if (tty_) {
    std::string pad = line.size() < last_len_ ? std::string(last_len_ - line.size(), ' ') : "";
    std::fprintf(stderr, "\r%s%s", line.c_str(), pad.c_str());
    last_len_ = line.size();
  } else {
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  std::fflush(stderr);
}

void Progress::finish() {
  if (enabled_ && tty_ && last_len_) std::fprintf(stderr, "\n");
}

}  // namespace shadebench
