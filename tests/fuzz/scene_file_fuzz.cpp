// Scene files as a user writes them: any bytes are either a scene or one InputError, never a crash,
// a hang or another exception.
#include <cstddef>
#include <cstdint>
#include <string>

#include "harness/core/input_error.h"
#include "scenes/scene_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    shadebench::parse_scene_spec(text, "fuzz.json", "/nonexistent-fuzz-folder");
  } catch (const shadebench::InputError&) {}
  return 0;
}
