// The `mesh` generator: any OBJ file, framed by the camera on its bounding sphere. `triangles` picks the
// midpoint-subdivision level nearest the target in log scale (never below the file's own mesh).
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "harness/core/input_error.h"
#include "harness/core/input_file.h"
#include "scenes/generators.h"
#include "scenes/json_fields.h"
#include "scenes/obj_loader.h"
#include "scenes/resolved_scene.h"
#include "scenes/scene_spec.h"

namespace shadebench {
namespace {
namespace fs = std::filesystem;

Material default_material() {
  Material m;
  m.ambient = glm::vec3(0.75f, 0.75f, 0.8f);
  m.diffuse = glm::vec3(0.75f, 0.75f, 0.8f);
  m.specular = glm::vec3(0.5f);
  m.shininess = 32.0f;
  return m;
}

void validate(SceneSpec& spec, const std::string& base_dir) {
  auto& p = spec.generator_params;
  json_fields::require_known_fields(p, spec.source, "params", {"file", "file_hash", "material", "view_distance"});
  if (!p.contains("file")) throw InputError(spec.source + ": field 'params.file': missing (the OBJ file to load)");
  if (!p.at("file").is_string()) throw InputError(spec.source + ": field 'params.file': expected a string, got " + p.at("file").dump());
  fs::path file = p.at("file").get<std::string>();
  if (file.is_relative()) file = fs::path(base_dir) / file;
  try {
    if (!input_exists(file.string(), "OBJ file")) throw InputError("no such file '" + file.string() + "'");
    require_regular_file(file.string(), kMaxObjFileBytes, "OBJ file");
  } catch (const InputError& e) {
    throw InputError(spec.source + ": field 'params.file': " + e.what());
  }
  p["file"] = file.string();
  if (p.contains("file_hash")) {  // a resolved scene names its mesh by content: a changed file is refused
    const std::string want = json_fields::string(p, "file_hash", spec.source), have = file_content_hash(file.string(), kMaxObjFileBytes);
    if (want != have)
      throw InputError(spec.source + ": field 'params.file_hash': '" + want + "', but '" + file.string() + "' hashes to '" + have + "'");
  }
  if (p.contains("material")) json_fields::material(p.at("material"), spec.source, "params.material", default_material());
  if (p.contains("view_distance")) json_fields::number(p, "view_distance", spec.source, 0.5, 100.0);
}

int subdivision_level(size_t base, size_t target) {
  if (target <= base) return 0;
  return static_cast<int>(std::lround(std::log(static_cast<double>(target) / base) / std::log(4.0)));
}

size_t estimate_bytes(const SceneSpec& spec, size_t triangles) {
  // The file's size bounds its triangle count from above (a face line is at least 6 bytes).
  std::error_code ec;  // validate() found a regular file; one that went since counts as empty here
  const uintmax_t bytes = fs::file_size(spec.generator_params.at("file").get<std::string>(), ec);
  size_t base = static_cast<size_t>((ec ? 0 : bytes) / 6 + 1);
  size_t t = std::max(base, triangles) * 2;  // subdivision rounds to the nearest level: at most 2x
  return t * (20 + 12 + 2 * (3 * 44 + 34)) + (1u << 20);
}

void build(const SceneSpec& spec, size_t triangles, Scene& scene) {
  const auto& p = spec.generator_params;
  Mesh base = load_obj(p.at("file").get<std::string>());
  SceneObject obj;
  obj.name = fs::path(p.at("file").get<std::string>()).stem().string();
  obj.mesh = subdivide(base, subdivision_level(base.triangle_count(), triangles));
  obj.material = p.contains("material") ? json_fields::material(p.at("material"), spec.source, "params.material", default_material())
                                        : default_material();
  obj.surface = NoAnalyticSurface{};
  obj.chart = ChartKind::None;
  scene.objects.push_back(std::move(obj));

  // Frame the bounding sphere: at distance d = k * r / sin(fov/2) it spans k^-1 of the view height.
  Bounds b = scene_bounds(scene);
  double r = b.radius();
  double fov = 45.0;
  double k = p.contains("view_distance") ? p.at("view_distance").get<double>() : 1.0;
  double d = k * r / std::sin(glm::radians(fov) / 2.0);
  glm::dvec3 dir = glm::normalize(glm::dvec3(0.0, 0.25, 1.0));
  scene.camera.position = b.center() + dir * d;
  scene.camera.target = b.center();
  scene.camera.up = glm::dvec3(0.0, 1.0, 0.0);
  scene.camera.fov_y_degrees = static_cast<float>(fov);
  scene.camera.near_plane = std::max({kMinNear, 1e-4 * r, d - 1.5 * r});
  scene.camera.far_plane = d + 1.5 * r;
  scene.cull_back_faces = true;
}

size_t exact_triangles(const SceneSpec& spec, size_t requested) {
  size_t base = load_obj(spec.generator_params.at("file").get<std::string>()).triangle_count();
  return base << (2 * subdivision_level(base, requested));
}
}  // namespace

Generator make_mesh_generator() { return Generator{"mesh", validate, estimate_bytes, build, exact_triangles, true}; }

}  // namespace shadebench
