// lecture: the lecture's per-pixel shader pair ported with its math unchanged, over N lights
// (lecture.vert, lecture.frag); sibling `pixel`, whose exact model removes its faults.
#include "variants/common/program_variant.h"

namespace shadebench {
namespace {
class LectureVariant : public ProgramVariant {
 public:
  LectureVariant()
      : ProgramVariant("variants/lecture/lecture.vert", "variants/lecture/lecture.frag", kUsePosition | kUseNormal | kUseObject) {}
  // Two vectors per light (its direction and its vector), beside the normal, position, texture
  // coordinates and object index.
  std::string unsupported_reason(const Scene&, size_t lights) const override { return varying_budget_reason(lights, 2.0, 4); }
};
}  // namespace

std::unique_ptr<Variant> make_lecture_variant() { return std::make_unique<LectureVariant>(); }
}  // namespace shadebench
