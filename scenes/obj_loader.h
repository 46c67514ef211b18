#pragma once
// A small Wavefront OBJ reader: v, vt, vn and f (polygons fan-triangulated, negative indices allowed).
// Vertices that share position, uv and normal indices are merged; missing normals are computed.
#include <string>

#include "scenes/scene.h"

namespace shadebench {
// Throws InputError with the file and line of a malformed statement.
Mesh load_obj(const std::string& path);
// Area-weighted smooth vertex normals over the triangles sharing each vertex position.
void compute_smooth_normals(Mesh& mesh);
// Splits every triangle into 4 at its edge midpoints (normals averaged, renormalised) `levels` times.
Mesh subdivide(const Mesh& mesh, int levels);
}  // namespace shadebench
