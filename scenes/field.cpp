// The `field` scene (docs/scenes.md): a grid of unit spheres, centres 3 apart, on a ground cut into one
// tile per grid cell, lit by many ranged point lights scattered low over the grid, as street lights
// are: each keeps its own colour (no 1/N) and reaches a few spheres. What light culling is measured on.
#include <cmath>

#include "harness/core/input_error.h"
#include "scenes/generators.h"
#include "scenes/json_fields.h"
#include "scenes/tessellate.h"

namespace shadebench {
namespace {
constexpr double kSpacing = 3.0;  // centre to centre, and a tile's side
constexpr double kRadius = 1.0;
// 24 a side is 1152 objects: their materials (48 bytes each, one uniform block) stay within the 64 KiB
// that llvmpipe and the common GPUs give a block.
constexpr int kDefaultGrid = 16, kMaxGrid = 24;
// The lights: heights above the ground and ranges, in the field's units (they scale with placement).
constexpr double kLightLow = 2.3, kLightHigh = 3.0, kRangeMin = 2.5, kRangeMax = 3.5;

struct Grid {
  int nx = kDefaultGrid, nz = kDefaultGrid;
};

Grid grid_of(const SceneSpec& spec) {
  Grid g;
  const auto& p = spec.generator_params;
  if (!p.contains("grid")) return g;
  const auto& v = p.at("grid");
  if (!v.is_array() || v.size() != 2 || !v[0].is_number_integer() || !v[1].is_number_integer())
    throw InputError(spec.source + ": field 'params.grid': expected [nx, nz], two integers (got " + v.dump() + ")");
  g.nx = v[0].get<int>(), g.nz = v[1].get<int>();
  for (int n : {g.nx, g.nz})
    if (n < 1 || n > kMaxGrid)
      throw InputError(spec.source + ": field 'params.grid': " + std::to_string(n) + " is out of range [1, " + std::to_string(kMaxGrid) +
                       "]");
  return g;
}

Material sphere_material() { return plain_material({0.7f, 0.7f, 0.75f}, 0.4f, 24.0f); }
Material tile_material() { return plain_material(glm::vec3(0.5f), 0.0f, 0.0f); }

struct FieldTessellation {
  int sphere_rings = 2, tile_quads = 1;
  size_t total = 0;
};

// 90% of the budget to the spheres (4R(R-1) triangles each), the rest to the tiles (2n^2 each): of the
// ring counts around that share, the one whose total comes nearest the target (a coarse budget has few
// choices per sphere, so the tiles take up the difference).
FieldTessellation choose(const Grid& g, size_t target) {
  const double t = static_cast<double>(std::max<size_t>(target, 2)), cells = static_cast<double>(g.nx) * g.nz;
  const int r0 = std::max(2, static_cast<int>(std::lround(0.5 + std::sqrt(0.25 + 0.9 * t / cells / 4.0))));
  FieldTessellation best;
  double best_err = 1e300;
  for (int r = std::max(2, r0 - 1); r <= r0 + 1; ++r) {
    FieldTessellation f;
    f.sphere_rings = r;
    const double spheres = cells * 4.0 * r * (r - 1);
    f.tile_quads = std::max(1, static_cast<int>(std::lround(std::sqrt(std::max(2.0, t - spheres) / cells / 2.0))));
    f.total = static_cast<size_t>(spheres + cells * 2.0 * f.tile_quads * f.tile_quads);
    const double err = std::abs(static_cast<double>(f.total) - t);
    if (err < best_err) best = f, best_err = err;
  }
  return best;
}

void validate(SceneSpec& spec, const std::string&) {
  json_fields::require_known_fields(spec.generator_params, spec.source, "params", {"grid", "camera", "sphere_material", "tile_material"});
  (void)grid_of(spec);
  const auto& p = spec.generator_params;
  if (p.contains("camera") && !(p.at("camera") == "overview" || p.at("camera") == "street"))
    throw InputError(spec.source + ": field 'params.camera': unknown view " + p.at("camera").dump() + " (known: overview, street)");
  (void)param_material(spec, "sphere_material", sphere_material());
  (void)param_material(spec, "tile_material", tile_material());
}

size_t estimate_bytes(const SceneSpec&, size_t triangles) {
  return triangles * (20 + 12 + 2 * (3 * 44 + 34)) + (1u << 20);  // as spheres (scenes/spheres.cpp)
}

void build(const SceneSpec& spec, size_t triangles, Scene& scene) {
  const Grid g = grid_of(spec);
  const FieldTessellation t = choose(g, triangles);
  const auto& p = spec.generator_params;
  const Material sm = param_material(spec, "sphere_material", sphere_material());
  const Material tm = param_material(spec, "tile_material", tile_material());
  const Mesh tile = tessellate_ground(static_cast<float>(kSpacing), t.tile_quads);
  const Mesh sphere = tessellate_sphere(glm::vec3(0.0f), static_cast<float>(kRadius), t.sphere_rings);
  for (int iz = 0; iz < g.nz; ++iz)
    for (int ix = 0; ix < g.nx; ++ix) {
      // Each object is its own mesh at its own origin, so that culling sees small bounds.
      const glm::dvec3 cell((ix - 0.5 * (g.nx - 1)) * kSpacing, 0.0, (iz - 0.5 * (g.nz - 1)) * kSpacing);
      SceneObject ground;
      ground.name = "tile" + std::to_string(iz * g.nx + ix);
      ground.mesh = tile;
      ground.origin = cell;
      ground.material = tm;
      ground.surface = AnalyticRectangle{cell, glm::dvec3(0, 1, 0), glm::dvec3(1, 0, 0), glm::dvec3(0, 0, 1), kSpacing / 2, kSpacing / 2};
      ground.chart = ChartKind::Planar;
      scene.objects.push_back(std::move(ground));
      SceneObject s;
      s.name = "sphere" + std::to_string(iz * g.nx + ix);
      s.mesh = sphere;
      s.origin = cell + glm::dvec3(0.0, kRadius, 0.0);
      s.material = sm;
      s.surface = AnalyticSphere{s.origin, kRadius};
      s.chart = ChartKind::LatitudeLongitude;
      scene.objects.push_back(std::move(s));
    }
  const double half_x = 0.5 * g.nx * kSpacing, half_z = 0.5 * g.nz * kSpacing, extent = std::max(half_x, half_z);
  Camera& c = scene.camera;
  if (p.contains("camera") && p.at("camera") == "street") {
    // At street height in the middle of the grid (between four spheres), looking along a row: the
    // half behind the eye and most of the half in front lie outside the view.
    c.position = glm::dvec3(0.0, 2.5, 0.0);
    c.target = glm::dvec3(10.0, 1.2, 0.0);
    c.fov_y_degrees = 40.0f;
  } else {
    // From above and in front: the whole grid in view at 16:9.
    c.position = glm::dvec3(0.0, 1.05 * extent, 1.45 * extent);
    c.target = glm::dvec3(0.0, 0.0, 0.12 * extent);
    c.fov_y_degrees = 45.0f;
  }
  c.up = glm::dvec3(0, 1, 0);
  c.near_plane = 0.5;
  c.far_plane = 6.0 * extent + 20.0;
}

size_t exact_triangles(const SceneSpec& spec, size_t requested) { return choose(grid_of(spec), requested).total; }

// Light i from its own seeded stream (it stays put when the count changes), anywhere over the ground
// at street-light height, with a range of a sphere or two; colours as the rig gives them, with a tint.
// Measured from the built (and placed) scene's bounds, so that placement moves and scales the lights.
std::vector<Light> layout(const LightRig& rig, int count, const Scene& scene) {
  const Bounds b = scene_bounds(scene);
  double unit = 1.0;  // the placement's scale, read off a sphere's radius
  for (const SceneObject& o : scene.objects)
    if (const auto* sphere = std::get_if<AnalyticSphere>(&o.surface)) {
      unit = sphere->radius / kRadius;
      break;
    }
  std::vector<Light> lights;
  lights.reserve(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) {
    uint64_t state = light_stream(rig.seed, i);
    Light l;
    l.type = Light::Type::Point;
    const double x = b.lo.x + (b.hi.x - b.lo.x) * uniform01(state), z = b.lo.z + (b.hi.z - b.lo.z) * uniform01(state);
    l.position = glm::dvec3(x, b.lo.y + unit * (kLightLow + (kLightHigh - kLightLow) * uniform01(state)), z);
    l.range = unit * (kRangeMin + (kRangeMax - kRangeMin) * uniform01(state));
    const glm::vec3 tint(0.8f + 0.4f * static_cast<float>(uniform01(state)), 0.8f + 0.4f * static_cast<float>(uniform01(state)),
                         0.8f + 0.4f * static_cast<float>(uniform01(state)));
    const float s = static_cast<float>(1.0 / unit);
    l.attenuation = glm::vec3(rig.attenuation.x, rig.attenuation.y * s, rig.attenuation.z * s * s);
    l.ambient = rig.ambient * tint, l.diffuse = rig.diffuse * tint, l.specular = rig.specular * tint;
    lights.push_back(l);
  }
  return lights;
}
}  // namespace

Generator make_field_generator() { return Generator{"field", validate, estimate_bytes, build, exact_triangles, false, layout}; }

}  // namespace shadebench
