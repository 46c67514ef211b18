#include "harness/core/reference/reference_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>

#include "harness/core/parallel.h"
#include "harness/core/reference/scene_caster.h"
#include "scenes/scene_key.h"

namespace shadebench {
namespace {
constexpr uint32_t kReferenceVersion = 5;  // bump when the reference's output changes: invalidates caches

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
  ContentHash h;
  h.add(kReferenceVersion).add(options.terms).add(options.per_vertex).add(options.mesh_surfaces).add(width).add(height).add(spp);
  SceneKeyParts parts;  // everything it shades; the meshes where it casts them
  parts.meshes = options.mesh_surfaces || options.per_vertex;
  add_scene(h, scene, lights, parts);
  return h.value();
}

}  // namespace shadebench
