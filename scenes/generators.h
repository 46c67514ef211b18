#pragma once
// Scene generators: each turns a SceneSpec and a triangle budget into objects and a camera.
// Adding a generator is one .cpp file with a make_*_generator() function, declared and listed in generators.cpp.
#include <string>
#include <vector>

#include "scenes/scene.h"
#include "scenes/scene_spec.h"

namespace shadebench {

struct Generator {
  std::string name;
  // Checks (and normalises, e.g. resolves relative paths in) the generator's params; throws InputError.
  void (*validate)(SceneSpec& spec, const std::string& base_dir);
  // Bytes of CPU and GPU memory a build with `triangles` needs (checked before anything is allocated).
  size_t (*estimate_bytes)(const SceneSpec& spec, size_t triangles);
  // Fills scene.objects and scene.camera (lights, G and a camera override are applied by build_scene).
  void (*build)(const SceneSpec& spec, size_t triangles, Scene& scene);
  // The exact triangle count that build() gives for a request (0: the generator's own, e.g. a file's).
  size_t (*exact_triangles)(const SceneSpec& spec, size_t requested);
  // True when the scene's own geometry sets the count (a mesh file): the sweep's triangle list then
  // applies only when given explicitly.
  bool own_triangle_count;
  // The generator's own seeded light layout (null: layout_lights, the shell over the scene, 1/N).
  std::vector<Light> (*layout_lights)(const LightRig& rig, int count, const Scene& scene) = nullptr;
};

const Generator* find_generator(const std::string& name);
std::vector<std::string> generator_names();

// A plain material: Ma = Md = `colour`, Ms = `specular` grey, shininess `s` (no albedo).
Material plain_material(glm::vec3 colour, float specular, float shininess);
// params.NAME of a generator's scene file read over `fallback` when present (throws InputError naming it).
Material param_material(const SceneSpec& spec, const char* name, const Material& fallback);

// A scene's geometry, materials and camera at `triangles` (0: the generator's own count).
Scene build_scene(const SceneSpec& spec, size_t triangles);

// Light i's own seeded stream (splitmix64), so that a light stays put when the count changes, and its
// next uniform number in [0, 1) (independent of the C++ library's distributions).
uint64_t light_stream(unsigned seed, int index);
double uniform01(uint64_t& state);
// Seeded, deterministic light layout (light i is the same whatever the count), colours scaled by 1/N.
std::vector<Light> layout_lights(const LightRig& rig, int count, const Scene& scene);
// A case's lights: the scene file's explicit list when it has one (count is then its length), else the
// seeded layout of `count` lights.
std::vector<Light> scene_lights(const SceneSpec& spec, int count, const Scene& scene);

// The scene's world-space bounding box (origins included), in double.
struct Bounds {
  glm::dvec3 lo{0.0}, hi{0.0};
  glm::dvec3 center() const { return 0.5 * (lo + hi); }
  double radius() const { return 0.5 * glm::length(hi - lo); }
};
Bounds scene_bounds(const Scene& scene);

}  // namespace shadebench
