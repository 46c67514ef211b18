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

// Bytes that are not zeroed before they are filled: a bake is tens of MiB, and zeroing them would cost
// as much as reading them.
class Blob {
 public:
  explicit Blob(size_t size) : size_(size), bytes_(new char[size]) {}
  char* data() { return bytes_.get(); }
  const char* data() const { return bytes_.get(); }
  size_t size() const { return size_; }

 private:
  size_t size_;
  std::unique_ptr<char[]> bytes_;
};

class BlobCache {
 public:
  explicit BlobCache(std::string dir) : dir_(std::move(dir)) {}             // empty: memory only
  std::shared_ptr<const Blob> load(uint64_t key, const std::string& kind);  // null: a miss
  // Keeps it in memory; writes it atomically to disk (a disk failure throws std::runtime_error, the
  // memory copy stays).
  void store(uint64_t key, const std::string& kind, std::shared_ptr<const Blob> bytes);
  std::string path_for(uint64_t key, const std::string& kind) const;

 private:
  void remember(uint64_t key, const std::string& kind, std::shared_ptr<const Blob> bytes);
  std::string dir_;
  // The most recent entries, at most kMemoryBytes in all (a full 4-page lightmap, 768 MiB packed, is
  // kept on disk only).
  static constexpr size_t kMemoryBytes = size_t{768} << 20;
  std::map<std::pair<uint64_t, std::string>, std::shared_ptr<const Blob>> memory_;
  std::vector<std::pair<uint64_t, std::string>> order_;  // oldest first
  size_t memory_bytes_ = 0;
};

}  // namespace shadebench
