#pragma once
// A scene configuration written out as the scene file that reproduces it: generator and parameters,
// triangle count, every light as an explicit list, every object's material, the camera and G. Another
// renderer can read it without reading the generator's code for anything but the geometry.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenes/scene.h"
#include "scenes/scene_spec.h"

namespace shadebench {

// `requested_triangles` is what the generator was asked for (0: its own count).
nlohmann::json resolved_scene_json(const SceneSpec& spec, const Scene& scene, size_t requested_triangles, const std::vector<Light>& lights);
// The file name a run folder gives it: NAME-tTRIANGLES-lLIGHTS.json.
std::string resolved_scene_file_name(const std::string& scene_name, size_t triangles, size_t lights);

// FNV-1a 64 of a file's bytes as "fnv1a64:" + 16 hex digits (an OBJ's content hash). Throws InputError.
std::string file_content_hash(const std::string& path, uintmax_t max_bytes);

}  // namespace shadebench
