#include "harness/core/reference/scene_caster.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scenes/scene_spec.h"

namespace shadebench {
namespace {
void intersect_sphere(const AnalyticSphere& s, const glm::dvec3& o, const glm::dvec3& d, int object, SurfaceHit& hit) {
  glm::dvec3 oc = o - s.center;
  double b = glm::dot(d, oc), c = glm::dot(oc, oc) - s.radius * s.radius;
  double disc = b * b - c;
  if (disc < 0.0) return;
  double t = -b - std::sqrt(disc);  // the near side: GL culls the far (back-facing) side
  if (t <= 0.0 || t >= hit.t) return;
  hit.t = t;
  hit.object = object;
  hit.p = o + t * d;
  hit.n = (hit.p - s.center) / s.radius;
  // The latitude-longitude parametrisation of scenes/tessellate.cpp: u = phi / 2 pi, v = theta / pi.
  const double pi = 3.14159265358979323846;
  double phi = std::atan2(hit.n.z, hit.n.x);
  hit.uv = glm::dvec2((phi < 0 ? phi + 2 * pi : phi) / (2 * pi), std::acos(std::clamp(hit.n.y, -1.0, 1.0)) / pi);
}

void intersect_rectangle(const AnalyticRectangle& r, bool cull, const glm::dvec3& o, const glm::dvec3& d, int object, SurfaceHit& hit) {
  double denom = glm::dot(d, r.normal);
  if (denom == 0.0 || (cull && denom > 0.0)) return;  // seen from behind: culled, as in GL
  double t = glm::dot(r.center - o, r.normal) / denom;
  if (t <= 0.0 || t >= hit.t) return;
  glm::dvec3 p = o + t * d, q = p - r.center;
  if (std::abs(glm::dot(q, r.axis_u)) > r.half_u || std::abs(glm::dot(q, r.axis_v)) > r.half_v) return;
  hit.t = t;
  hit.object = object;
  hit.p = p;
  hit.n = r.normal;
  hit.uv = glm::dvec2((glm::dot(q, r.axis_u) / r.half_u + 1.0) / 2.0, (glm::dot(q, r.axis_v) / r.half_v + 1.0) / 2.0) * r.albedo_scale;
}
bool sphere_blocks(const AnalyticSphere& s, const glm::dvec3& o, const glm::dvec3& d, double t_min, double t_max) {
  glm::dvec3 oc = o - s.center;
  double b = glm::dot(d, oc), c = glm::dot(oc, oc) - s.radius * s.radius;
  double disc = b * b - c;
  if (disc < 0.0) return false;
  const double r = std::sqrt(disc);
  for (double t : {-b - r, -b + r})
    if (t > t_min && t < t_max) return true;
  return false;
}

bool rectangle_blocks(const AnalyticRectangle& r, const glm::dvec3& o, const glm::dvec3& d, double t_min, double t_max) {
  double denom = glm::dot(d, r.normal);
  if (denom == 0.0) return false;
  double t = glm::dot(r.center - o, r.normal) / denom;
  if (t <= t_min || t >= t_max) return false;
  glm::dvec3 q = o + t * d - r.center;
  return std::abs(glm::dot(q, r.axis_u)) <= r.half_u && std::abs(glm::dot(q, r.axis_v)) <= r.half_v;
}
}  // namespace

CameraRays::CameraRays(const Camera& c, int w, int h) {
  origin = c.position;
  forward = glm::normalize(c.target - origin);
  right = glm::normalize(glm::cross(forward, c.up));  // as glm::lookAt builds the view
  up = glm::cross(right, forward);
  tan_half_fov = std::tan(glm::radians(static_cast<double>(c.fov_y_degrees)) / 2.0);
  aspect = static_cast<double>(w) / h;
  width = w;
  height = h;
}

glm::dvec3 CameraRays::direction(double x, double y) const {
  double ndc_x = 2.0 * x / width - 1.0, ndc_y = 1.0 - 2.0 * y / height;
  return glm::normalize(right * (ndc_x * tan_half_fov * aspect) + up * (ndc_y * tan_half_fov) + forward);
}

SceneCaster::SceneCaster(const Scene& scene, bool mesh_surfaces) : scene_(scene), mesh_surfaces_(mesh_surfaces) {
  bool any_mesh = mesh_surfaces;
  for (const auto& o : scene.objects) any_mesh = any_mesh || std::holds_alternative<NoAnalyticSurface>(o.surface);
  // The meshes are intersected in the eye's frame, where float keeps the precision a distant scene loses.
  if (any_mesh) meshes_ = std::make_unique<MeshCaster>(scene, scene.camera.position, mesh_surfaces);
}

SurfaceHit SceneCaster::cast(const glm::dvec3& o, const glm::dvec3& d) const {
  SurfaceHit hit;
  if (!mesh_surfaces_)
    for (size_t i = 0; i < scene_.objects.size(); ++i) {
      const auto& s = scene_.objects[i].surface;
      if (const auto* sphere = std::get_if<AnalyticSphere>(&s))
        intersect_sphere(*sphere, o, d, static_cast<int>(i), hit);
      else if (const auto* rect = std::get_if<AnalyticRectangle>(&s))
        intersect_rectangle(*rect, scene_.cull_back_faces, o, d, static_cast<int>(i), hit);
    }
  if (meshes_) {
    MeshHit m = meshes_->cast(o, d, hit.t);
    if (m.object >= 0) {
      hit.t = m.t;
      hit.object = m.object;
      hit.p = m.p;
      hit.n = m.n;
      hit.uv = m.uv;
      hit.triangle = m.triangle;
      hit.barycentric = m.barycentric;
    }
  }
  return hit;
}

bool SceneCaster::occluded(const glm::dvec3& o, const glm::dvec3& d, double t_min, double t_max) const {
  if (!mesh_surfaces_)
    for (const auto& object : scene_.objects) {
      if (const auto* sphere = std::get_if<AnalyticSphere>(&object.surface)) {
        if (sphere_blocks(*sphere, o, d, t_min, t_max)) return true;
      } else if (const auto* rect = std::get_if<AnalyticRectangle>(&object.surface)) {
        if (rectangle_blocks(*rect, o, d, t_min, t_max)) return true;
      }
    }
  return meshes_ && t_max > t_min && meshes_->cast(o + t_min * d, d, t_max - t_min).object >= 0;
}

void shadow_rays(const SceneCaster& caster, const Scene& scene, const std::vector<Light>& lights, const glm::dvec3& p, const glm::dvec3& n,
                 unsigned char* lit) {
  const double bias = kShadowBiasFraction / kMinLightDistanceFraction * scene.min_light_distance;
  const glm::dvec3 from = p + bias * n;
  for (size_t k = 0; k < lights.size(); ++k) {
    const Light& l = lights[k];
    glm::dvec3 d = l.type == Light::Type::Point ? l.position - from : glm::normalize(l.position);
    double t_max = std::numeric_limits<double>::infinity();
    if (l.type == Light::Type::Point) {
      const double len = glm::length(d);
      if (len <= bias) {  // a light on the surface: nothing lies between
        lit[k] = 1;
        continue;
      }
      d /= len;
      t_max = len - bias;
    }
    lit[k] = caster.occluded(from, d, bias, t_max) ? 0 : 1;
  }
}

}  // namespace shadebench
