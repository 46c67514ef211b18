#include "harness/app/sweep/work_bounds.h"

#include <cstdio>

#include "harness/core/input_error.h"
#include "variants/lightmap/atlas.h"

namespace shadebench {
namespace {
std::string sci(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

void check_folded(const PlannedCase& c, const SceneSpec& spec, const SceneProbe& probe) {
  if (c.specialization != "constant" || c.lights + probe.objects <= kMaxFoldedValues) return;
  throw InputError("--specialize: constant on scene '" + spec.name + "' folds " + std::to_string(c.lights) + " lights and " +
                   std::to_string(probe.objects) + " objects into one program, more than the " + std::to_string(kMaxFoldedValues) +
                   " a folded program may hold together (its compile time grows with both); use uniform there");
}

void check_bake(const PlannedCase& c, const SceneSpec& spec, const SceneProbe& probe) {
  if (c.lightmap_density <= 0.0 || !probe.scene) return;
  const double texels = atlas_texels_lower_bound(*probe.scene, c.lightmap_density);
  const std::string where = "--lightmap-density: " + sci(c.lightmap_density) + " on scene '" + spec.name + "' (" + spec.source + ")";
  if (texels > kMaxLightmapTexels)
    throw InputError(where + " needs at least " + sci(texels) + " lightmap texels, more than the " + sci(kMaxLightmapTexels) +
                     " (one 4096^2 page) a bake may make; lower the density, or the scene's size (placement.scale)");
  if (texels * static_cast<double>(c.lights) > kMaxBakeTexelLights)
    throw InputError(where + " bakes at least " + sci(texels) + " texels x " + std::to_string(c.lights) + " lights, more than the " +
                     sci(kMaxBakeTexelLights) + " texel-lights a bake may take; lower the density or --lights");
}

void check_reference(const PlannedCase& c, size_t spp) {
  const double samples = static_cast<double>(c.size.width) * c.size.height * static_cast<double>(spp * spp);
  if (samples * static_cast<double>(c.lights) <= kMaxReferenceSampleLights) return;
  throw InputError("--ref-spp: " + std::to_string(spp) + " (" + std::to_string(spp * spp) + " samples a pixel) at " +
                   std::to_string(c.size.width) + "x" + std::to_string(c.size.height) + " under " + std::to_string(c.lights) +
                   " lights is " + sci(samples * static_cast<double>(c.lights)) + " sample-lights for one reference, more than the " +
                   sci(kMaxReferenceSampleLights) + " a reference may take; lower --ref-spp, --size or --lights, or --no-error");
}
}  // namespace

void check_work_bounds(const SweepConfig& config, const SweepPlan& plan, const std::vector<SceneProbe>& probes) {
  for (const PlannedCase& c : plan.cases) {
    check_folded(c, plan.scenes[c.scene], probes[c.scene]);
    check_bake(c, plan.scenes[c.scene], probes[c.scene]);
    if (config.score) check_reference(c, config.ref_spp);
  }
}

}  // namespace shadebench
