#include "harness/core/reference/reference_cache.h"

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
constexpr char kMagic[8] = {'S', 'B', 'R', 'E', 'F', 0, 0, 1};
constexpr uint32_t kFormatVersion = 1;

struct Header {
  char magic[8];
  uint32_t version;
  int32_t width, height;
  uint64_t key;
  uint64_t checksum;  // ContentHash of the payload
};

uint64_t checksum(const ReferenceImage& img) {
  return ContentHash()
      .add_bytes(img.color.pixels.data(), img.color.pixels.size() * sizeof(float))
      .add_bytes(img.ids.ids.data(), img.ids.ids.size() * sizeof(int32_t))
      .value();
}
}  // namespace

std::string ReferenceCache::path_for(uint64_t key) const {
  char name[32];
  std::snprintf(name, sizeof name, "%016llx.sbref", static_cast<unsigned long long>(key));
  return (std::filesystem::path(dir_) / name).string();
}

std::optional<ReferenceImage> ReferenceCache::load(uint64_t key, int width, int height) const {
  if (dir_.empty()) return std::nullopt;
  // A regular file only: a FIFO in the cache would block the run for ever, so anything else is a miss
  // (and the entry written after the reference is rendered replaces it).
  const auto file = OpenFile::open(path_for(key));  // nor a link: opened without following one
  if (!file) return std::nullopt;
  std::ifstream in(file->path(), std::ios::binary);
  if (!in) return std::nullopt;
  Header h{};
  if (!in.read(reinterpret_cast<char*>(&h), sizeof h)) return std::nullopt;
  if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0 || h.version != kFormatVersion || h.key != key || h.width != width ||
      h.height != height)
    return std::nullopt;
  ReferenceImage img;
  img.color.width = img.ids.width = width;
  img.color.height = img.ids.height = height;
  img.color.pixels.resize(static_cast<size_t>(width) * height * 4);
  img.ids.ids.resize(static_cast<size_t>(width) * height);
  const size_t color_bytes = img.color.pixels.size() * sizeof(float), id_bytes = img.ids.ids.size() * sizeof(int32_t);
  if (!in.read(reinterpret_cast<char*>(img.color.pixels.data()), static_cast<std::streamsize>(color_bytes)) ||
      !in.read(reinterpret_cast<char*>(img.ids.ids.data()), static_cast<std::streamsize>(id_bytes)))
    return std::nullopt;                                                // truncated
  if (in.peek() != std::char_traits<char>::eof()) return std::nullopt;  // trailing bytes: not ours
  if (checksum(img) != h.checksum) return std::nullopt;
  return img;
}

void ReferenceCache::store(uint64_t key, const ReferenceImage& img) const {
  if (dir_.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) throw std::runtime_error("reference cache '" + dir_ + "': " + ec.message());
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.version = kFormatVersion;
  h.width = img.color.width;
  h.height = img.color.height;
  h.key = key;
  const size_t color_bytes = img.color.pixels.size() * sizeof(float), id_bytes = img.ids.ids.size() * sizeof(int32_t);
  h.checksum = checksum(img);
  std::string blob(sizeof h + color_bytes + id_bytes, '\0');
  std::memcpy(blob.data(), &h, sizeof h);
  std::memcpy(blob.data() + sizeof h, img.color.pixels.data(), color_bytes);
  std::memcpy(blob.data() + sizeof h + color_bytes, img.ids.ids.data(), id_bytes);
  write_file_atomic(path_for(key), blob);
}

}  // namespace shadebench
