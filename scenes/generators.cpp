#include "scenes/generators.h"

#include <limits>

#include "harness/core/input_error.h"

namespace shadebench {
namespace {
const std::vector<Generator>& registry() {
  static const std::vector<Generator> generators = {
      make_spheres_generator(),
      make_mesh_generator(),
  };
  return generators;
}
}  // namespace

const Generator* find_generator(const std::string& name) {
  for (const auto& g : registry())
    if (g.name == name) return &g;
  return nullptr;
}

std::vector<std::string> generator_names() {
  std::vector<std::string> names;
  for (const auto& g : registry()) names.push_back(g.name);
  return names;
}

size_t Scene::triangle_count() const {
  size_t n = 0;
  for (const auto& o : objects) n += o.mesh.triangle_count();
  return n;
}

size_t Scene::vertex_count() const {
  size_t n = 0;
  for (const auto& o : objects) n += o.mesh.positions.size();
  return n;
}

Bounds scene_bounds(const Scene& scene) {
  Bounds b;
  b.lo = glm::vec3(std::numeric_limits<float>::max());
  b.hi = -b.lo;
  for (const auto& o : scene.objects)
    for (const auto& p : o.mesh.positions) {
      b.lo = glm::min(b.lo, p);
      b.hi = glm::max(b.hi, p);
    }
  return b;
}

Scene build_scene(const SceneSpec& spec, size_t triangles) {
  const Generator* gen = find_generator(spec.generator);
  if (!gen) throw InputError(spec.source + ": field 'generator': unknown generator '" + spec.generator + "'");
  Scene scene;
  scene.name = spec.name;
  scene.generator = spec.generator;
  gen->build(spec, triangles, scene);
  if (spec.camera) scene.camera = *spec.camera;
  scene.global_ambient = spec.global_ambient;
  for (const auto& o : scene.objects)  // paths were resolved and checked when the scene file was read
    if (!o.material.albedo_path.empty() && !scene.albedo) scene.albedo = load_albedo_texture(o.material.albedo_path);
  return scene;
}

}  // namespace shadebench
