#include "harness/core/blob_cache.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "harness/core/atomic_file.h"
#include "harness/core/content_hash.h"
#include "harness/core/folder.h"

namespace shadebench {
namespace {
constexpr char kMagic[8] = {'S', 'B', 'B', 'L', 'O', 'B', 0, 2};

struct Header {
  char magic[8];
  uint64_t key;
  uint64_t size;
  uint64_t checksum;  // ContentHash::add_words of the payload
};
}  // namespace

std::string BlobCache::path_for(uint64_t key, const std::string& kind) const {
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.", static_cast<unsigned long long>(key));
  return (std::filesystem::path(dir_) / (name + kind)).string();
}

std::shared_ptr<const Blob> BlobCache::load(uint64_t key, const std::string& kind) {
  auto it = memory_.find({key, kind});
  if (it != memory_.end()) return it->second;
  if (dir_.empty()) return nullptr;
  // A regular file only, opened without following a link: a FIFO would block, a link leads outside.
  // Either is a miss (and the entry stored after the bake replaces it, link and all).
  const auto file = OpenFile::open(path_for(key, kind));
  if (!file) return nullptr;
  std::ifstream in(file->path(), std::ios::binary);
  Header h{};
  if (!in || !in.read(reinterpret_cast<char*>(&h), sizeof h)) return nullptr;
  if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0 || h.key != key) return nullptr;
  if (file->size() != sizeof h + h.size) return nullptr;  // truncated, or trailing bytes
  auto bytes = std::make_shared<Blob>(static_cast<size_t>(h.size));
  if (!in.read(bytes->data(), static_cast<std::streamsize>(bytes->size()))) return nullptr;
  if (ContentHash().add_words(bytes->data(), bytes->size()).value() != h.checksum) return nullptr;
  remember(key, kind, bytes);
  return bytes;
}

void BlobCache::remember(uint64_t key, const std::string& kind, std::shared_ptr<const Blob> bytes) {
  if (bytes->size() > kMemoryBytes || memory_.count({key, kind})) return;
  while (memory_bytes_ + bytes->size() > kMemoryBytes && !order_.empty()) {
    memory_bytes_ -= memory_[order_.front()]->size();
    memory_.erase(order_.front());
    order_.erase(order_.begin());
  }
  memory_bytes_ += bytes->size();
  memory_[{key, kind}] = bytes;
  order_.push_back({key, kind});
}

void BlobCache::store(uint64_t key, const std::string& kind, std::shared_ptr<const Blob> shared) {
  remember(key, kind, shared);
  if (dir_.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw std::runtime_error("cache '" + dir_ + "': " + ec.message());
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.key = key, h.size = shared->size(), h.checksum = ContentHash().add_words(shared->data(), shared->size()).value();
  // The header, then the payload, through one exclusive temporary (no copy of the payload).
  write_file_atomic(path_for(key, kind),
                    {std::string_view(reinterpret_cast<const char*>(&h), sizeof h), std::string_view(shared->data(), shared->size())});
}

}  // namespace shadebench
