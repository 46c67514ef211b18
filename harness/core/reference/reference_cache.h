#pragma once
// References cached on disk by content hash (reference_key), so that every variant of a case and the
// next run reuse one render. A file that is truncated, corrupt, from another version or for another
// key is detected and never trusted: the reference is recomputed and the file replaced.
#include <cstdint>
#include <optional>
#include <string>

#include "harness/core/reference/reference_renderer.h"

namespace shadebench {

class ReferenceCache {
 public:
  explicit ReferenceCache(std::string dir) : dir_(std::move(dir)) {}  // empty: no disk cache
  std::optional<ReferenceImage> load(uint64_t key, int width, int height) const;
  void store(uint64_t key, const ReferenceImage& image) const;  // atomic; throws std::runtime_error
  std::string path_for(uint64_t key) const;

 private:
  std::string dir_;
};

}  // namespace shadebench
