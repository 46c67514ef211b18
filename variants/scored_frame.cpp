#include "variants/scored_frame.h"

#include <stdexcept>

#include "harness/gl/gl_info.h"
#include "harness/gl/render_target.h"

namespace shadebench {

ScoredFrame render_scored_frame(const VariantInfo& info, const Scene& scene, const std::vector<Light>& lights, int width,
                                int height, const RenderSwitches& sw) {
  const glm::dvec3 origin = frame_origin(scene, sw.camera_relative);
  GpuGeometry geometry(scene, sw.draw_path, origin);
  GpuLights gpu_lights(lights, origin);
  SceneGpu gpu{scene, lights, geometry, gpu_lights, view_projection(scene.camera, width, height, origin), origin,
               sw.all_guards, sw.specialization, nullptr, sw.cull_lights, sw.frustum_cull, nullptr,
               sw.lightmap_density, sw.lightmap_float32};
  auto variant = info.make();
  ScoredFrame out;
  variant->prepare(gpu, out.stats);
  RenderTarget target(width, height, ColorFormat::Rgba32f, true);
  const float black[4] = {0, 0, 0, 1};
  target.bind();
  target.clear(black);
  variant->draw(Pass::Scored, 0);
  glFinish();
  const std::string err = gl_errors();
  if (!err.empty()) throw std::runtime_error("GL error rendering " + info.name + ": " + err);
  out.color = target.read_color();
  out.ids = target.read_ids();
  return out;
}

}  // namespace shadebench
