#include "variants/scored_frame.h"

#include <stdexcept>

#include "harness/gl/gl_info.h"
#include "harness/gl/render_target.h"

namespace shadebench {

ScoredFrame render_scored_frame(const VariantInfo& info, const Scene& scene, const std::vector<Light>& lights, int width, int height,
                                const FrameOptions& options) {
  GpuGeometry geometry(scene, options.draw_path, frame_origin(scene, options.switches.camera_relative));
  GpuLights gpu_lights(lights, geometry.frame_origin());
  SceneGpu gpu(scene, lights, geometry, gpu_lights, Size{width, height}, options.switches, options.choices);
  gpu.timed_pass = false;  // the scored frame alone: no timed program to compile
  auto variant = make_variant(info);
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
