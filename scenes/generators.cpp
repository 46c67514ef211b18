#include "scenes/generators.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "harness/core/input_error.h"
#include "scenes/json_fields.h"
#include "scenes/mesh_charts.h"

namespace shadebench {

// Each in its own file (scenes/NAME.cpp).
Generator make_spheres_generator();
Generator make_field_generator();
Generator make_room_generator();
Generator make_mesh_generator();

namespace {
const std::vector<Generator>& registry() {
  static const std::vector<Generator> generators = {
      make_spheres_generator(),
      make_field_generator(),
      make_room_generator(),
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

int Scene::albedo_layer(const Material& m) const {
  if (m.albedo_path.empty()) return -1;
  for (size_t i = 0; i < albedo.size(); ++i)
    if (albedo[i]->path == m.albedo_path) return static_cast<int>(i);
  return -1;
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
  b.lo = glm::dvec3(std::numeric_limits<double>::max());
  b.hi = -b.lo;
  for (const auto& o : scene.objects)
    for (const auto& p : o.mesh.positions) {
      b.lo = glm::min(b.lo, o.origin + glm::dvec3(p));
      b.hi = glm::max(b.hi, o.origin + glm::dvec3(p));
    }
  return b;
}

namespace {
// Moves and scales what the generator built (docs/scenes.md, placement).
void place(const Placement& pl, bool own_camera, Scene& scene) {
  const float s = static_cast<float>(pl.scale);
  for (auto& o : scene.objects) {
    o.origin = pl.offset + pl.scale * o.origin;
    if (pl.scale != 1.0)
      for (auto& p : o.mesh.positions) p *= s;
    if (auto* sphere = std::get_if<AnalyticSphere>(&o.surface)) {
      sphere->center = pl.offset + pl.scale * sphere->center;
      sphere->radius *= pl.scale;
    } else if (auto* rect = std::get_if<AnalyticRectangle>(&o.surface)) {
      rect->center = pl.offset + pl.scale * rect->center;
      rect->half_u *= pl.scale;
      rect->half_v *= pl.scale;
    }
  }
  if (own_camera) {
    Camera& c = scene.camera;
    c.position = pl.offset + pl.scale * c.position;
    c.target = pl.offset + pl.scale * c.target;
    c.near_plane *= pl.scale;
    c.far_plane *= pl.scale;
  }
}
}  // namespace

std::vector<Light> scene_lights(const SceneSpec& spec, int count, const Scene& scene) {
  if (spec.light_list) return *spec.light_list;
  const Generator* gen = find_generator(spec.generator);
  std::vector<Light> lights =
      gen && gen->layout_lights ? gen->layout_lights(spec.light_rig, count, scene) : layout_lights(spec.light_rig, count, scene);
  for (size_t i = 0; i < lights.size(); ++i)  // as the layout scaled them to the scene: the one rule again
    if (const std::string why = json_fields::light_problem(lights[i]); !why.empty())
      throw InputError(spec.source + ": field 'lights." + why + " (seeded light " + std::to_string(i) + " of " + std::to_string(count) +
                       ", as scaled to the scene's size)");
  return lights;
}

Material plain_material(glm::vec3 colour, float specular, float shininess) {
  Material m;
  m.ambient = m.diffuse = colour;
  m.specular = glm::vec3(specular);
  m.shininess = shininess;
  return m;
}

Material param_material(const SceneSpec& spec, const char* name, const Material& fallback) {
  const auto& p = spec.generator_params;
  if (!p.contains(name)) return fallback;
  return json_fields::material(p.at(name), spec.source, std::string("params.") + name, fallback);
}

Scene build_scene(const SceneSpec& spec, size_t triangles) {
  const Generator* gen = find_generator(spec.generator);
  if (!gen) throw InputError(spec.source + ": field 'generator': unknown generator '" + spec.generator + "'");
  Scene scene;
  scene.name = spec.name;
  scene.generator = spec.generator;
  gen->build(spec, triangles, scene);
  if (!spec.placement.identity()) place(spec.placement, !spec.camera, scene);
  if (spec.camera) scene.camera = *spec.camera;
  for (SceneObject& o : scene.objects)  // a mesh without charts gets its own (after placement: world units)
    if (o.chart == ChartKind::None && o.mesh.chart_uvs.empty() && o.mesh.triangle_count() > 0) build_mesh_charts(o.mesh, o.mesh_charts);
  for (auto it = spec.material_overrides.begin(); it != spec.material_overrides.end(); ++it) {
    auto o = std::find_if(scene.objects.begin(), scene.objects.end(), [&](const SceneObject& x) { return x.name == it.key(); });
    if (o == scene.objects.end()) {
      std::string names;
      for (const auto& x : scene.objects) names += " " + x.name;
      throw InputError(spec.source + ": field 'materials." + it.key() + "': the scene has no object of that name (objects:" + names + ")");
    }
    o->material = json_fields::material(it.value(), spec.source, "materials." + it.key(), o->material);
  }
  scene.min_light_distance = kMinLightDistanceFraction * std::max(scene_bounds(scene).radius(), 1e-30);
  // The built scene stays within what a scene file may say, so that its resolved file reads back.
  if (const std::string why = json_fields::camera_problem(scene.camera); !why.empty())
    throw InputError(spec.source + ": field '" + (spec.placement.identity() ? "params" : "placement") +
                     "': the generator's camera, placed, breaks camera." + why.substr(0, why.find('\'')) + "'s rule (" +
                     why.substr(why.find(':') + 2) + ")");
  scene.global_ambient = spec.global_ambient;
  scene.shadows = spec.shadows;
  for (const auto& o : scene.objects)  // paths were resolved and checked when the scene file was read
    if (!o.material.albedo_path.empty() && scene.albedo_layer(o.material) < 0) {
      scene.albedo.push_back(load_albedo_texture(o.material.albedo_path));
      const AlbedoTexture &a = *scene.albedo.back(), &first = *scene.albedo.front();
      if (a.width != first.width || a.height != first.height)
        throw InputError(spec.source + ": object '" + o.name + "': albedo texture '" + a.path + "' is " + std::to_string(a.width) + "x" +
                         std::to_string(a.height) + ", but '" + first.path + "' is " + std::to_string(first.width) + "x" +
                         std::to_string(first.height) + " (a scene's albedo textures share one size)");
    }
  return scene;
}

}  // namespace shadebench
