#include "harness/core/blob_cache.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "harness/core/atomic_file.h"

namespace shadebench {
namespace {
constexpr char kMagic[8] = {'S', 'B', 'B', 'L', 'O', 'B', 0, 1};

struct Header {
  char magic[8];
  uint64_t key;
  uint64_t size;
  uint64_t checksum;  // FNV-1a 64 of the payload
};
}  // namespace

uint64_t fnv1a64(const void* data, size_t n, uint64_t h) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}

std::string BlobCache::path_for(uint64_t key, const std::string& kind) const {
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.", static_cast<unsigned long long>(key));
  return (std::filesystem::path(dir_) / (name + kind)).string();
}

std::shared_ptr<const std::string> BlobCache::load(uint64_t key, const std::string& kind) {
  auto it = memory_.find({key, kind});
  if (it != memory_.end()) return it->second;
  if (dir_.empty()) return nullptr;
  std::error_code ec;
  const std::string path = path_for(key, kind);
  if (!std::filesystem::is_regular_file(path, ec)) return nullptr;  // a FIFO would block: a miss
  std::ifstream in(path, std::ios::binary);
  Header h{};
  if (!in || !in.read(reinterpret_cast<char*>(&h), sizeof h)) return nullptr;
  if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0 || h.key != key) return nullptr;
  const uintmax_t on_disk = std::filesystem::file_size(path, ec);
  if (ec || on_disk != sizeof h + h.size) return nullptr;  // truncated, or trailing bytes
  std::string bytes(static_cast<size_t>(h.size), '\0');
  if (!in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()))) return nullptr;
  if (fnv1a64(bytes.data(), bytes.size()) != h.checksum) return nullptr;
  auto shared = std::make_shared<const std::string>(std::move(bytes));
  remember(key, kind, shared);
  return shared;
}

void BlobCache::remember(uint64_t key, const std::string& kind, std::shared_ptr<const std::string> bytes) {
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

void BlobCache::store(uint64_t key, const std::string& kind, std::string bytes) {
  auto shared = std::make_shared<const std::string>(std::move(bytes));
  remember(key, kind, shared);
  if (dir_.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw std::runtime_error("cache '" + dir_ + "': " + ec.message());
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.key = key, h.size = shared->size(), h.checksum = fnv1a64(shared->data(), shared->size());
  std::string blob(sizeof h, '\0');
  std::memcpy(blob.data(), &h, sizeof h);
  blob += *shared;
  write_file_atomic(path_for(key, kind), blob);
}

}  // namespace shadebench
