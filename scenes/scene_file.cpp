// Scene files: JSON naming a generator and its parameters, plus lighting and an optional camera.
#include <filesystem>

#include "harness/core/embedded_files.h"
#include "harness/core/file_names.h"
#include "harness/core/input_error.h"
#include "harness/core/input_file.h"
#include "harness/core/json_text.h"
#include "scenes/generators.h"
#include "scenes/json_fields.h"
#include "scenes/scene_spec.h"

namespace shadebench {
namespace fs = std::filesystem;
using nlohmann::json;

std::vector<std::string> builtin_scene_names() {
  std::vector<std::string> names;
  for (const auto& f : embedded_file_names())
    if (f.rfind("scenes/", 0) == 0 && fs::path(f).extension() == ".json") names.push_back(fs::path(f).stem());
  return names;
}

namespace {
// Every "albedo_texture" in the generator's params: a procedural texture's name, or a file resolved
// against the scene file's folder; loaded once to prove it readable, and all of one size (the GPU
// holds a scene's albedo textures as the layers of one texture array).
struct FirstTexture {
  std::string field;
  int width = 0, height = 0;
};
void check_albedo_textures(json& params, const std::string& source, const std::string& base_dir, const std::string& where,
                           FirstTexture& first) {
  if (!params.is_object()) return;
  for (auto it = params.begin(); it != params.end(); ++it) {
    const std::string field = where + "." + it.key();
    if (it.key() == "albedo_texture" && it.value().is_string()) {
      const std::string name = it.value().get<std::string>();
      std::shared_ptr<const AlbedoTexture> tex;
      try {
        if (name.rfind(kProceduralAlbedoPrefix, 0) == 0) {
          tex = load_albedo_texture(name);
        } else {
          fs::path p = name;
          if (p.is_relative()) p = fs::path(base_dir) / p;
          if (!input_exists(p.string(), "albedo texture")) throw InputError("no such file '" + p.string() + "'");
          tex = load_albedo_texture(p.string());
          it.value() = p.lexically_normal().string();
        }
      } catch (const InputError& e) {
        throw InputError(source + ": field '" + field + "': " + e.what());
      }
      if (first.field.empty())
        first = {field, tex->width, tex->height};
      else if (tex->width != first.width || tex->height != first.height)
        throw InputError(source + ": field '" + field + "': a " + std::to_string(tex->width) + "x" + std::to_string(tex->height) +
                         " albedo texture, but '" + first.field + "' is " + std::to_string(first.width) + "x" +
                         std::to_string(first.height) + " (a scene's albedo textures share one size)");
    } else if (it.value().is_object()) {
      check_albedo_textures(it.value(), source, base_dir, field, first);
    }
  }
}

// The name (a plain name, never a path: it makes case ids and so file names) and the generator.
const Generator& read_identity(const json& j, SceneSpec& spec) {
  using namespace json_fields;
  const std::string& source = spec.source;
  spec.name = j.contains("name") ? string(j, "name", source) : to_plain_name(fs::path(source).stem().string());
  if (const std::string why = plain_name_problem(spec.name); !why.empty())
    throw InputError(source + ": field 'name': '" + spec.name + "' " + why);
  if (!j.contains("generator")) throw InputError(source + ": field 'generator': missing");
  spec.generator = string(j, "generator", source);
  const Generator* gen = find_generator(spec.generator);
  if (gen) return *gen;
  std::string known;
  for (const auto& g : generator_names()) known += " " + g;
  throw InputError(source + ": field 'generator': unknown generator '" + spec.generator + "' (known:" + known + ")");
}

// Explicit lights are used as given: the seeded layout's fields would say nothing beside them.
void read_light_list(const json& l, SceneSpec& spec) {
  const std::string& source = spec.source;
  for (const char* f : {"count", "seed", "attenuation", "ambient", "diffuse", "specular"})
    if (l.contains(f))
      throw InputError(source + ": field 'lights." + f + "': not allowed beside lights.list (explicit lights are used as given)");
  const json& list = l.at("list");
  if (!list.is_array() || list.empty() || list.size() > static_cast<size_t>(kMaxLights))
    throw InputError(source + ": field 'lights.list': expected an array of 1 to " + std::to_string(kMaxLights) + " lights");
  std::vector<Light> lights;
  for (size_t i = 0; i < list.size(); ++i) lights.push_back(json_fields::light(list[i], source, "lights.list[" + std::to_string(i) + "]"));
  spec.light_list = std::move(lights);
  spec.lights = spec.light_list->size();
}

void read_lights(const json& l, SceneSpec& spec) {
  using namespace json_fields;
  const std::string& source = spec.source;
  require_known_fields(l, source, "lights", {"count", "seed", "attenuation", "ambient", "diffuse", "specular", "list"});
  if (l.contains("list")) read_light_list(l, spec);
  auto prefixed = [&](auto read) {
    try {
      return read();
    } catch (const InputError& e) {
      rethrow_under(e, "lights.");
    }
  };
  if (l.contains("count")) spec.lights = prefixed([&] { return static_cast<size_t>(count(l, "count", source, 1, kMaxLights)); });
  if (l.contains("seed")) spec.light_rig.seed = prefixed([&] { return static_cast<unsigned>(count(l, "seed", source, 0, 4294967295u)); });
  // The same readers as an entry of lights.list: one range per quantity, whichever path sets it.
  if (l.contains("attenuation")) spec.light_rig.attenuation = prefixed([&] { return attenuation(l, "attenuation", source); });
  if (l.contains("ambient")) spec.light_rig.ambient = prefixed([&] { return light_colour(l, "ambient", source); });
  if (l.contains("diffuse")) spec.light_rig.diffuse = prefixed([&] { return light_colour(l, "diffuse", source); });
  if (l.contains("specular")) spec.light_rig.specular = prefixed([&] { return light_colour(l, "specular", source); });
  // The rig's values under the rule every light meets (each seeded light is checked again as laid out).
  Light rig;
  rig.attenuation = spec.light_rig.attenuation;
  rig.ambient = spec.light_rig.ambient, rig.diffuse = spec.light_rig.diffuse, rig.specular = spec.light_rig.specular;
  if (const std::string why = light_problem(rig); !why.empty()) throw InputError(source + ": field 'lights." + why);
}

void read_params_and_materials(const json& j, SceneSpec& spec) {
  const std::string& source = spec.source;
  if (j.contains("params")) {
    spec.generator_params = j.at("params");
    if (!spec.generator_params.is_object()) throw InputError(source + ": field 'params': expected an object");
  }
  if (!j.contains("materials")) return;
  spec.material_overrides = j.at("materials");
  if (!spec.material_overrides.is_object())
    throw InputError(source + ": field 'materials': expected an object of object names, got " + spec.material_overrides.dump());
  for (auto it = spec.material_overrides.begin(); it != spec.material_overrides.end(); ++it)
    (void)json_fields::material(it.value(), source, "materials." + it.key(), Material{});
}
}  // namespace

SceneSpec parse_scene_spec(const std::string& text, const std::string& source, const std::string& base_dir) {
  json j = parse_json_text(text, source);
  using namespace json_fields;
  require_finite(j, source);
  require_known_fields(
      j, source, "",
      {"name", "generator", "triangles", "lights", "global_ambient", "shadows", "camera", "placement", "materials", "params"});
  SceneSpec spec;
  spec.source = source;
  const Generator& gen = read_identity(j, spec);
  if (j.contains("triangles")) spec.triangles = static_cast<size_t>(json_fields::count(j, "triangles", source, 2, 1000000000));
  if (j.contains("global_ambient")) spec.global_ambient = vec3(j, "global_ambient", source, 0.0f, 1e3f);
  if (j.contains("shadows")) {
    if (!j.at("shadows").is_boolean())
      throw InputError(source + ": field 'shadows': expected true or false, got " + j.at("shadows").dump());
    spec.shadows = j.at("shadows").get<bool>();
  }
  if (j.contains("lights")) read_lights(j.at("lights"), spec);
  if (j.contains("camera")) spec.camera = camera(j.at("camera"), source);
  if (j.contains("placement")) spec.placement = placement(j.at("placement"), source);
  read_params_and_materials(j, spec);
  // Albedo textures first: resolved and readable before the generator's own checks read them.
  FirstTexture albedo;
  check_albedo_textures(spec.generator_params, spec.source, base_dir, "params", albedo);
  check_albedo_textures(spec.material_overrides, spec.source, base_dir, "materials", albedo);
  gen.validate(spec, base_dir);
  return spec;
}

SceneSpec load_scene_spec(const std::string& name_or_path) {
  fs::path p(name_or_path);
  std::string ext = p.extension().string();
  if (ext == ".obj" || ext == ".OBJ") {
    if (!input_exists(name_or_path, "OBJ file")) throw InputError(name_or_path + ": no such file");
    json params = {{"file", fs::absolute(p).string()}};
    std::string text = json{{"name", to_plain_name(p.stem().string())}, {"generator", "mesh"}, {"params", params}}.dump();
    return parse_scene_spec(text, name_or_path, fs::absolute(p).parent_path().string());
  }
  if (ext == ".json" || name_or_path.find('/') != std::string::npos) {
    if (!input_exists(name_or_path, "scene file")) throw InputError(name_or_path + ": cannot open scene file (no such file)");
    return parse_scene_spec(read_regular_file(name_or_path, kMaxSceneFileBytes, "scene file"), name_or_path,
                            fs::absolute(p).parent_path().string());
  }
  // A built-in scene lives in the binary, not on disk: the files it names are absolute paths.
  if (auto text = embedded_file("scenes/" + name_or_path + ".json"))
    return parse_scene_spec(std::string(*text), "built-in scene '" + name_or_path + "'", "/");
  std::string known;
  for (const auto& n : builtin_scene_names()) known += " " + n;
  throw InputError("--scene: unknown scene '" + name_or_path + "' (built-in:" + known + "; or give a .json scene file or an .obj mesh)");
}

}  // namespace shadebench
