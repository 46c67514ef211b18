#pragma once
// A case's scored frame: frame 0 rendered into RGBA32F with object ids outside the timed loop, its
// NaN/Inf census (before anything clamps) and coverage, its images, and its error against the
// reference.
#include <map>
#include <memory>
#include <string>

#include "harness/app/records/case_result.h"
#include "harness/app/sweep/case_setup.h"
#include "harness/core/reference/reference_cache.h"

namespace shadebench {

// One reference per scene configuration: from memory, else the disk cache, else rendered (and cached).
class ReferenceProvider {
 public:
  ReferenceProvider(std::string cache_dir, int spp) : cache_(std::move(cache_dir)), spp_(spp) {}
  struct Reference {
    std::shared_ptr<const ReferenceImage> image;
    bool cached = false;  // from memory or the disk cache
    double ms = 0;        // what getting it took
  };
  Reference get(const Scene& scene, const std::vector<Light>& lights, Size size);
  int spp() const { return spp_; }

 private:
  ReferenceCache cache_;
  int spp_;
  std::map<uint64_t, std::shared_ptr<const ReferenceImage>> memory_;
};

// What a scored case leaves for an approximation's comparison with its exact sibling.
struct ScoredImages {
  ImageRgbaF color;
  ImageIds ids;
  std::shared_ptr<const ReferenceImage> reference;  // null without references (--no-error)
};

// Renders and saves the scored frame into `images_dir` and fills result's census (and, with a
// reference provider, its error). Throws std::runtime_error.
ScoredImages score_case(const PlannedCase& c, const PreparedCase& prepared, const RenderTarget& target, const Scene& scene,
                        ReferenceProvider* references, const std::string& images_dir, CaseResult& result);

// An approximation against its exact sibling's scored frame (docs/design.md, Approximations): fills
// result's sibling shares and writes images/ID.sibling.heat.png. Nothing without a reference, or where
// the frames' sizes differ.
void score_against_sibling(const std::string& id, const ScoredImages& approximation, const ImageRgbaF& sibling,
                           const std::string& images_dir, CaseResult& result);

}  // namespace shadebench
