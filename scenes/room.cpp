// The pinned `room` scene (docs/scenes.md): a closed room 8 x 3 x 8 (floor, four walls, ceiling, all
// facing inwards, Ms = 0), two boxes (1 x 1 x 1 and 1 x 2 x 1) and two unit spheres on the floor
// (Ms 0.3, shininess 32). Every planar face is its own object with its own planar chart and exact
// rectangle, so that a lightmap gets one chart per face; what lightmaps are measured on.
#include <cmath>

#include "harness/core/input_error.h"
#include "scenes/generators.h"
#include "scenes/json_fields.h"
#include "scenes/tessellate.h"

namespace shadebench {
namespace {
constexpr double kHalfSide = 4.0, kHeight = 3.0;
constexpr double kSphereShare = 0.3;                      // of the triangle budget: curved surfaces need the triangles
constexpr double kLightHeight = 2.5, kLightMargin = 0.8;  // lights stay this far from the walls

struct Face {
  std::string name;
  glm::dvec3 center, axis_u, axis_v;  // the face's normal is cross(axis_v, axis_u)
  double half_u, half_v;
  bool room;  // a wall, the floor or the ceiling (else a box's face)
};

// The room's faces (normals inwards) and the boxes' faces (outwards; a box's bottom lies on the floor).
std::vector<Face> faces() {
  const glm::dvec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  const double h = kHeight / 2;
  std::vector<Face> f = {
      {"floor", {0, 0, 0}, x, z, kHalfSide, kHalfSide, true},
      {"ceiling", {0, kHeight, 0}, z, x, kHalfSide, kHalfSide, true},
      // Walls run u along the floor and v up, so that their bricks' rows lie level.
      {"wall-x-", {-kHalfSide, h, 0}, z, y, kHalfSide, h, true},
      {"wall-x+", {kHalfSide, h, 0}, -z, y, kHalfSide, h, true},
      {"wall-z-", {0, h, -kHalfSide}, -x, y, kHalfSide, h, true},
      {"wall-z+", {0, h, kHalfSide}, x, y, kHalfSide, h, true},
  };
  struct Box {
    const char* name;
    glm::dvec3 center, half;
  };
  for (const Box& b : {Box{"box-small", {-1.2, 0.5, -1.5}, {0.5, 0.5, 0.5}}, Box{"box-tall", {1.4, 1.0, 0.9}, {0.5, 1.0, 0.5}}}) {
    const glm::dvec3 c = b.center, s = b.half;
    const std::string n = b.name;
    f.push_back({n + "-top", c + glm::dvec3(0, s.y, 0), x, z, s.x, s.z, false});
    f.push_back({n + "-x+", c + glm::dvec3(s.x, 0, 0), z, y, s.z, s.y, false});
    f.push_back({n + "-x-", c - glm::dvec3(s.x, 0, 0), y, z, s.y, s.z, false});
    f.push_back({n + "-z+", c + glm::dvec3(0, 0, s.z), y, x, s.y, s.x, false});
    f.push_back({n + "-z-", c - glm::dvec3(0, 0, s.z), x, y, s.x, s.y, false});
  }
  return f;
}
const glm::dvec3 kSpheres[2] = {{-2.3, 1.0, 1.2}, {2.2, 1.0, -2.2}};

// The floor is a checker and the walls are bricks (procedural albedo textures, made at load); the
// ceiling is plain.
Material textured(const char* texture) {
  Material m = plain_material({0.85f, 0.85f, 0.85f}, 0.0f, 0.0f);
  m.albedo_path = std::string(kProceduralAlbedoPrefix) + texture;
  return m;
}
Material floor_material() { return textured("checker"); }
Material wall_material() { return textured("bricks"); }
Material ceiling_material() { return plain_material({0.7f, 0.68f, 0.62f}, 0.0f, 0.0f); }
Material object_material() { return plain_material({0.35f, 0.5f, 0.75f}, 0.3f, 32.0f); }

struct RoomTessellation {
  std::vector<glm::ivec2> quads;  // per face: n_u x n_v quads
  int sphere_rings = 2;
  size_t total = 0;
};

// The planar faces share 70% of the budget by area, in near-square quads; the spheres the rest.
RoomTessellation choose(size_t target) {
  const double t = static_cast<double>(std::max<size_t>(target, 2));
  RoomTessellation r;
  r.sphere_rings = std::max(2, static_cast<int>(std::lround(0.5 + std::sqrt(0.25 + kSphereShare * t / 2.0 / 4.0))));
  r.total = static_cast<size_t>(2.0 * 4.0 * r.sphere_rings * (r.sphere_rings - 1));
  const std::vector<Face> f = faces();
  double area = 0.0;
  for (const Face& face : f) area += 4.0 * face.half_u * face.half_v;
  const double planar = std::max(0.0, t - static_cast<double>(r.total));
  for (const Face& face : f) {
    const double quads = std::max(1.0, planar * (4.0 * face.half_u * face.half_v / area) / 2.0);
    const double aspect = face.half_u / face.half_v;
    const int nu = std::max(1, static_cast<int>(std::lround(std::sqrt(quads * aspect))));
    const int nv = std::max(1, static_cast<int>(std::lround(quads / nu)));
    r.quads.push_back({nu, nv});
    r.total += static_cast<size_t>(2 * nu * nv);
  }
  return r;
}

void validate(SceneSpec& spec, const std::string&) {
  json_fields::require_known_fields(spec.generator_params, spec.source, "params",
                                    {"floor_material", "wall_material", "ceiling_material", "object_material"});
  // The defaults' procedural textures are 256 x 256: a file given for one face must match them.
  const std::pair<const char*, Material> materials[] = {{"floor_material", param_material(spec, "floor_material", floor_material())},
                                                        {"wall_material", param_material(spec, "wall_material", wall_material())},
                                                        {"ceiling_material", param_material(spec, "ceiling_material", ceiling_material())},
                                                        {"object_material", param_material(spec, "object_material", object_material())}};
  // Measured against a face that keeps its default texture where one does, so that the error names
  // the field the file gave.
  const std::pair<const char*, Material>* anchor = nullptr;
  for (const auto& entry : materials)
    if (!entry.second.albedo_path.empty() &&
        (!anchor || (spec.generator_params.contains(anchor->first) && !spec.generator_params.contains(entry.first))))
      anchor = &entry;
  if (!anchor) return;
  const auto want = load_albedo_texture(anchor->second.albedo_path);  // checked readable already (scenes/scene_file.cpp)
  for (const auto& [field, m] : materials) {
    if (m.albedo_path.empty()) continue;
    const auto tex = load_albedo_texture(m.albedo_path);
    if (tex->width != want->width || tex->height != want->height)
      throw InputError(spec.source + ": field 'params." + field + ".albedo_texture': a " + std::to_string(tex->width) + "x" +
                       std::to_string(tex->height) + " texture, but the " + anchor->first + "'s is " + std::to_string(want->width) + "x" +
                       std::to_string(want->height) + " (a scene's albedo textures share one size)");
  }
}

size_t estimate_bytes(const SceneSpec&, size_t triangles) {
  return triangles * (20 + 12 + 2 * (3 * 44 + 34)) + (1u << 20);  // as spheres (scenes/spheres.cpp)
}

void build(const SceneSpec& spec, size_t triangles, Scene& scene) {
  const Material fm = param_material(spec, "floor_material", floor_material());
  const Material wm = param_material(spec, "wall_material", wall_material());
  const Material cm = param_material(spec, "ceiling_material", ceiling_material());
  const Material om = param_material(spec, "object_material", object_material());
  const RoomTessellation t = choose(triangles);
  const std::vector<Face> f = faces();
  for (size_t i = 0; i < f.size(); ++i) {
    const Face& face = f[i];
    SceneObject o;
    o.name = face.name;
    o.origin = face.center;
    o.mesh = tessellate_rectangle(glm::vec3(face.axis_u), glm::vec3(face.axis_v), static_cast<float>(face.half_u),
                                  static_cast<float>(face.half_v), t.quads[i].x, t.quads[i].y);
    o.material = !face.room ? om : face.name == "floor" ? fm : face.name == "ceiling" ? cm : wm;
    // Albedo coordinates in world units, as tessellate_rectangle gives them: one texture repeat a unit.
    o.surface = AnalyticRectangle{face.center,
                                  glm::cross(face.axis_v, face.axis_u),
                                  face.axis_u,
                                  face.axis_v,
                                  face.half_u,
                                  face.half_v,
                                  glm::dvec2(2.0 * face.half_u, 2.0 * face.half_v)};
    o.chart = ChartKind::Planar;
    scene.objects.push_back(std::move(o));
  }
  for (int k = 0; k < 2; ++k) {
    SceneObject s;
    s.name = "sphere" + std::to_string(k);
    s.mesh = tessellate_sphere(glm::vec3(0.0f), 1.0f, t.sphere_rings);
    s.origin = kSpheres[k];
    s.material = om;
    s.surface = AnalyticSphere{kSpheres[k], 1.0};
    s.chart = ChartKind::LatitudeLongitude;
    scene.objects.push_back(std::move(s));
  }
  Camera& c = scene.camera;
  c.position = glm::dvec3(0.0, 2.0, 3.8);  // just inside the wall at z = +4, a little above eye height
  c.target = glm::dvec3(0.0, 0.8, -1.0);
  c.up = glm::dvec3(0, 1, 0);
  c.fov_y_degrees = 65.0f;
  c.near_plane = 0.1;
  c.far_plane = 20.0;
  scene.cull_back_faces = true;
}

size_t exact_triangles(const SceneSpec&, size_t requested) { return choose(requested).total; }

// Light i from its own seeded stream, at 2.5 over the floor, clear of the walls; colours scaled by 1/N
// as the shell layout does (the room's exposure stays the same as lights are added). Measured from the
// built scene (the floor's centre and a sphere's radius), so that placement moves and scales them.
std::vector<Light> layout(const LightRig& rig, int count, const Scene& scene) {
  glm::dvec3 floor(0.0);
  double unit = 1.0;
  for (const SceneObject& o : scene.objects) {
    if (o.name == "floor") floor = o.origin;
    if (const auto* s = std::get_if<AnalyticSphere>(&o.surface)) unit = s->radius;
  }
  std::vector<Light> lights;
  lights.reserve(static_cast<size_t>(count));
  const double reach = kHalfSide - kLightMargin;
  for (int i = 0; i < count; ++i) {
    uint64_t state = light_stream(rig.seed, i);
    Light l;
    l.type = Light::Type::Point;
    const double x = reach * (2.0 * uniform01(state) - 1.0), z = reach * (2.0 * uniform01(state) - 1.0);
    l.position = floor + unit * glm::dvec3(x, kLightHeight, z);
    const glm::vec3 tint(0.85f + 0.3f * static_cast<float>(uniform01(state)), 0.85f + 0.3f * static_cast<float>(uniform01(state)),
                         0.85f + 0.3f * static_cast<float>(uniform01(state)));
    const float inv_n = 1.0f / static_cast<float>(count);
    const float s = static_cast<float>(1.0 / unit);
    l.attenuation = glm::vec3(rig.attenuation.x, rig.attenuation.y * s, rig.attenuation.z * s * s);
    l.ambient = rig.ambient * inv_n, l.diffuse = rig.diffuse * tint * inv_n, l.specular = rig.specular * tint * inv_n;
    lights.push_back(l);
  }
  return lights;
}
}  // namespace

Generator make_room_generator() { return Generator{"room", validate, estimate_bytes, build, exact_triangles, false, layout}; }

}  // namespace shadebench
