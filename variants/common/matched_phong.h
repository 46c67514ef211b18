#pragma once
// The matched Phong variants: Phong's R.E at the exponent that matches each material's Blinn-Phong
// highlight (harness/core/phong_match.h: a measured search, once per shininess value), drawn with the
// shaders of vertex-phong or pixel-phong and a material block of their own.
#include <cstdio>
#include <map>

#include "harness/core/phong_match.h"
#include "variants/common/program_variant.h"

namespace shadebench {

class MatchedPhongVariant : public ProgramVariant {
 public:
  using ProgramVariant::ProgramVariant;

 protected:
  std::vector<float> specular_exponents(const Scene& scene, PrepareStats& stats) const override {
    std::vector<float> exponents;
    std::map<float, float> chosen;
    for (const SceneObject& o : scene.objects) {
      const float s = o.material.shininess;
      auto it = chosen.find(s);
      if (it == chosen.end()) {
        const PhongMatch m = match_phong_exponent(s);
        it = chosen.emplace(s, static_cast<float>(m.exponent)).first;
        if (m.at_range_end) {
          char warn[96];
          std::snprintf(warn, sizeof warn, "the match for s %.4g is at the end of the searched range; ", s);
          stats.variant_note += warn;
        }
      }
      exponents.push_back(it->second);
    }
    std::string note = "Phong exponent";
    for (const auto& [s, p] : chosen) {
      char part[64];
      std::snprintf(part, sizeof part, " %.4g for s %.4g,", p, s);
      note += part;
    }
    note.back() = ' ';
    stats.variant_note += note + "(matched)";
    return exponents;
  }
};

}  // namespace shadebench
