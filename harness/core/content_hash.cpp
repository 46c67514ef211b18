#include "harness/core/content_hash.h"

#include <cstring>
#include <fstream>

namespace shadebench {
namespace {
constexpr uint64_t kPrime = 0x100000001b3ull;
}

ContentHash& ContentHash::add(const std::string& s) {
  add(s.size());
  return add_bytes(s.data(), s.size());
}

ContentHash& ContentHash::add_bytes(const void* data, size_t n) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * kPrime;
  return *this;
}

ContentHash& ContentHash::add_words(const void* data, size_t n) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    uint64_t w;
    std::memcpy(&w, p + i, 8);
    h_ = (h_ ^ w) * kPrime;
  }
  return add_bytes(p + i, n - i);
}

uint64_t hash_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return 0;
  ContentHash h;
  std::vector<char> buf(size_t{1} << 16);
  while (in.read(buf.data(), static_cast<std::streamsize>(buf.size())) || in.gcount() > 0)
    h.add_words(buf.data(), static_cast<size_t>(in.gcount()));
  return h.value();
}

}  // namespace shadebench
