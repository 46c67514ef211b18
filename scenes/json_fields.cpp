#include "scenes/json_fields.h"

#include <cmath>
#include <sstream>

#include "harness/core/input_error.h"

namespace shadebench::json_fields {
namespace {
std::string show(const nlohmann::json& v) { return v.dump(); }

[[noreturn]] void fail(const std::string& source, const std::string& field, const std::string& what) {
  throw InputError(source + ": field '" + field + "': " + what);
}
}  // namespace

void require_finite(const nlohmann::json& j, const std::string& source, const std::string& path) {
  if (j.is_number_float() && !std::isfinite(j.get<double>()))
    fail(source, path.empty() ? "(root)" : path, "value is not finite (" + show(j) + ")");
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it)
      require_finite(it.value(), source, path.empty() ? it.key() : path + "." + it.key());
  if (j.is_array())
    for (size_t i = 0; i < j.size(); ++i) require_finite(j[i], source, path + "[" + std::to_string(i) + "]");
}

void require_known_fields(const nlohmann::json& j, const std::string& source, const std::string& where,
                          std::initializer_list<const char*> allowed) {
  if (!j.is_object()) fail(source, where, "expected an object, got " + show(j));
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool known = false;
    for (const char* a : allowed) known = known || it.key() == a;
    if (!known) {
      std::ostringstream list;
      for (const char* a : allowed) list << " " << a;
      fail(source, where.empty() ? it.key() : where + "." + it.key(), "unknown field (known:" + list.str() + ")");
    }
  }
}

double number(const nlohmann::json& j, const char* field, const std::string& source, double lo, double hi) {
  const auto& v = j.at(field);
  if (!v.is_number()) fail(source, field, "expected a number, got " + show(v));
  double x = v.get<double>();
  if (!std::isfinite(x)) fail(source, field, "value is not finite (" + show(v) + ")");
  if (x < lo || x > hi) {
    std::ostringstream msg;
    msg << "value " << show(v) << " is out of range [" << lo << ", " << hi << "]";
    fail(source, field, msg.str());
  }
  return x;
}

glm::vec3 vec3(const nlohmann::json& j, const char* field, const std::string& source, float lo, float hi) {
  const auto& v = j.at(field);
  if (v.is_number()) {  // a single number means a grey colour / uniform vector
    float x = static_cast<float>(number(j, field, source, lo, hi));
    return glm::vec3(x);
  }
  if (!v.is_array() || v.size() != 3) fail(source, field, "expected 3 numbers, got " + show(v));
  glm::vec3 out;
  for (int i = 0; i < 3; ++i) {
    if (!v[i].is_number()) fail(source, field, "expected 3 numbers, got " + show(v));
    double x = v[i].get<double>();
    if (!std::isfinite(x)) fail(source, field, "value is not finite (" + show(v) + ")");
    if (x < lo || x > hi) {
      std::ostringstream msg;
      msg << "component " << i << " = " << show(v[i]) << " is out of range [" << lo << ", " << hi << "]";
      fail(source, field, msg.str());
    }
    out[i] = static_cast<float>(x);
  }
  return out;
}

std::string string(const nlohmann::json& j, const char* field, const std::string& source) {
  const auto& v = j.at(field);
  if (!v.is_string()) fail(source, field, "expected a string, got " + show(v));
  return v.get<std::string>();
}

Material material(const nlohmann::json& j, const std::string& source, const std::string& where,
                  const Material& defaults) {
  require_known_fields(j, source, where, {"ambient", "diffuse", "specular", "shininess", "albedo_texture"});
  Material m = defaults;
  try {
    if (j.contains("ambient")) m.ambient = vec3(j, "ambient", source, 0.0f, 1e3f);
    if (j.contains("diffuse")) m.diffuse = vec3(j, "diffuse", source, 0.0f, 1e3f);
    if (j.contains("specular")) m.specular = vec3(j, "specular", source, 0.0f, 1e3f);
    // Fixed-function OpenGL accepts shininess in [0, 128] (docs/shading-models.md, section 2).
    if (j.contains("shininess")) m.shininess = static_cast<float>(number(j, "shininess", source, 0.0, 128.0));
    if (j.contains("albedo_texture")) m.albedo_path = string(j, "albedo_texture", source);
  } catch (const InputError& e) {
    // Re-say the field with its full path (material fields are nested).
    std::string msg = e.what();
    auto at = msg.find("field '");
    if (at != std::string::npos) msg.insert(at + 7, where + ".");
    throw InputError(msg);
  }
  return m;
}

Camera camera(const nlohmann::json& j, const std::string& source) {
  require_known_fields(j, source, "camera", {"position", "target", "up", "fov_y", "near", "far"});
  Camera c;
  try {
    c.position = vec3(j, "position", source, -1e6f, 1e6f);
    c.target = vec3(j, "target", source, -1e6f, 1e6f);
    if (j.contains("up")) c.up = vec3(j, "up", source, -1.0f, 1.0f);
    if (j.contains("fov_y")) c.fov_y_degrees = static_cast<float>(number(j, "fov_y", source, 1.0, 170.0));
    if (j.contains("near")) c.near_plane = static_cast<float>(number(j, "near", source, 1e-6, 1e6));
    if (j.contains("far")) c.far_plane = static_cast<float>(number(j, "far", source, 1e-5, 1e7));
  } catch (const nlohmann::json::out_of_range&) {
    throw InputError(source + ": field 'camera': needs 'position' and 'target'");
  }
  if (glm::length(c.target - c.position) <= 0.0f)
    throw InputError(source + ": field 'camera.target': equals camera.position");
  if (c.far_plane <= c.near_plane) throw InputError(source + ": field 'camera.far': must exceed camera.near");
  if (glm::length(glm::cross(c.target - c.position, c.up)) <= 1e-6f)
    throw InputError(source + ": field 'camera.up': parallel to the view direction");
  return c;
}

}  // namespace shadebench::json_fields
