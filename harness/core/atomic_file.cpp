#include "harness/core/atomic_file.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace shadebench {
namespace fs = std::filesystem;

void write_via_temporary(const std::string& path, const std::function<void(const std::string& tmp)>& write) {
  fs::path p(path);
  fs::path tmp = p.parent_path() / (p.stem().string() + ".tmp" + std::to_string(getpid()) + p.extension().string());
  try {
    write(tmp.string());
    fs::rename(tmp, p);
  } catch (...) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw;
  }
}

void write_file_atomic(const std::string& path, const std::string& content) {
  write_via_temporary(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot write (" + tmp + ")");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) throw std::runtime_error(path + ": write failed (disk full?)");
  });
}

}  // namespace shadebench
