#include "tests/support/gl.h"

#include <memory>
#include <stdexcept>

#include "harness/gl/gpu_scene.h"
#include "variants/variant.h"

namespace shadebench::test {

GlContext& egl() {
  static std::unique_ptr<GlContext> context = create_context(Backend::Egl);
  context->make_current();
  return *context;
}

ImageRgbaF render_variant(const std::string& name, const Scene& scene, const std::vector<Light>& lights, int size) {
  egl();
  const VariantInfo* info = find_variant(name);
  if (!info) throw std::runtime_error("no variant " + name);
  const glm::dvec3 origin = frame_origin(scene, true);
  GpuGeometry geometry(scene, DrawPath::Arrays, origin);
  GpuLights gpu_lights(lights, origin);
  SceneGpu gpu{scene, lights, geometry, gpu_lights, view_projection(scene.camera, size, size, origin), origin};
  auto variant = info->make();
  PrepareStats stats;
  variant->prepare(gpu, stats);
  RenderTarget target(size, size, ColorFormat::Rgba32f, true);
  const float black[4] = {0, 0, 0, 1};
  target.bind();
  target.clear(black);
  variant->draw(Pass::Scored, 0);
  glFinish();
  if (glGetError() != GL_NO_ERROR) throw std::runtime_error("GL error rendering " + name);
  return target.read_color();
}

}  // namespace shadebench::test
