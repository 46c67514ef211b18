// The pinned `spheres` scene (docs/design.md, Scenes): 3x3 unit spheres, centres 3 apart, resting on a
// 12x12 ground square; the ground takes ~10% of the triangle budget, the spheres share the rest.
#include <cmath>
#include <cstdlib>

#include "harness/core/input_error.h"
#include "scenes/generators.h"
#include "scenes/json_fields.h"
#include "scenes/tessellate.h"

namespace shadebench {
namespace {
constexpr int kGrid = 3;          // spheres per side
constexpr float kSpacing = 3.0f;  // centre to centre
constexpr float kRadius = 1.0f;
constexpr float kGroundSide = 12.0f;

Material sphere_material() {
  Material m;
  m.ambient = glm::vec3(0.8f, 0.3f, 0.2f);
  m.diffuse = glm::vec3(0.8f, 0.3f, 0.2f);
  m.specular = glm::vec3(0.5f);
  m.shininess = 32.0f;
  return m;
}
Material ground_material() {
  Material m;
  m.ambient = glm::vec3(0.6f);
  m.diffuse = glm::vec3(0.6f);
  m.specular = glm::vec3(0.0f);
  m.shininess = 0.0f;
  return m;
}

void validate(SceneSpec& spec, const std::string&) {
  json_fields::require_known_fields(spec.generator_params, spec.source, "params", {"sphere_material", "ground_material"});
  if (spec.generator_params.contains("sphere_material"))
    json_fields::material(spec.generator_params.at("sphere_material"), spec.source, "params.sphere_material", sphere_material());
  if (spec.generator_params.contains("ground_material"))
    json_fields::material(spec.generator_params.at("ground_material"), spec.source, "params.ground_material", ground_material());
}

size_t estimate_bytes(const SceneSpec&, size_t triangles) {
  // CPU mesh (~0.5 vertex of 40 bytes and 12 index bytes per triangle), the unindexed upload staging
  // of both draw paths (3 vertices of 44 bytes; ~0.5 vertex and 12 index bytes), and the driver's copy.
  return triangles * (20 + 12 + 2 * (3 * 44 + 34)) + (1u << 20);
}

void build(const SceneSpec& spec, size_t triangles, Scene& scene) {
  SpheresTessellation t = choose_spheres_tessellation(triangles);
  Material sm = sphere_material(), gm = ground_material();
  if (spec.generator_params.contains("sphere_material"))
    sm = json_fields::material(spec.generator_params.at("sphere_material"), spec.source, "params.sphere_material", sm);
  if (spec.generator_params.contains("ground_material"))
    gm = json_fields::material(spec.generator_params.at("ground_material"), spec.source, "params.ground_material", gm);

  SceneObject ground;
  ground.name = "ground";
  ground.mesh = tessellate_ground(kGroundSide, t.ground_quads_per_side);
  ground.material = gm;
  ground.surface = AnalyticRectangle{glm::dvec3(0.0),     glm::dvec3(0, 1, 0), glm::dvec3(1, 0, 0),
                                     glm::dvec3(0, 0, 1), kGroundSide / 2.0,   kGroundSide / 2.0};
  ground.chart = ChartKind::Planar;
  scene.objects.push_back(std::move(ground));
  for (int iz = 0; iz < kGrid; ++iz)
    for (int ix = 0; ix < kGrid; ++ix) {
      glm::vec3 c((ix - 1) * kSpacing, kRadius, (iz - 1) * kSpacing);
      SceneObject s;
      s.name = "sphere" + std::to_string(iz * kGrid + ix);
      s.mesh = tessellate_sphere(c, kRadius, t.sphere_rings);
      s.material = sm;
      s.surface = AnalyticSphere{glm::dvec3(c), kRadius};
      s.chart = ChartKind::LatitudeLongitude;
      scene.objects.push_back(std::move(s));
    }
  // From above and in front: the whole grid and ground in view at 16:9.
  scene.camera.position = glm::vec3(0.0f, 7.5f, 10.0f);
  scene.camera.target = glm::vec3(0.0f, 0.0f, 0.4f);
  scene.camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
  scene.camera.fov_y_degrees = 45.0f;
  scene.camera.near_plane = 1.0f;
  scene.camera.far_plane = 40.0f;
}

size_t exact_triangles(const SceneSpec&, size_t requested) { return choose_spheres_tessellation(requested).total_triangles; }
}  // namespace

Generator make_spheres_generator() { return Generator{"spheres", validate, estimate_bytes, build, exact_triangles, false}; }

SpheresTessellation choose_spheres_tessellation(size_t target) {
  const double t = static_cast<double>(std::max<size_t>(target, 2));
  // Each sphere: R rings, S = 2R segments, S pole triangles at each end and 2S per inner band:
  // 2S(R-1) = 4R(R-1) triangles. Pick R for 90% of the budget, then the ground grid that brings the
  // total nearest the target (its share moves off 10% only at tiny budgets, where rings are coarse).
  const double per_sphere = 0.9 * t / (kGrid * kGrid);
  int rings = std::max(2, static_cast<int>(std::lround(0.5 + std::sqrt(0.25 + per_sphere / 4.0))));
  // Prefer the ring count nearest the 90% share; try its neighbours only if the ground cannot bring
  // the total within 5% (small budgets), so that the ground keeps its 10% wherever it can.
  auto best_ground = [&](int r) {
    double spheres = static_cast<double>(kGrid * kGrid) * 4.0 * r * (r - 1);
    double rest = std::max(2.0, t - spheres);
    int n0 = std::max(1, static_cast<int>(std::lround(std::sqrt(rest / 2.0))));
    SpheresTessellation b{r, n0, 0};
    double b_err = 1e300;
    for (int n = std::max(1, n0 - 1); n <= n0 + 1; ++n) {
      double total = spheres + 2.0 * n * n;
      if (std::abs(total - t) < b_err) b_err = std::abs(total - t), b = {r, n, static_cast<size_t>(total)};
    }
    return b;
  };
  SpheresTessellation best = best_ground(rings);
  if (std::abs(static_cast<double>(best.total_triangles) - t) > 0.05 * t)
    for (int r = std::max(2, rings - 1); r <= rings + 1; ++r) {
      SpheresTessellation c = best_ground(r);
      if (std::abs(static_cast<double>(c.total_triangles) - t) < std::abs(static_cast<double>(best.total_triangles) - t)) best = c;
    }
  return best;
}

}  // namespace shadebench
