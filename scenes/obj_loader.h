#pragma once
// A small Wavefront OBJ reader: v, vt, vn and f (polygons fan-triangulated, negative indices allowed).
// Vertices that share position, uv and normal indices are merged; missing normals are computed.
#include <istream>
#include <string>

#include "scenes/scene.h"

namespace shadebench {
constexpr double kMinMeshExtent = 1e-4, kMaxMeshExtent = 1e6;  // bounding-box diagonal, scene units
constexpr size_t kMaxObjTriangles = 50'000'000;

// Throws InputError with the file and line of a malformed statement, or the rule a degenerate mesh
// breaks (no faces, no extent, no face of non-zero area).
Mesh load_obj(const std::string& path);  // a regular file of at most kMaxObjFileBytes
Mesh parse_obj(std::istream& in, const std::string& path);
// Area-weighted smooth vertex normals over the triangles sharing each vertex position.
void compute_smooth_normals(Mesh& mesh);
// Splits every triangle into 4 at its edge midpoints (normals averaged, renormalised) `levels` times.
Mesh subdivide(const Mesh& mesh, int levels);
}  // namespace shadebench
