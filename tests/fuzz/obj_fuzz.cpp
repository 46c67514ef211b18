// OBJ meshes: any bytes are a mesh (with valid indices and finite unit normals) or one InputError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "harness/core/input_error.h"
#include "scenes/obj_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const shadebench::Mesh mesh = shadebench::parse_obj(in, "fuzz.obj");
    for (uint32_t i : mesh.indices)
      if (i >= mesh.positions.size()) std::abort();  // an index past the vertices would be read by GL and Embree
    for (const auto& n : mesh.normals)
      if (!(std::abs(n.x * n.x + n.y * n.y + n.z * n.z - 1.0f) < 1e-3f)) std::abort();
  } catch (const shadebench::InputError&) {
  }
  return 0;
}
