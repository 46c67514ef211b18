#include "harness/app/stress/settings.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "harness/core/csv.h"

namespace shadebench {
namespace {
using nlohmann::json;

json point_light(const json& position, const json& k, double intensity) {
  return {{"type", "point"},      {"position", position}, {"attenuation", k}, {"ambient", 0.05 * intensity},
          {"diffuse", intensity}, {"specular", intensity}};
}

// The ordinary scene every setting starts from: the pinned spheres, one point light, an explicit camera.
json ordinary(size_t triangles) {
  return {{"generator", "spheres"},
          {"triangles", triangles},
          {"global_ambient", 0.02},
          {"camera",
           {{"position", {0.0, 7.5, 10.0}}, {"target", {0.0, 0.0, 0.4}}, {"up", {0, 1, 0}}, {"fov_y", 45}, {"near", 1.0}, {"far", 40.0}}},
          {"lights", {{"list", json::array({point_light({2.5, 5.0, 4.5}, {1.0, 0.05, 0.01}, 1.6)})}}},
          {"params", {{"sphere_material", {{"specular", 0.5}, {"shininess", 32}}}}}};
}

json& first_light(json& s) { return s["lights"]["list"][0]; }

// The whole scene moved by `offset` and scaled by `scale` about the origin: geometry by placement, the
// explicit camera and lights by hand, with k1 / scale and k2 / scale^2 so that the image stays the same.
json placed(json s, double offset, double scale) {
  auto move = [&](json& p) {
    for (auto& c : p) c = offset + scale * c.get<double>();
  };
  s["placement"] = {{"offset", {offset, offset, offset}}, {"scale", scale}};
  move(s["camera"]["position"]);
  move(s["camera"]["target"]);
  s["camera"]["near"] = s["camera"]["near"].get<double>() * scale;
  s["camera"]["far"] = s["camera"]["far"].get<double>() * scale;
  for (auto& l : s["lights"]["list"]) {
    if (l["type"] != "point") continue;
    move(l["position"]);
    l["attenuation"][1] = l["attenuation"][1].get<double>() / scale;
    l["attenuation"][2] = l["attenuation"][2].get<double>() / (scale * scale);
  }
  return s;
}

// A gently curved 24 x 24 grid (y = 0.3 sin x cos z) whose every fifth vertex has a zero normal, plus
// degenerate triangles (a repeated corner), zero-area ones along the straight column x = 0 (where y = 0
// exactly), and a zero-area triangle of three collinear vertices that no other face shares.
std::string zero_normals_obj() {
  std::ostringstream o;
  const int n = 24;
  o << "# shadebench stress: zero-length normals, zero-area and degenerate triangles\n";
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = -3.0 + 6.0 * i / n, z = -3.0 + 6.0 * j / n;
      o << "v " << x << " " << 0.3 * std::sin(x) * std::cos(z) << " " << z << "\n";
      const int k = j * (n + 1) + i;
      if (k % 5 == 0)
        o << "vn 0 0 0\n";
      else
        o << "vn " << -0.3 * std::cos(x) * std::cos(z) << " 1 " << 0.3 * std::sin(x) * std::sin(z) << "\n";
    }
  auto corner = [&](int v) { return std::to_string(v) + "//" + std::to_string(v); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i + 1, b = a + 1, c = a + n + 1, d = c + 1;  // 1-based
      o << "f " << corner(a) << " " << corner(c) << " " << corner(b) << "\n";
      o << "f " << corner(b) << " " << corner(c) << " " << corner(d) << "\n";
      if (j % 6 == 0) o << "f " << corner(a) << " " << corner(a) << " " << corner(d) << "\n";  // a repeated corner
    }
  for (int j = 0; j + 2 <= n; ++j) {  // the column x = 0: collinear corners
    const int a = j * (n + 1) + n / 2 + 1;
    o << "f " << corner(a) << " " << corner(a + n + 1) << " " << corner(a + 2 * (n + 1)) << "\n";
  }
  const int lone = (n + 1) * (n + 1) + 1;
  o << "v 0 -1 -3\nv 0 -1 0\nv 0 -1 3\nvn 0 0 0\n";
  o << "f " << lone << "//" << lone << " " << lone + 1 << "//" << lone << " " << lone + 2 << "//" << lone << "\n";
  return o.str();
}

// A 2 x 2 quad facing +z whose left corners' normals are (-1, 0, 0) and right corners' (1, 0, 0): the
// interpolated normal passes through zero length down the middle.
std::string opposing_normals_obj() {
  return "# shadebench stress: opposing normals that interpolate to zero length\n"
         "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
         "vn -1 0 0\nvn 1 0 0\n"
         "f 1//1 2//2 3//2\nf 1//1 3//2 4//1\n";
}

// A 2 x 2 quad facing +z with normals tilted to (0, 0.8, -0.6): a light from behind, along the view, has
// N.L = 0.6 > 0 where L = -E, so the half-vector guard decides the specular.
std::string tilted_quad_obj() {
  return "# shadebench stress: L = -E with N.L > 0\n"
         "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\n"
         "vn 0 0.8 -0.6\n"
         "f 1//1 2//1 3//1\nf 1//1 3//1 4//1\n";
}

// A quad facing +x, with normals (-1, 1, 0) / sqrt 2: lit by a directional light along +y and seen along
// +x, N.H = 0 there while N.L > 0.
std::string n_dot_h_zero_obj() {
  return "# shadebench stress: N.H = 0 with N.L > 0\n"
         "v 0 -1 -1\nv 0 -1 1\nv 0 1 1\nv 0 1 -1\n"
         "vn -0.70710678118654752 0.70710678118654752 0\n"
         "f 1//1 4//1 3//1\nf 1//1 3//1 2//1\n";
}

json mesh_scene(const std::string& obj, const json& material, const json& lights, const json& camera) {
  json s = {
      {"generator", "mesh"}, {"global_ambient", 0.02}, {"lights", {{"list", lights}}}, {"params", {{"file", obj}, {"material", material}}}};
  if (!camera.is_null()) s["camera"] = camera;
  return s;
}
// The settings in the report's order, each named "stress-NAME" as a scene.
struct SettingList {
  std::vector<StressSetting> list;
  StressSetting* add(std::string name, std::string parameter, std::string value, json scene) {
    scene["name"] = "stress-" + name;
    list.push_back(StressSetting{std::move(name), std::move(parameter), std::move(value), std::move(scene), "", "", true});
    return &list.back();
  }
};

// Shininess from 0 to 1e4, with diffuse light and alone, and N.H = 0 at shininess 0.
void add_shininess(SettingList& settings, const json& base) {
  // Shininess, on the spheres and (with a specular ground) on the ground too.
  for (double s : {0.0, 1e-3, 1.0, 128.0, 1024.0, 1e4}) {
    json x = base;
    x["params"]["sphere_material"]["shininess"] = s;
    x["params"]["ground_material"] = {{"specular", 0.5}, {"shininess", s}};
    settings.add("shininess-" + short_number(s), "shininess", short_number(s), x);
  }
  for (double s : {1e-3, 1e4}) {  // specular alone, so that diffuse light does not dilute its error
    json x = base;
    x["params"]["sphere_material"] = {{"ambient", 0}, {"diffuse", 0}, {"specular", 1}, {"shininess", s}};
    x["params"]["ground_material"] = {{"ambient", 0}, {"diffuse", 0}, {"specular", 1}, {"shininess", s}};
    x["global_ambient"] = 0;
    settings.add("specular-only-shininess-" + short_number(s), "shininess (specular only)", short_number(s), x);
  }
  {
    StressSetting* st =
        settings.add("n-dot-h-zero-shininess-0", "N.H = 0, shininess 0", "0",
                     mesh_scene("n-dot-h-zero.obj", {{"ambient", 0.1}, {"diffuse", 0.5}, {"specular", 1}, {"shininess", 0}},
                                json::array({{{"type", "directional"}, {"direction", {0, 1, 0}}, {"diffuse", 1}, {"specular", 1}}}),
                                {{"position", {6, 0.2, 0.1}}, {"target", {0, 0, 0}}, {"fov_y", 30}, {"near", 0.5}, {"far", 20}}));
    st->obj_name = "n-dot-h-zero.obj", st->obj_text = n_dot_h_zero_obj();
  }
}

// Lights on, near and far from the surfaces, and at extreme intensities and attenuation constants.
void add_light_positions(SettingList& settings, const json& base) {
  // A light on the surface (d = 0) with k0 = 0, just off it, and exactly at d_min's scale.
  for (const auto& k : {json{0.0, 1.0, 0.0}, json{0.0, 0.0, 1.0}}) {
    json x = base;
    first_light(x) = point_light({4.5, 0.0, 4.5}, k, 1.0);  // on the ground, clear of the spheres
    settings.add(std::string("light-on-ground-") + (k[1] == 1.0 ? "k1" : "k2"), "light on the surface, k0 = 0",
                 k[1] == 1.0 ? "k1 = 1" : "k2 = 1", x);
  }
  {
    json x = base;
    first_light(x) = point_light({0.0, 2.0, 0.0}, {0.0, 1.0, 0.0}, 1.0);  // the top of the middle sphere
    settings.add("light-on-sphere-k1", "light on the surface, k0 = 0", "on a sphere, k1 = 1", x);
    x = base;
    first_light(x) = point_light({4.5, 1e-6, 4.5}, {0.0, 1.0, 0.0}, 1.0);  // within d_min of the ground
    settings.add("light-within-dmin", "light on the surface, k0 = 0", "1e-6 above", x);
  }
  {
    json x = base;
    const double d = 1e6;
    first_light(x) = point_light({0.3 * d, 0.8 * d, 0.52 * d}, {1.0, 0.0, 0.0}, 1.0);
    settings.add("light-1e6-away", "light distance", "1e6", x);
  }
  for (double intensity : {1e-6, 1e6}) {
    json x = base;
    first_light(x) = point_light({2.5, 5.0, 4.5}, {1.0, 0.05, 0.01}, intensity);
    x["global_ambient"] = 0;
    settings.add("intensity-" + short_number(intensity), "light intensity", short_number(intensity), x);
  }
  for (int which = 0; which < 3; ++which)
    for (double k : {1e-30, 1e30}) {
      json x = base;
      json att = {0.0, 0.0, 0.0};
      att[which] = k;
      first_light(x)["attenuation"] = att;
      x["global_ambient"] = 0;
      settings.add("k" + std::to_string(which) + "-" + short_number(k), "attenuation constant",
                   "k" + std::to_string(which) + " = " + short_number(k), x);
    }
}

// L exactly opposite E, and an ordinary directional light.
void add_light_against_view(SettingList& settings, const json& base) {
  // L exactly opposite E: a point light behind the middle sphere on the eye's ray through its centre,
  // and a directional light pointing along the view.
  {
    json x = base;
    first_light(x) = point_light({0.0, 1.0 - 6.5 * 1.0, 0.0 - 10.0 * 1.0}, {1.0, 0.0, 0.0}, 1.0);
    settings.add("l-opposite-e-point", "L = -E", "point light behind a sphere", x);
    x = base;
    first_light(x) = {{"type", "directional"}, {"direction", {0.0, -7.1, -9.6}}, {"diffuse", 1.0}, {"specular", 1.0}};
    settings.add("l-opposite-e-directional", "L = -E", "directional, along the view", x);
    x = base;
    first_light(x) = {{"type", "directional"}, {"direction", {0.3, 1.0, 0.4}}, {"diffuse", 1.0}, {"specular", 1.0}};
    settings.add("directional", "ordinary", "directional light", x);
    // The ray through pixel (128, 128)'s centre at 256 x 256 from (0, 0, 4), fov 40: the light points
    // along it, so L = -E exactly there, and shininess 0 makes any half vector count in full.
    const double t = std::tan(20.0 * 3.14159265358979323846 / 180.0), ndc = 2.0 * 128.5 / 256.0 - 1.0;
    StressSetting* st = settings.add(
        "l-opposite-e-tilted", "L = -E", "N.L > 0 (tilted normals), shininess 0",
        mesh_scene("tilted-quad.obj", {{"ambient", 0.1}, {"diffuse", 0.5}, {"specular", 1}, {"shininess", 0}},
                   json::array({{{"type", "directional"}, {"direction", {ndc * t, -ndc * t, -1.0}}, {"diffuse", 1}, {"specular", 1}}}),
                   {{"position", {0, 0, 4}}, {"target", {0, 0, 0}}, {"fov_y", 40}, {"near", 0.5}, {"far", 20}}));
    st->obj_name = "tilted-quad.obj", st->obj_text = tilted_quad_obj();
  }
}

// Zero-length, degenerate and opposing normals, and back faces.
void add_normals(SettingList& settings, const json& base) {
  // Normals: zero-length ones from the file, degenerate and zero-area triangles, opposing ones.
  {
    const json lights = json::array({point_light({1.0, 4.0, 2.0}, {1.0, 0.05, 0.01}, 1.6)});
    StressSetting* st = settings.add("zero-normals", "normals", "zero-length, degenerate and zero-area triangles",
                                     mesh_scene("zero-normals.obj", {{"specular", 0.5}, {"shininess", 32}}, lights, nullptr));
    st->obj_name = "zero-normals.obj", st->obj_text = zero_normals_obj();
    st = settings.add("opposing-normals", "normals", "opposing, interpolating to zero length",
                      mesh_scene("opposing-normals.obj", {{"specular", 0.5}, {"shininess", 32}},
                                 json::array({point_light({0.0, 0.0, 3.0}, {1.0, 0.0, 0.0}, 1.0)}),
                                 {{"position", {0, 0, 4}}, {"target", {0, 0, 0}}, {"fov_y", 40}, {"near", 0.5}, {"far", 20}}));
    st->obj_name = "opposing-normals.obj", st->obj_text = opposing_normals_obj();
    json x = base;
    x["camera"]["position"] = {0.0, -4.0, 9.0};  // below the ground: its back face is culled
    x["camera"]["target"] = {0.0, 1.0, 0.0};
    settings.add("back-faces", "normals", "camera below the ground", x);
  }
}

// The scene far from the origin and scaled.
void add_placement(SettingList& settings, const json& base) {
  // The whole scene far from the origin and scaled; each far setting also without camera-relative positions.
  for (double d : {1e3, 1e5, 1e7}) {
    settings.add("offset-" + short_number(d), "distance from the origin", short_number(d), placed(base, d, 1.0));
    StressSetting* twin = settings.add("offset-" + short_number(d) + "-world", "distance from the origin (--no-camera-relative)",
                                       short_number(d), placed(base, d, 1.0));
    twin->camera_relative = false;
  }
  for (double s : {1e-4, 1e4}) settings.add("scale-" + short_number(s), "scene scale", short_number(s), placed(base, 0.0, s));
  settings.add("offset-1e7-scale-1e-4", "distance from the origin", "1e7, scaled 1e-4", placed(base, 1e7, 1e-4));
}

// The camera grazing the ground, and near and far planes at their edges.
void add_camera(SettingList& settings, const json& base) {
  // The camera: grazing (89.9 degrees from the ground's normal), near and far planes at their edges.
  {
    json x = base;
    const double a = 0.1 * 3.14159265358979323846 / 180.0;
    x["camera"]["position"] = {0.0, 12.0 * std::sin(a), 12.0 * std::cos(a)};
    x["camera"]["target"] = {0.0, 0.0, 0.0};
    settings.add("grazing-camera", "camera", "89.9 degrees", x);
    x = base;
    x["camera"]["near"] = 1e-4;
    settings.add("near-1e-4", "camera", "near 1e-4", x);
    x = base;
    x["camera"]["far"] = 1e6;
    settings.add("far-1e6", "camera", "far 1e6", x);
    x["camera"]["near"] = 1e-4;
    settings.add("near-1e-4-far-1e6", "camera", "near 1e-4, far 1e6", x);
  }
}

// 1024 small lights.
void add_light_count(SettingList& settings, const json& base) {
  // Many small lights: 1024 of the seeded layout (each 1/1024), and 1024 copies of the ordinary light at 1/1024.
  {
    json x = base;
    x["lights"] = {{"count", 1024}, {"seed", 1}};
    settings.add("lights-1024", "light count", "1024 seeded, 1/1024 each", x);
    x = base;
    json copy = point_light({2.5, 5.0, 4.5}, {1.0, 0.05, 0.01}, 1.6 / 1024);
    x["lights"]["list"] = json::array();
    for (int i = 0; i < 1024; ++i) x["lights"]["list"].push_back(copy);
    settings.add("lights-1024-coincident", "light count", "1024 copies of one, 1/1024 each", x);
  }
}
}  // namespace

std::vector<StressSetting> stress_settings(size_t triangles) {
  SettingList settings;
  const json base = ordinary(triangles);
  settings.add("ordinary", "ordinary", "-", base);
  add_shininess(settings, base);
  add_light_positions(settings, base);
  add_light_against_view(settings, base);
  add_normals(settings, base);
  add_placement(settings, base);
  add_camera(settings, base);
  add_light_count(settings, base);
  return settings.list;
}

}  // namespace shadebench
