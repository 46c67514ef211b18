#pragma once
// Typed, validated reads of scene-file fields; every failure names the file, the field and the value.
#include <string>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "harness/core/input_error.h"
#include "scenes/scene.h"
#include "scenes/scene_spec.h"

namespace shadebench::json_fields {

// Throws InputError if any number anywhere in `j` is NaN or infinite (JSON has no such literals, but
// an overflowing one such as 1e999 parses to infinity).
void require_finite(const nlohmann::json& j, const std::string& source, const std::string& path = "");
// Throws InputError for fields of `j` not in `allowed` (catches typos such as "shinyness").
void require_known_fields(const nlohmann::json& j, const std::string& source, const std::string& where,
                          std::initializer_list<const char*> allowed);

// Re-throws `e` with its field said under `prefix` ("lights." + "count"), unless it already is.
[[noreturn]] void rethrow_under(const InputError& e, const std::string& prefix);

double number(const nlohmann::json& j, const char* field, const std::string& source, double lo, double hi);
// A whole number in [lo, hi] (1.5 is refused, never truncated; 2.0 and 1e3 are whole).
uint64_t count(const nlohmann::json& j, const char* field, const std::string& source, uint64_t lo, uint64_t hi);
glm::vec3 vec3(const nlohmann::json& j, const char* field, const std::string& source, float lo, float hi);
glm::dvec3 dvec3(const nlohmann::json& j, const char* field, const std::string& source, double lo, double hi);
std::string string(const nlohmann::json& j, const char* field, const std::string& source);

Material material(const nlohmann::json& j, const std::string& source, const std::string& where, const Material& defaults);
Camera camera(const nlohmann::json& j, const std::string& source);
// What is wrong with a camera, as "FIELD': reason" under camera. ("" when nothing is): shared by the
// loader and build_scene's check of a placed or framed camera.
std::string camera_problem(const Camera& c);
// What is wrong with a light's values as a shader sees them, in float, as "FIELD': reason" ("" when
// nothing is): every attenuation constant 0 or a normal float up to 1e30 and not all 0, a range whose
// 1 / R^2 is a finite float, colours up to 1e8. The one rule for every path that makes a light: an
// entry of lights.list, the seeded rig's values, each seeded light a layout makes.
std::string light_problem(const Light& l);
// A point light's attenuation k0, k1, k2 (list entries and the seeded rig alike): each 0 or in [1.2e-38,
// 1e30] (checked in double, before float could round a tiny constant to 0), not all 0.
glm::vec3 attenuation(const nlohmann::json& j, const char* field, const std::string& source);
// A light's colour (ambient, diffuse, specular), list entries and the seeded rig alike: each in [0, 1e8].
glm::vec3 light_colour(const nlohmann::json& j, const char* field, const std::string& source);
// One entry of `lights.list`; `where` is its field path ("lights.list[3]").
Light light(const nlohmann::json& j, const std::string& source, const std::string& where);
Placement placement(const nlohmann::json& j, const std::string& source);

}  // namespace shadebench::json_fields
