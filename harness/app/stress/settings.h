#pragma once
// The stress suite's settings (docs/robustness.md, Numerical stability): each pushes one parameter of
// an ordinary scene to its edge while the rest stay ordinary. Every setting is a scene file (and, for
// the mesh settings, an OBJ file) that `shadebench run --scene` accepts, so that any case reproduces.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace shadebench {

struct StressSetting {
  std::string name;       // a plain name: the scene's name and its file's stem
  std::string parameter;  // what it pushes (a row of the report's grid)
  std::string value;      // to what, as text
  nlohmann::json scene;   // the scene file; a mesh setting names its OBJ (obj_name) in params.file
  std::string obj_name;   // non-empty: the OBJ file this setting writes beside its scene (`obj_text`)
  std::string obj_text;
  bool camera_relative = true;  // false: the --no-camera-relative twin of a far-away setting (not gated)
};

// Every setting, in the report's order; `triangles` is the spheres' budget.
std::vector<StressSetting> stress_settings(size_t triangles);

}  // namespace shadebench
