#include "scenes/json_fields.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "harness/core/input_error.h"

namespace shadebench::json_fields {
namespace {
constexpr double kMaxCoordinate = kMaxSceneCoordinate;
// A nonzero constant below float's smallest normal would reach the GPU as a subnormal or 0.
constexpr float kMaxAttenuation = 1e30f, kMinAttenuation = std::numeric_limits<float>::min();
constexpr float kMaxLightColor = 1e8f;
std::string show(const nlohmann::json& v) { return v.dump(); }

[[noreturn]] void fail(const std::string& source, const std::string& field, const std::string& what) {
  throw InputError(source + ": field '" + field + "': " + what);
}
}  // namespace

void rethrow_under(const InputError& e, const std::string& prefix) {
  std::string msg = e.what();
  const auto at = msg.find("field '");
  if (at != std::string::npos && msg.compare(at + 7, prefix.size(), prefix) != 0) msg.insert(at + 7, prefix);
  throw InputError(msg);
}

void require_finite(const nlohmann::json& j, const std::string& source, const std::string& path) {
  if (j.is_number_float() && !std::isfinite(j.get<double>()))
    fail(source, path.empty() ? "(root)" : path, "value is not finite (" + show(j) + ")");
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) require_finite(it.value(), source, path.empty() ? it.key() : path + "." + it.key());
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

uint64_t count(const nlohmann::json& j, const char* field, const std::string& source, uint64_t lo, uint64_t hi) {
  const auto& v = j.at(field);
  if (v.is_number_unsigned()) {
    const uint64_t n = v.get<uint64_t>();
    if (n >= lo && n <= hi) return n;
  } else if (v.is_number()) {
    const double x = v.get<double>();
    if (x != std::floor(x) || !std::isfinite(x)) fail(source, field, "expected a whole number, got " + show(v));
    if (x >= static_cast<double>(lo) && x <= static_cast<double>(hi)) return static_cast<uint64_t>(x);
  } else {
    fail(source, field, "expected a whole number, got " + show(v));
  }
  fail(source, field, "value " + show(v) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

glm::vec3 vec3(const nlohmann::json& j, const char* field, const std::string& source, float lo, float hi) {
  return glm::vec3(dvec3(j, field, source, lo, hi));
}

glm::dvec3 dvec3(const nlohmann::json& j, const char* field, const std::string& source, double lo, double hi) {
  const auto& v = j.at(field);
  if (v.is_number()) {  // a single number means a grey colour / uniform vector
    return glm::dvec3(number(j, field, source, lo, hi));
  }
  if (!v.is_array() || v.size() != 3) fail(source, field, "expected 3 numbers, got " + show(v));
  glm::dvec3 out;
  for (int i = 0; i < 3; ++i) {
    if (!v[i].is_number()) fail(source, field, "expected 3 numbers, got " + show(v));
    double x = v[i].get<double>();
    if (!std::isfinite(x)) fail(source, field, "value is not finite (" + show(v) + ")");
    if (x < lo || x > hi) {
      std::ostringstream msg;
      msg << "component " << i << " = " << show(v[i]) << " is out of range [" << lo << ", " << hi << "]";
      fail(source, field, msg.str());
    }
    out[i] = x;
  }
  return out;
}

std::string string(const nlohmann::json& j, const char* field, const std::string& source) {
  const auto& v = j.at(field);
  if (!v.is_string()) fail(source, field, "expected a string, got " + show(v));
  return v.get<std::string>();
}

Material material(const nlohmann::json& j, const std::string& source, const std::string& where, const Material& defaults) {
  require_known_fields(j, source, where, {"ambient", "diffuse", "specular", "shininess", "albedo_texture"});
  Material m = defaults;
  try {
    if (j.contains("ambient")) m.ambient = vec3(j, "ambient", source, 0.0f, 1e3f);
    if (j.contains("diffuse")) m.diffuse = vec3(j, "diffuse", source, 0.0f, 1e3f);
    if (j.contains("specular")) m.specular = vec3(j, "specular", source, 0.0f, 1e3f);
    // Fixed-function OpenGL stopped at 128 (docs/shading-models.md, section 2); GLSL has no such limit,
    // and the stress suite goes to 1e4.
    if (j.contains("shininess")) m.shininess = static_cast<float>(number(j, "shininess", source, 0.0, 1e4));
    if (j.contains("albedo_texture")) m.albedo_path = string(j, "albedo_texture", source);
  } catch (const InputError& e) {
    rethrow_under(e, where + ".");
  }
  return m;
}

Camera camera(const nlohmann::json& j, const std::string& source) {
  require_known_fields(j, source, "camera", {"position", "target", "up", "fov_y", "near", "far"});
  Camera c;
  try {
    c.position = dvec3(j, "position", source, -kMaxCoordinate, kMaxCoordinate);
    c.target = dvec3(j, "target", source, -kMaxCoordinate, kMaxCoordinate);
    if (j.contains("up")) c.up = dvec3(j, "up", source, -1.0, 1.0);
    if (j.contains("fov_y")) c.fov_y_degrees = static_cast<float>(number(j, "fov_y", source, 1.0, 170.0));
    if (j.contains("near")) c.near_plane = number(j, "near", source, kMinNear, kMaxFar);
    if (j.contains("far")) c.far_plane = number(j, "far", source, 1e-5, kMaxFar);
  } catch (const nlohmann::json::out_of_range&) {
    throw InputError(source + ": field 'camera': needs 'position' and 'target'");
  } catch (const InputError& e) {
    rethrow_under(e, "camera.");
  }
  if (const std::string why = camera_problem(c); !why.empty()) throw InputError(source + ": field 'camera." + why);
  return c;
}

std::string camera_problem(const Camera& c) {
  const glm::dvec3 view = c.target - c.position;
  for (int i = 0; i < 3; ++i)
    if (!(std::abs(c.position[i]) <= kMaxSceneCoordinate && std::abs(c.target[i]) <= kMaxSceneCoordinate))
      return "position': beyond 1e12 of the origin (it or the target)";
  if (glm::length(view) <= 1e-14 * std::max(1.0, glm::length(c.position)))  // double keeps 2.2e-16 of |position|
    return "target': (nearly) equals camera.position";
  if (!(c.near_plane >= kMinNear && c.far_plane <= kMaxFar)) return "near': near and far must lie in [1e-6, 1e10]";
  if (c.far_plane <= c.near_plane) return "far': must exceed camera.near";
  if (glm::length(glm::cross(glm::normalize(view), c.up)) <= 1e-6) return "up': parallel to the view direction (or zero)";
  return "";
}

Light light(const nlohmann::json& j, const std::string& source, const std::string& where) {
  require_known_fields(j, source, where, {"type", "position", "direction", "attenuation", "range", "ambient", "diffuse", "specular"});
  Light l;
  try {
    const std::string type = j.contains("type") ? string(j, "type", source) : "point";
    if (type == "point") {
      if (!j.contains("position")) fail(source, "position", "missing (a point light needs one)");
      if (j.contains("direction")) fail(source, "direction", "a point light has a position, not a direction");
      l.type = Light::Type::Point;
      l.position = dvec3(j, "position", source, -kMaxCoordinate, kMaxCoordinate);
      if (j.contains("attenuation")) l.attenuation = attenuation(j, "attenuation", source);
      if (j.contains("range")) {
        l.range = number(j, "range", source, 0.0, kMaxCoordinate);
        if (!(l.range > 0.0)) fail(source, "range", "must be positive (leave it out for a light without a range)");
      }
    } else if (type == "directional") {
      if (!j.contains("direction")) fail(source, "direction", "missing (a directional light needs one, towards the light)");
      for (const char* f : {"position", "attenuation", "range"})
        if (j.contains(f)) fail(source, f, "a directional light has only a direction");
      l.type = Light::Type::Directional;
      const glm::dvec3 d = dvec3(j, "direction", source, -1e6, 1e6);
      if (glm::length(d) < 1e-6) fail(source, "direction", "has (nearly) zero length");
      l.position = glm::normalize(d);
    } else {
      fail(source, "type", "unknown light type " + show(j.at("type")) + " (known: point, directional)");
    }
    l.ambient = j.contains("ambient") ? light_colour(j, "ambient", source) : glm::vec3(0.0f);
    if (j.contains("diffuse")) l.diffuse = light_colour(j, "diffuse", source);
    if (j.contains("specular")) l.specular = light_colour(j, "specular", source);
  } catch (const InputError& e) {
    rethrow_under(e, where + ".");
  }
  if (const std::string why = light_problem(l); !why.empty()) throw InputError(source + ": field '" + where + "." + why);
  return l;
}

glm::vec3 attenuation(const nlohmann::json& j, const char* field, const std::string& source) {
  const glm::dvec3 k = dvec3(j, field, source, 0.0, kMaxAttenuation);
  if (k == glm::dvec3(0.0)) fail(source, field, "k0 = k1 = k2 = 0 (the light would be infinitely bright)");
  for (int i = 0; i < 3; ++i)
    if (k[i] != 0.0 && k[i] < static_cast<double>(kMinAttenuation))
      fail(source, field, "component " + std::to_string(i) + " is below float's smallest normal, 1.2e-38 (use 0)");
  return glm::vec3(k);
}

glm::vec3 light_colour(const nlohmann::json& j, const char* field, const std::string& source) {
  return vec3(j, field, source, 0.0f, kMaxLightColor);
}

std::string light_problem(const Light& l) {
  auto colour = [](const char* field, const glm::vec3& c) -> std::string {
    for (int i = 0; i < 3; ++i)
      if (!(c[i] >= 0.0f && c[i] <= kMaxLightColor))
        return std::string(field) + "': component " + std::to_string(i) + " is outside [0, 1e8]";
    return "";
  };
  for (const auto& [field, c] : {std::pair{"ambient", l.ambient}, {"diffuse", l.diffuse}, {"specular", l.specular}})
    if (std::string why = colour(field, c); !why.empty()) return why;
  if (l.type != Light::Type::Point) return "";
  const glm::vec3& k = l.attenuation;
  if (k == glm::vec3(0.0f)) return "attenuation': k0 = k1 = k2 = 0 (the light would be infinitely bright)";
  for (int i = 0; i < 3; ++i) {
    if (!(k[i] >= 0.0f && k[i] <= kMaxAttenuation)) return "attenuation': component " + std::to_string(i) + " is outside [0, 1e30]";
    if (k[i] != 0.0f && k[i] < kMinAttenuation)
      return "attenuation': component " + std::to_string(i) + " is below float's smallest normal, 1.2e-38 (use 0)";
  }
  // The shader reads 1 / R^2 (variants/common/lighting.glsl): it must be a finite float.
  if (l.range > 0.0 && !(1.0 / (l.range * l.range) <= static_cast<double>(std::numeric_limits<float>::max())))
    return "range': " + show(nlohmann::json(l.range)) + " is so small that 1 / range^2 overflows float (at least 1e-19)";
  return "";
}

Placement placement(const nlohmann::json& j, const std::string& source) {
  require_known_fields(j, source, "placement", {"offset", "scale"});
  Placement p;
  try {
    if (j.contains("offset")) p.offset = dvec3(j, "offset", source, -kMaxCoordinate / 2, kMaxCoordinate / 2);
    if (j.contains("scale")) p.scale = number(j, "scale", source, 1e-6, 1e6);
  } catch (const InputError& e) {
    rethrow_under(e, "placement.");
  }
  return p;
}

}  // namespace shadebench::json_fields
