#pragma once
// A parsed, validated scene file: which generator, its parameters and the lighting set-up. The sweep
// turns a spec plus a triangle count into a Scene (build_scene) and lays out each case's lights
// (layout_lights).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scenes/scene.h"

namespace shadebench {

struct LightRig {  // what the seeded layout places, before scaling by 1/N
  unsigned seed = 1;
  glm::vec3 attenuation{1.0f, 0.05f, 0.01f};
  glm::vec3 ambient{0.05f};
  glm::vec3 diffuse{1.6f};
  glm::vec3 specular{1.6f};
};

// Where the generator's scene is put: world = offset + scale * p for its geometry and its own camera
// (near and far scale too); an explicit camera and explicit lights are taken as given.
struct Placement {
  glm::dvec3 offset{0.0};
  double scale = 1.0;
  bool identity() const { return offset == glm::dvec3(0.0) && scale == 1.0; }
};

struct SceneSpec {
  std::string name;       // built-in name or the file's stem
  std::string source;     // where it came from (file path or "built-in NAME"), for error messages
  std::string generator;  // one of generator_names() (scenes/generators.cpp)
  // The file's own `triangles` and `lights.count`: the sweep's defaults for this scene where the
  // command line gives none (absent: the preset's lists, or a mesh's own count).
  std::optional<size_t> triangles;
  std::optional<size_t> lights;
  LightRig light_rig;
  // `lights.list`: explicit lights, used as given (no 1/N, no size scaling); absent: the seeded layout.
  std::optional<std::vector<Light>> light_list;
  Placement placement;
  glm::vec3 global_ambient{0.05f};
  bool shadows = false;                                        // `shadows`: lights cast shadows (the reference and the lightmap's bake)
  std::optional<Camera> camera;                                // overrides the generator's framing
  nlohmann::json generator_params = nlohmann::json::object();  // the generator's own fields
  // `materials`: per object name, fields that replace the generator's material (applied by build_scene).
  nlohmann::json material_overrides = nlohmann::json::object();
};

// Loads `name_or_path`: a built-in scene name, a scene file (.json) or an OBJ file (.obj).
// Throws InputError naming the file, field and value at fault.
SceneSpec load_scene_spec(const std::string& name_or_path);
SceneSpec parse_scene_spec(const std::string& json_text, const std::string& source, const std::string& base_dir);
std::vector<std::string> builtin_scene_names();

// Largest supported light count (the light buffer is sized for it).
constexpr int kMaxLights = 1024;
// d_min = this fraction of the scene's bounding radius (docs/design.md, Conventions).
constexpr double kMinLightDistanceFraction = 1e-5;
// What a scene file may say, and what a built scene (placed, framed) must stay within, so that its
// resolved scene file is read back: coordinates per component (beyond 1e12, double keeps under 1e-4
// of a unit), the camera's near and far planes.
constexpr double kMaxSceneCoordinate = 1e12, kMinNear = 1e-6, kMaxFar = 1e10;
constexpr uintmax_t kMaxSceneFileBytes = uintmax_t{16} << 20;
constexpr uintmax_t kMaxObjFileBytes = uintmax_t{1} << 30;

}  // namespace shadebench
