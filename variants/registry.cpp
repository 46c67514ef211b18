// Adding a variant: a folder variants/<name>/ with its shaders and class, and one line here.
#include "variants/variant.h"

namespace shadebench {

std::unique_ptr<Variant> make_simple_variant();
std::unique_ptr<Variant> make_vertex_variant();
std::unique_ptr<Variant> make_pixel_variant();
std::unique_ptr<Variant> make_lightmap_variant();
std::unique_ptr<Variant> make_lightmap_spec_variant();
std::unique_ptr<Variant> make_vertex_phong_variant();
std::unique_ptr<Variant> make_pixel_phong_variant();
std::unique_ptr<Variant> make_pixel_infinite_viewer_variant();
std::unique_ptr<Variant> make_pixel_no_renormalize_variant();
std::unique_ptr<Variant> make_pixel_ungated_specular_variant();
std::unique_ptr<Variant> make_flat_variant();
std::unique_ptr<Variant> make_vertex_phong_matched_variant();
std::unique_ptr<Variant> make_pixel_phong_matched_variant();
std::unique_ptr<Variant> make_pixel_interpolated_distance_variant();
std::unique_ptr<Variant> make_lecture_variant();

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
      // The lecture's approximations, one change each from an exact sibling (docs/design.md, Approximations).
      {"vertex-phong", "vertex with Phong's R.E instead of N.H, at the same exponent", make_vertex_phong_variant,
       VariantModel::PerVertexBlinnPhong, "vertex"},
      {"pixel-phong", "pixel with Phong's R.E instead of N.H, at the same exponent", make_pixel_phong_variant,
       VariantModel::PerPixelBlinnPhong, "pixel"},
      {"pixel-infinite-viewer", "pixel with E the constant view axis (the fixed-function half vector's viewer)",
       make_pixel_infinite_viewer_variant, VariantModel::PerPixelBlinnPhong, "pixel"},
      {"pixel-no-renormalize", "pixel with the interpolated normal not renormalised", make_pixel_no_renormalize_variant,
       VariantModel::PerPixelBlinnPhong, "pixel"},
      {"pixel-ungated-specular", "pixel with specular where N.L <= 0 too (the lecture's pixel shader)",
       make_pixel_ungated_specular_variant, VariantModel::PerPixelBlinnPhong, "pixel"},
      {"vertex-phong-matched", "vertex-phong at the Phong exponent matched to each Blinn-Phong exponent (a measured search)",
       make_vertex_phong_matched_variant, VariantModel::PerVertexBlinnPhong, "vertex"},
      {"pixel-phong-matched", "pixel-phong at the Phong exponent matched to each Blinn-Phong exponent (a measured search)",
       make_pixel_phong_matched_variant, VariantModel::PerPixelBlinnPhong, "pixel"},
      {"pixel-interpolated-distance", "pixel with each light's distance interpolated from the vertices",
       make_pixel_interpolated_distance_variant, VariantModel::PerPixelBlinnPhong, "pixel"},
      {"flat", "pixel with one normal per face", make_flat_variant, VariantModel::PerPixelBlinnPhong, "pixel"},
      {"lecture", "the lecture's pixel shader pair ported as it is: fixed-function half vector, ungated specular, interpolated light vector",
       make_lecture_variant, VariantModel::PerPixelBlinnPhong, "pixel"},
  };
  return registry;
}

std::vector<std::string> approximations_group() {
  std::vector<std::string> names = {"vertex", "pixel"};
  for (const auto& v : variant_registry())
    if (v.approximation()) names.push_back(v.name);
  return names;
}

const VariantInfo* find_variant(const std::string& name) {
  for (const auto& v : variant_registry())
    if (v.name == name) return &v;
  return nullptr;
}

}  // namespace shadebench
