// Adding a variant: a folder variants/<name>/ with its shaders and class, and one line here.
#include "variants/variant.h"

namespace shadebench {

std::unique_ptr<Variant> make_simple_variant();
std::unique_ptr<Variant> make_vertex_variant();
std::unique_ptr<Variant> make_pixel_variant();
std::unique_ptr<Variant> make_lightmap_variant();
std::unique_ptr<Variant> make_lightmap_spec_variant();

const std::vector<VariantInfo>& variant_registry() {
  static const std::vector<VariantInfo> registry = {
      {"simple", "ambient + attenuated Lambert diffuse per vertex, no specular", make_simple_variant,
       VariantModel::PerVertexLambert},
      {"vertex", "Blinn-Phong per vertex (Gouraud), exact local viewer and distance at each vertex", make_vertex_variant,
       VariantModel::PerVertexBlinnPhong},
      {"pixel", "Blinn-Phong per fragment, exact H and distance at each fragment", make_pixel_variant,
       VariantModel::PerPixelBlinnPhong},
      {"lightmap", "baked ambient + attenuated diffuse, bilinear lookup times the albedo", make_lightmap_variant,
       VariantModel::Baked},
      {"lightmap-spec", "the lightmap plus per-pixel Blinn-Phong specular from the same lights, unshadowed",
       make_lightmap_spec_variant, VariantModel::BakedPlusSpecular},
  };
  return registry;
}

const VariantInfo* find_variant(const std::string& name) {
  for (const auto& v : variant_registry())
    if (v.name == name) return &v;
  return nullptr;
}

}  // namespace shadebench
