#pragma once
// Every variant as data: its name, the model it evaluates, its exact sibling, and how it is made (a
// program's files and defines, or one of the classes that need more). No GL: the options, the plan,
// the stress suite's choice and the argument fuzzer read the variants from here; make_variant
// (variants/variant.h) builds one.
#include <cstddef>
#include <string>
#include <vector>

#include "harness/core/gl_choices.h"

namespace shadebench {

// Which model a variant evaluates on the GPU, so that the stress suite can score it against the same
// model in double precision (docs/robustness.md). Baked: the GPU only filters what the CPU computed.
// BakedPlusSpecular: the bake plus per-pixel Blinn-Phong specular (lightmap-spec).
enum class VariantModel { PerVertexLambert, PerVertexBlinnPhong, PerPixelBlinnPhong, Baked, BakedPlusSpecular };

// What a program variant draws with: its shader files, the attributes they read, its own defines (an
// approximation's one change from its exact sibling) and, for shaders that pass varyings per light, how
// many (a case past GL_MAX_VARYING_VECTORS is skipped).
struct ProgramSpec {
  std::string vert, frag;
  unsigned attributes = kUsePosition | kUseNormal | kUseObject;
  ShaderDefines defines = {};
  double varyings_per_light = 0.0;  // 0: the shaders pass none per light
  size_t fixed_varyings = 0;
};

// The class that draws a variant: one program over the scene (ProgramSpec), the same with matched
// Phong exponents, or a lightmap's bake (alone, or with per-pixel specular).
enum class VariantKind { Program, MatchedPhong, Lightmap, LightmapSpec };

struct VariantInfo {
  std::string name;
  std::string summary;
  VariantModel model = VariantModel::PerPixelBlinnPhong;
  VariantKind kind = VariantKind::Program;
  ProgramSpec program;  // Program and MatchedPhong
  // An approximation's exact sibling (`pixel`, `vertex`): the same variant with one of the lecture's
  // simplifications (docs/design.md, Approximations); empty for the exact variants.
  std::string exact_sibling;
  bool approximation() const { return !exact_sibling.empty(); }
  // Whether the program reads lights, so that --specialize means something for it (else `n/a`).
  bool reads_lights() const { return model != VariantModel::Baked; }
  // Whether it bakes a lightmap, so that --lightmap-density means something for it.
  bool bakes() const { return model == VariantModel::Baked || model == VariantModel::BakedPlusSpecular; }
};
const std::vector<VariantInfo>& variant_registry();
// `--variants approximations`: every approximation beside its exact siblings (vertex, pixel).
constexpr const char* kApproximationsGroup = "approximations";
std::vector<std::string> approximations_group();
const VariantInfo* find_variant(const std::string& name);

}  // namespace shadebench
