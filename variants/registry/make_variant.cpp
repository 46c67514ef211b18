// A catalogue row (variants/catalog.h) made into its class: one switch over the kinds, not one entry
// per variant.
#include "variants/common/matched_phong.h"
#include "variants/common/program_variant.h"
#include "variants/lightmap/lightmap_variant.h"
#include "variants/variant.h"

namespace shadebench {

std::unique_ptr<Variant> make_variant(const VariantInfo& info) {
  switch (info.kind) {
    case VariantKind::Program: return std::make_unique<ProgramVariant>(info.program);
    case VariantKind::MatchedPhong: return std::make_unique<MatchedPhongVariant>(info.program);
    case VariantKind::Lightmap: return make_lightmap_variant();
    case VariantKind::LightmapSpec: return make_lightmap_spec_variant();
  }
  return nullptr;
}

}  // namespace shadebench
