// Every variant, one row each, as data (no GL: variants/catalog.h). A variant that is one program over
// the scene is a ProgramSpec here (its shaders in variants/NAME/); one that needs more (a bake, its own
// material block) is a kind with a class of its own (variants/registry/make_variant.cpp). An approximation is its exact sibling's shaders
// plus one define (docs/design.md, Approximations).
#include "variants/catalog.h"

namespace shadebench {

namespace {
const ProgramSpec kSimple{"variants/simple/simple.vert", "variants/common/interpolated_color.frag"};
const ProgramSpec kVertex{"variants/vertex/vertex.vert", "variants/common/interpolated_color.frag"};
const ProgramSpec kPixel{"variants/pixel/pixel.vert", "variants/pixel/pixel.frag"};
// Two varyings per light (its direction and its vector) beside the normal, position, uv and object.
const ProgramSpec kLecture{
    "variants/lecture/lecture.vert", "variants/lecture/lecture.frag", kUsePosition | kUseNormal | kUseObject, {}, 2.0, 4};

struct Make {  // how a row is made: its kind and, for a program, its spec
  VariantKind kind;
  ProgramSpec spec;
};
Make program(ProgramSpec spec) { return {VariantKind::Program, std::move(spec)}; }
// `sibling` with one define: the lecture's simplification that the define names.
ProgramSpec with_define(ProgramSpec sibling, const char* define) {
  sibling.defines.push_back({define, "1"});
  return sibling;
}
Make matched_phong(const ProgramSpec& sibling) { return {VariantKind::MatchedPhong, with_define(sibling, "SPECULAR_PHONG")}; }
const Make kLightmap{VariantKind::Lightmap, {}}, kLightmapSpec{VariantKind::LightmapSpec, {}};
VariantInfo exact(const char* name, VariantModel model, Make make, const char* summary) {
  VariantInfo v;
  v.name = name, v.summary = summary, v.model = model, v.kind = make.kind, v.program = std::move(make.spec);
  return v;
}
VariantInfo approximation(const char* name, const char* sibling, VariantModel model, Make make, const char* summary) {
  VariantInfo v = exact(name, model, std::move(make), summary);
  v.exact_sibling = sibling;
  return v;
}
// Four interpolated distances to a varying vector.
ProgramSpec interpolated_distance() {
  ProgramSpec spec = with_define(kPixel, "INTERPOLATED_DISTANCE");
  spec.varyings_per_light = 0.25, spec.fixed_varyings = 4;
  return spec;
}
}  // namespace

const std::vector<VariantInfo>& variant_registry() {
  using M = VariantModel;
  static const std::vector<VariantInfo> registry = {
      exact("simple", M::PerVertexLambert, program(kSimple), "ambient + attenuated Lambert diffuse per vertex, no specular"),
      exact("vertex", M::PerVertexBlinnPhong, program(kVertex),
            "Blinn-Phong per vertex (Gouraud), exact local viewer and distance at each vertex"),
      exact("pixel", M::PerPixelBlinnPhong, program(kPixel), "Blinn-Phong per fragment, exact H and distance at each fragment"),
      exact("lightmap", M::Baked, kLightmap, "baked ambient + attenuated diffuse, bilinear lookup times the albedo"),
      exact("lightmap-spec", M::BakedPlusSpecular, kLightmapSpec,
            "the lightmap plus per-pixel Blinn-Phong specular from the same lights, unshadowed"),
      // The lecture's approximations, one change each from an exact sibling.
      approximation("vertex-phong", "vertex", M::PerVertexBlinnPhong, program(with_define(kVertex, "SPECULAR_PHONG")),
                    "vertex with Phong's R.E instead of N.H, at the same exponent"),
      approximation("pixel-phong", "pixel", M::PerPixelBlinnPhong, program(with_define(kPixel, "SPECULAR_PHONG")),
                    "pixel with Phong's R.E instead of N.H, at the same exponent"),
      approximation("pixel-infinite-viewer", "pixel", M::PerPixelBlinnPhong, program(with_define(kPixel, "INFINITE_VIEWER")),
                    "pixel with E the constant view axis (the fixed-function half vector's viewer)"),
      approximation("pixel-no-renormalize", "pixel", M::PerPixelBlinnPhong, program(with_define(kPixel, "NO_RENORMALIZE")),
                    "pixel with the interpolated normal not renormalised"),
      approximation("pixel-ungated-specular", "pixel", M::PerPixelBlinnPhong, program(with_define(kPixel, "UNGATED_SPECULAR")),
                    "pixel with specular where N.L <= 0 too (the lecture's pixel shader)"),
      approximation("vertex-phong-matched", "vertex", M::PerVertexBlinnPhong, matched_phong(kVertex),
                    "vertex-phong at the Phong exponent matched to each Blinn-Phong exponent (a measured search)"),
      approximation("pixel-phong-matched", "pixel", M::PerPixelBlinnPhong, matched_phong(kPixel),
                    "pixel-phong at the Phong exponent matched to each Blinn-Phong exponent (a measured search)"),
      approximation("pixel-interpolated-distance", "pixel", M::PerPixelBlinnPhong, program(interpolated_distance()),
                    "pixel with each light's distance interpolated from the vertices"),
      approximation("flat", "pixel", M::PerPixelBlinnPhong, program(with_define(kPixel, "FLAT_NORMALS")), "pixel with one normal per face"),
      approximation("lecture", "pixel", M::PerPixelBlinnPhong, program(kLecture),
                    "the lecture's pixel shader pair ported as it is: fixed-function half vector, ungated specular, interpolated light "
                    "vector"),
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
