#include "harness/core/reference/reference_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

#include "harness/core/parallel.h"
#include "harness/core/reference/mesh_caster.h"

namespace shadebench {
namespace {
constexpr uint32_t kReferenceVersion = 1;  // bump when the reference's output changes: invalidates caches

struct Hit {
  double t = std::numeric_limits<double>::infinity();
  int object = -1;
  glm::dvec3 p, n;
  glm::dvec2 uv{0.0};  // the albedo texture coordinate at the hit
};

struct CameraRays {
  glm::dvec3 origin, right, up, forward;
  double tan_half_fov, aspect;
  int width, height;
  // Direction through image point (x, y) in pixels, y down from the top row.
  glm::dvec3 direction(double x, double y) const {
    double ndc_x = 2.0 * x / width - 1.0, ndc_y = 1.0 - 2.0 * y / height;
    return glm::normalize(right * (ndc_x * tan_half_fov * aspect) + up * (ndc_y * tan_half_fov) + forward);
  }
};

CameraRays camera_rays(const Camera& c, int width, int height) {
  CameraRays r;
  r.origin = glm::dvec3(c.position);
  r.forward = glm::normalize(glm::dvec3(c.target) - r.origin);
  r.right = glm::normalize(glm::cross(r.forward, glm::dvec3(c.up)));  // as glm::lookAt builds the view
  r.up = glm::cross(r.right, r.forward);
  r.tan_half_fov = std::tan(glm::radians(static_cast<double>(c.fov_y_degrees)) / 2.0);
  r.aspect = static_cast<double>(width) / height;
  r.width = width;
  r.height = height;
  return r;
}

void intersect_sphere(const AnalyticSphere& s, const glm::dvec3& o, const glm::dvec3& d, int object, Hit& hit) {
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

void intersect_rectangle(const AnalyticRectangle& r, bool cull, const glm::dvec3& o, const glm::dvec3& d, int object,
                         Hit& hit) {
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
  hit.uv = glm::dvec2((glm::dot(q, r.axis_u) / r.half_u + 1.0) / 2.0, (glm::dot(q, r.axis_v) / r.half_v + 1.0) / 2.0);
}

class SceneCaster {
 public:
  SceneCaster(const Scene& scene) : scene_(scene) {
    bool any_mesh = false;
    for (const auto& o : scene.objects) any_mesh = any_mesh || std::holds_alternative<NoAnalyticSurface>(o.surface);
    if (any_mesh) meshes_ = std::make_unique<MeshCaster>(scene);
  }
  Hit cast(const glm::dvec3& o, const glm::dvec3& d) const {
    Hit hit;
    for (size_t i = 0; i < scene_.objects.size(); ++i) {
      const auto& s = scene_.objects[i].surface;
      if (const auto* sphere = std::get_if<AnalyticSphere>(&s)) intersect_sphere(*sphere, o, d, static_cast<int>(i), hit);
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
      }
    }
    return hit;
  }

 private:
  const Scene& scene_;
  std::unique_ptr<MeshCaster> meshes_;
};

void hash_bytes(uint64_t& h, const void* data, size_t n) {  // FNV-1a, 64 bit
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
}
template <class T>
void hash_value(uint64_t& h, const T& v) {
  hash_bytes(h, &v, sizeof v);
}
}  // namespace

glm::dvec3 shade_exact(const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& eye, const Material& m,
                       const glm::dvec3& global_ambient, const std::vector<Light>& lights, const glm::dvec3& albedo) {
  const glm::dvec3 ma = glm::dvec3(m.ambient) * albedo, md = glm::dvec3(m.diffuse) * albedo, ms(m.specular);
  const double s = m.shininess;
  const glm::dvec3 e = glm::normalize(eye - p);
  glm::dvec3 c = global_ambient * ma;
  for (const Light& light : lights) {
    glm::dvec3 l;
    double att = 1.0;
    if (light.type == Light::Type::Point) {
      glm::dvec3 v = glm::dvec3(light.position) - p;
      double d = glm::length(v);
      l = v / d;
      att = 1.0 / (light.attenuation.x + light.attenuation.y * d + light.attenuation.z * d * d);
    } else {
      l = glm::normalize(glm::dvec3(light.position));
    }
    double n_dot_l = glm::dot(n, l);
    glm::dvec3 lit = glm::dvec3(light.ambient) * ma;
    if (n_dot_l > 0.0) {
      glm::dvec3 h = glm::normalize(l + e);
      double spec = s == 0.0 ? 1.0 : std::pow(std::max(glm::dot(n, h), 0.0), s);
      lit += glm::dvec3(light.diffuse) * md * n_dot_l + glm::dvec3(light.specular) * ms * spec;
    }
    c += att * lit;
  }
  return c;
}

ReferenceImage render_reference(const Scene& scene, const std::vector<Light>& lights, int width, int height, int spp) {
  ReferenceImage out;
  out.color.width = out.ids.width = width;
  out.color.height = out.ids.height = height;
  out.color.pixels.assign(static_cast<size_t>(width) * height * 4, 0.0f);
  out.ids.ids.assign(static_cast<size_t>(width) * height, 0);
  const CameraRays rays = camera_rays(scene.camera, width, height);
  const SceneCaster caster(scene);
  const glm::dvec3 g(scene.global_ambient);
  parallel_rows(height, [&](int j) {
        for (int i = 0; i < width; ++i) {
          glm::dvec3 sum(0.0);
          int centre_object = -1;
          for (int sy = 0; sy < spp; ++sy)
            for (int sx = 0; sx < spp; ++sx) {
              glm::dvec3 d = rays.direction(i + (sx + 0.5) / spp, j + (sy + 0.5) / spp);
              Hit hit = caster.cast(rays.origin, d);
              if (spp == 1) centre_object = hit.object;
              if (hit.object >= 0) {
                const Material& m = scene.objects[hit.object].material;
                glm::dvec3 albedo(1.0);
                if (scene.albedo && !m.albedo_path.empty()) albedo = scene.albedo->sample_linear(hit.uv.x, hit.uv.y);
                sum += shade_exact(hit.p, hit.n, rays.origin, m, g, lights, albedo);
              }
            }
          sum /= static_cast<double>(spp * spp);
          float* px = &out.color.pixels[(static_cast<size_t>(j) * width + i) * 4];
          px[0] = static_cast<float>(sum.x);
          px[1] = static_cast<float>(sum.y);
          px[2] = static_cast<float>(sum.z);
          px[3] = 1.0f;
          // The id map samples the pixel centre, as the GL id attachment does.
          if (spp != 1) centre_object = caster.cast(rays.origin, rays.direction(i + 0.5, j + 0.5)).object;
          out.ids.ids[static_cast<size_t>(j) * width + i] = centre_object + 1;
        }
  });
  return out;
}

uint64_t reference_key(const Scene& scene, const std::vector<Light>& lights, int width, int height, int spp) {
  uint64_t h = 0xcbf29ce484222325ull;
  hash_value(h, kReferenceVersion);
  hash_value(h, width);
  hash_value(h, height);
  hash_value(h, spp);
  hash_value(h, scene.cull_back_faces);
  hash_value(h, scene.global_ambient);
  const Camera& c = scene.camera;
  for (const auto& v : {c.position, c.target, c.up}) hash_value(h, v);
  hash_value(h, c.fov_y_degrees);
  if (scene.albedo) hash_bytes(h, scene.albedo->srgb8.data(), scene.albedo->srgb8.size());
  for (const Light& l : lights) {
    hash_value(h, l.type);
    for (const auto& v : {l.position, l.attenuation, l.ambient, l.diffuse, l.specular}) hash_value(h, v);
  }
  for (const auto& o : scene.objects) {
    const Material& m = o.material;
    for (const auto& v : {m.ambient, m.diffuse, m.specular}) hash_value(h, v);
    hash_value(h, m.shininess);
    hash_bytes(h, m.albedo_path.data(), m.albedo_path.size());
    hash_value(h, o.surface.index());
    if (const auto* s = std::get_if<AnalyticSphere>(&o.surface)) {
      hash_value(h, s->center);
      hash_value(h, s->radius);
    } else if (const auto* r = std::get_if<AnalyticRectangle>(&o.surface)) {
      for (const auto& v : {r->center, r->normal, r->axis_u, r->axis_v}) hash_value(h, v);
      hash_value(h, r->half_u);
      hash_value(h, r->half_v);
    } else {  // the mesh itself is the surface
      hash_bytes(h, o.mesh.positions.data(), o.mesh.positions.size() * sizeof(glm::vec3));
      hash_bytes(h, o.mesh.normals.data(), o.mesh.normals.size() * sizeof(glm::vec3));
      hash_bytes(h, o.mesh.indices.data(), o.mesh.indices.size() * sizeof(uint32_t));
    }
  }
  return h;
}

}  // namespace shadebench
