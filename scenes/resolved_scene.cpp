#include "scenes/resolved_scene.h"

#include <cstdio>
#include <limits>

#include "harness/core/content_hash.h"
#include "harness/core/input_error.h"
#include "harness/core/input_file.h"
#include "scenes/generators.h"

namespace shadebench {
using nlohmann::json;

namespace {
json vec(const glm::vec3& v) { return json::array({v.x, v.y, v.z}); }
json vec(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

json material_json(const Material& m) {
  json j = {{"ambient", vec(m.ambient)}, {"diffuse", vec(m.diffuse)}, {"specular", vec(m.specular)}, {"shininess", m.shininess}};
  if (!m.albedo_path.empty()) j["albedo_texture"] = m.albedo_path;
  return j;
}

json light_json(const Light& l) {
  json j;
  if (l.type == Light::Type::Point) {
    glm::vec3 k = l.attenuation;  // a seeded constant scaled below float's normals is 0 on the GPU: say so
    for (int i = 0; i < 3; ++i)
      if (k[i] < std::numeric_limits<float>::min()) k[i] = 0.0f;
    j = {{"type", "point"}, {"position", vec(l.position)}, {"attenuation", vec(k)}};
    if (l.range > 0.0) j["range"] = l.range;
  } else {
    j = {{"type", "directional"}, {"direction", vec(l.position)}};
  }
  j["ambient"] = vec(l.ambient);
  j["diffuse"] = vec(l.diffuse);
  j["specular"] = vec(l.specular);
  return j;
}
}  // namespace

std::string resolved_scene_file_name(const std::string& scene_name, size_t triangles, size_t lights) {
  return scene_name + "-t" + std::to_string(triangles) + "-l" + std::to_string(lights) + ".json";
}

std::string file_content_hash(const std::string& path, uintmax_t max_bytes) {
  const std::string bytes = read_regular_file(path, max_bytes, "file");
  char hex[32];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(ContentHash().add_bytes(bytes.data(), bytes.size()).value()));
  return std::string("fnv1a64:") + hex;
}

json resolved_scene_json(const SceneSpec& spec, const Scene& scene, size_t requested_triangles, const std::vector<Light>& lights) {
  json j;
  j["name"] = spec.name;
  j["generator"] = spec.generator;
  // A mesh at its own count says none (its file sets it); otherwise the exact count where the generator
  // maps it onto itself, else the request that built this mesh.
  const Generator* gen = find_generator(spec.generator);
  const size_t exact = scene.triangle_count();
  const bool own_count = gen && gen->own_triangle_count && requested_triangles == 0;
  if (!own_count && gen && gen->exact_triangles(spec, exact) == exact)
    j["triangles"] = exact;
  else if (!own_count && requested_triangles > 0)
    j["triangles"] = requested_triangles;
  json params = spec.generator_params;
  if (spec.generator == "mesh" && params.contains("file") && !params.contains("file_hash"))
    params["file_hash"] = file_content_hash(params["file"].get<std::string>(), kMaxObjFileBytes);
  j["params"] = params;
  j["materials"] = json::object();
  for (const auto& o : scene.objects) j["materials"][o.name] = material_json(o.material);
  j["global_ambient"] = vec(scene.global_ambient);
  if (scene.shadows) j["shadows"] = true;
  const Camera& c = scene.camera;
  j["camera"] = {{"position", vec(c.position)}, {"target", vec(c.target)}, {"up", vec(c.up)},
                 {"fov_y", c.fov_y_degrees},    {"near", c.near_plane},    {"far", c.far_plane}};
  if (!spec.placement.identity()) j["placement"] = {{"offset", vec(spec.placement.offset)}, {"scale", spec.placement.scale}};
  j["lights"] = {{"list", json::array()}};
  for (const Light& l : lights) j["lights"]["list"].push_back(light_json(l));
  return j;
}

}  // namespace shadebench
