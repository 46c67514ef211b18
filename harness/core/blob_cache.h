#pragma once
// Bytes cached by content hash, in memory for the process and on disk (DIR/<key>.<kind>), with the
// reference cache's guards: a file that is truncated, corrupt, of another format or for another key is
// never trusted (a miss, replaced by the next store). What the lightmap baker's results go through.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace shadebench {

class BlobCache {
 public:
  explicit BlobCache(std::string dir) : dir_(std::move(dir)) {}  // empty: memory only
  std::shared_ptr<const std::string> load(uint64_t key, const std::string& kind);  // null: a miss
  // Keeps it in memory; writes it atomically to disk (a disk failure throws std::runtime_error, the
  // memory copy stays).
  void store(uint64_t key, const std::string& kind, std::string bytes);
  std::string path_for(uint64_t key, const std::string& kind) const;

 private:
  void remember(uint64_t key, const std::string& kind, std::shared_ptr<const std::string> bytes);
  std::string dir_;
  // The most recent entries, at most kMemoryBytes in all (a field's bake is half a GiB).
  static constexpr size_t kMemoryBytes = size_t{768} << 20;
  std::map<std::pair<uint64_t, std::string>, std::shared_ptr<const std::string>> memory_;
  std::vector<std::pair<uint64_t, std::string>> order_;  // oldest first
  size_t memory_bytes_ = 0;
};

// FNV-1a 64 over bytes, chained through `h`.
uint64_t fnv1a64(const void* data, size_t n, uint64_t h = 0xcbf29ce484222325ull);

}  // namespace shadebench
