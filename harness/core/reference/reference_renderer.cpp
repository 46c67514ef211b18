#include "harness/core/reference/reference_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>

#include "harness/core/parallel.h"
#include "harness/core/reference/scene_caster.h"

namespace shadebench {
namespace {
constexpr uint32_t kReferenceVersion = 4;  // bump when the reference's output changes: invalidates caches

void hash_bytes(uint64_t& h, const void* data, size_t n) {  // FNV-1a, 64 bit
  const unsigned char* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
}
template <class T>
void hash_value(uint64_t& h, const T& v) {
  hash_bytes(h, &v, sizeof v);
}
}  // namespace

glm::dvec3 shade_exact(const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& eye, const Material& m, const glm::dvec3& global_ambient,
                       const std::vector<Light>& lights, const glm::dvec3& albedo, double min_light_distance) {
  // In the eye's frame, as everything else is evaluated.
  const glm::dvec3 pf = p - eye;
  return shade_model<double>(pf, n, glm::normalize(-pf), m, global_ambient, frame_lights<double>(lights, eye), min_light_distance,
                             LightingTerms::BlinnPhong, albedo);
}

glm::dvec3 reference_color(const Scene& scene, const SurfaceHit& hit, const glm::dvec3& eye, const std::vector<FrameLight<double>>& lights,
                           const ReferenceOptions& options, const unsigned char* lit) {
  const SceneObject& o = scene.objects[hit.object];
  const Material& m = o.material;
  const glm::dvec3 g(scene.global_ambient);
  if (options.per_vertex) {
    if (hit.triangle < 0) throw std::logic_error("per-vertex reference needs mesh surfaces");
    if (scene.albedo_layer(m) >= 0) throw std::logic_error("per-vertex reference with an albedo texture");
    glm::dvec3 c(0.0);
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = o.mesh.indices[3 * static_cast<size_t>(hit.triangle) + k];
      const glm::dvec3 pv = o.origin + glm::dvec3(o.mesh.positions[v]) - eye;
      const glm::dvec3 nv = glm::normalize(glm::dvec3(o.mesh.normals[v]));
      c += hit.barycentric[k] * shade_model<double>(pv, nv, glm::normalize(-pv), m, g, lights, scene.min_light_distance, options.terms);
    }
    return c;
  }
  glm::dvec3 albedo(1.0);
  if (const int layer = scene.albedo_layer(m); layer >= 0)
    albedo = scene.albedo[static_cast<size_t>(layer)]->sample_linear(hit.uv.x, hit.uv.y);
  const glm::dvec3 pf = hit.p - eye;
  return shade_model<double>(pf, hit.n, glm::normalize(-pf), m, g, lights, scene.min_light_distance, options.terms, albedo, lit);
}

ReferenceImage render_reference(const Scene& scene, const std::vector<Light>& lights, int width, int height, int spp,
                                const ReferenceOptions& options) {
  ReferenceImage out;
  out.color.width = out.ids.width = width;
  out.color.height = out.ids.height = height;
  out.color.pixels.assign(static_cast<size_t>(width) * height * 4, 0.0f);
  out.ids.ids.assign(static_cast<size_t>(width) * height, 0);
  const CameraRays rays(scene.camera, width, height);
  const SceneCaster caster(scene, options.mesh_surfaces || options.per_vertex);
  const auto frame = frame_lights<double>(lights, rays.origin);
  if (scene.shadows && options.per_vertex) throw std::logic_error("per-vertex reference with shadows");
  parallel_rows(height, [&](int j) {
    std::vector<unsigned char> lit(lights.size(), 1);
    for (int i = 0; i < width; ++i) {
      glm::dvec3 sum(0.0);
      int centre_object = -1;
      for (int sy = 0; sy < spp; ++sy)
        for (int sx = 0; sx < spp; ++sx) {
          glm::dvec3 d = rays.direction(i + (sx + 0.5) / spp, j + (sy + 0.5) / spp);
          SurfaceHit hit = caster.cast(rays.origin, d);
          if (spp == 1) centre_object = hit.object;
          if (hit.object < 0) continue;
          if (scene.shadows) shadow_rays(caster, scene, lights, hit.p, hit.n, lit.data());
          sum += reference_color(scene, hit, rays.origin, frame, options, scene.shadows ? lit.data() : nullptr);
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

uint64_t reference_key(const Scene& scene, const std::vector<Light>& lights, int width, int height, int spp,
                       const ReferenceOptions& options) {
  uint64_t h = 0xcbf29ce484222325ull;
  hash_value(h, kReferenceVersion);
  hash_value(h, options.terms);
  hash_value(h, options.per_vertex);
  hash_value(h, options.mesh_surfaces);
  hash_value(h, scene.min_light_distance);
  hash_value(h, width);
  hash_value(h, height);
  hash_value(h, spp);
  hash_value(h, scene.cull_back_faces);
  hash_value(h, scene.shadows);
  hash_value(h, scene.global_ambient);
  const Camera& c = scene.camera;
  for (const auto& v : {c.position, c.target, c.up}) hash_value(h, v);
  hash_value(h, c.fov_y_degrees);
  for (const auto& a : scene.albedo) {
    hash_value(h, a->width), hash_value(h, a->height);
    hash_bytes(h, a->srgb8.data(), a->srgb8.size());
  }
  for (const Light& l : lights) {
    hash_value(h, l.type);
    hash_value(h, l.position);
    for (const auto& v : {l.attenuation, l.ambient, l.diffuse, l.specular}) hash_value(h, v);
    hash_value(h, l.range);
  }
  for (const auto& o : scene.objects) {
    hash_value(h, o.origin);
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
      hash_value(h, r->albedo_scale);
    }
    if (std::holds_alternative<NoAnalyticSurface>(o.surface) || options.mesh_surfaces || options.per_vertex) {
      // the mesh itself is the surface
      hash_bytes(h, o.mesh.positions.data(), o.mesh.positions.size() * sizeof(glm::vec3));
      hash_bytes(h, o.mesh.normals.data(), o.mesh.normals.size() * sizeof(glm::vec3));
      hash_bytes(h, o.mesh.indices.data(), o.mesh.indices.size() * sizeof(uint32_t));
      if (scene.albedo_layer(m) >= 0) hash_bytes(h, o.mesh.uvs.data(), o.mesh.uvs.size() * sizeof(glm::vec2));
    }
  }
  return h;
}

}  // namespace shadebench
