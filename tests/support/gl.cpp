#include "tests/support/gl.h"

#include <memory>
#include <stdexcept>

#include "variants/scored_frame.h"

namespace shadebench::test {

GlContext& egl() {
  static std::unique_ptr<GlContext> context = create_context(Backend::Egl);
  context->make_current();
  return *context;
}

ImageRgbaF render_variant(const std::string& name, const Scene& scene, const std::vector<Light>& lights, int size,
                          Specialization specialization) {
  egl();
  const VariantInfo* info = find_variant(name);
  if (!info) throw std::runtime_error("no variant " + name);
  FrameOptions sw;
  sw.choices.specialization = specialization;
  return render_scored_frame(*info, scene, lights, size, size, sw).color;
}

}  // namespace shadebench::test
