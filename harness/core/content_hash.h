#pragma once
// The one content hash (64-bit FNV-1a): the reference and bake cache keys, the caches' payload
// checksums and meta.json's binary hash all go through it, so that a key is never spelled twice.
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

namespace shadebench {

class ContentHash {
 public:
  // A value's bytes (trivially copyable values only: a pointer's bytes are no content).
  template <class T>
  ContentHash& add(const T& v) {
    static_assert(std::is_trivially_copyable_v<T> && !std::is_pointer_v<T>, "hash a value's content, not its address");
    return add_bytes(&v, sizeof v);
  }
  ContentHash& add(const std::string& s);  // its length, then its bytes
  // An array's contents, a 64-bit word at a time (the tail byte by byte): a mesh's arrays are hashed on
  // every cache lookup, at 8 times fewer steps than byte by byte.
  template <class T>
  ContentHash& add_array(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>, "hash a value's content");
    add(v.size());
    return add_words(v.data(), v.size() * sizeof(T));
  }
  ContentHash& add_bytes(const void* data, size_t n);
  ContentHash& add_words(const void* data, size_t n);
  uint64_t value() const { return h_; }

 private:
  uint64_t h_ = 0xcbf29ce484222325ull;
};

// The file's bytes through ContentHash::add_words; 0 when it cannot be read.
uint64_t hash_file(const std::string& path);

}  // namespace shadebench
