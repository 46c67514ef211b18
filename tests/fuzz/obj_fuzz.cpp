// OBJ meshes: any bytes are a mesh (with valid indices and finite unit normals) or one InputError; a
// mesh's lightmap charts (built for every mesh loaded) give every vertex a chart that exists and a
// finite chart coordinate inside that chart's box.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

#include "harness/core/input_error.h"
#include "scenes/mesh_charts.h"
#include "scenes/obj_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const shadebench::Mesh mesh = shadebench::parse_obj(in, "fuzz.obj");
    for (uint32_t i : mesh.indices)
      if (i >= mesh.positions.size()) std::abort();  // an index past the vertices would be read by GL and Embree
    for (const auto& n : mesh.normals)
      if (!(std::abs(n.x * n.x + n.y * n.y + n.z * n.z - 1.0f) < 1e-3f)) std::abort();
    shadebench::Mesh charted = mesh;
    std::vector<shadebench::SceneObject::ChartBox> charts;
    shadebench::build_mesh_charts(charted, charts);
    if (charted.indices.size() != mesh.indices.size() || charted.chart_uvs.size() != charted.positions.size()) std::abort();
    for (uint32_t i : charted.indices)
      if (i >= charted.positions.size()) std::abort();
    for (size_t v = 0; v < charted.positions.size(); ++v) {
      if (charted.chart_ids[v] >= charts.size()) std::abort();
      const auto& box = charts[charted.chart_ids[v]];
      const auto uv = charted.chart_uvs[v];
      if (!std::isfinite(uv.x) || !std::isfinite(uv.y) || uv.x < box.min.x || uv.x > box.max.x || uv.y < box.min.y || uv.y > box.max.y)
        std::abort();
    }
  } catch (const shadebench::InputError&) {}
  return 0;
}
