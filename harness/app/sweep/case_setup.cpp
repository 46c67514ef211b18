#include "harness/app/sweep/case_setup.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "harness/gl/frame_loop.h"
#include "harness/gl/gl_info.h"
#include "scenes/generators.h"

namespace shadebench {

RenderTargets::RenderTargets(const std::vector<Size>& sizes, ColorFormat timed_format) {
  for (const Size& s : sizes)
    targets_.emplace(s, std::make_pair(std::make_unique<RenderTarget>(s.width, s.height, timed_format, false),
                                       std::make_unique<RenderTarget>(s.width, s.height, ColorFormat::Rgba32f, true)));
}

std::string CaseSetup::unsupported_reason(const PlannedCase& c) {
  return make_variant(*find_variant(c.variant))->unsupported_reason(geometry_.scene(c), c.lights);
}

std::unique_ptr<PreparedCase> CaseSetup::prepare_on(const PlannedCase& c, DrawPath path) {
  const Scene& scene = geometry_.scene(c);
  auto owned = std::make_unique<PreparedCase>();
  PreparedCase& p = *owned;
  p.lights = scene_lights(plan_.scenes[c.scene], static_cast<int>(c.lights), scene);
  p.geometry = &geometry_.upload(c, path);
  p.gpu_lights = std::make_unique<GpuLights>(p.lights, p.geometry->frame_origin());
  CaseChoices choices;
  choices.specialization = c.specialization == "constant" ? Specialization::Constant : Specialization::Uniform;
  if (c.lightmap_density > 0) choices.lightmap_density = c.lightmap_density;
  p.scene_gpu = std::make_unique<SceneGpu>(scene, p.lights, *p.geometry, *p.gpu_lights, c.size, plan_.switches, choices);
  p.scene_gpu->programs = plan_.switches.program_cache ? &programs_ : nullptr;
  p.scene_gpu->timed_pass = plan_.timed;
  p.scene_gpu->bakes = &bakes_;
  p.variant = make_variant(*find_variant(c.variant));
  p.variant->prepare(*p.scene_gpu, p.stats);
  const std::string err = gl_errors();
  if (!err.empty()) throw std::runtime_error("GL error while preparing: " + err);
  return owned;
}

// Warm-up frames on each path, then alternating pairs of frames until both have had enough; the
// faster median wins. Short probes picked different paths in two runs of one build where the paths are
// close (docs/history.md), so the probe is interleaved and at least 4 pairs long.
DrawPath CaseSetup::probe(const PlannedCase& c, const PreparedCase& a, const PreparedCase& e, CaseResult& result) {
  constexpr uint32_t kMinPairs = 4, kMaxPairs = 12;
  constexpr double kProbeMs = 250.0;  // per path, beyond the minimum pairs
  const RenderTarget& target = targets_.timed(c.size);
  std::vector<FrameTime> ta, te;
  uint32_t fa = 0, fe = 0;
  double ms_a = 0, ms_e = 0;
  const auto epoch = std::chrono::steady_clock::now();
  for (uint32_t k = 1; k <= kMaxPairs; ++k) {
    const FrameBudget b{k == 1 ? 2u : 0u, 2, 0.0, 2, 1e18};
    ms_a += measure_frames(
        target, [&](int f) { a.variant->draw(Pass::Timed, f); }, ClockKind::Wall, b, fa, ta, epoch);
    ms_e += measure_frames(
        target, [&](int f) { e.variant->draw(Pass::Timed, f); }, ClockKind::Wall, b, fe, te, epoch);
    if (k >= kMinPairs && std::max(ms_a, ms_e) > kProbeMs) break;
  }
  auto median = [](std::vector<FrameTime> t) {
    std::sort(t.begin(), t.end(), [](const FrameTime& x, const FrameTime& y) { return x.ms < y.ms; });
    return t[t.size() / 2].ms;
  };
  const double ma = median(ta), me = median(te);
  char note[128];
  std::snprintf(note, sizeof note, "draw auto: arrays %.3g ms, elements %.3g ms (%zu-frame probe each)", ma, me, ta.size());
  result.note = note;
  return ma <= me ? DrawPath::Arrays : DrawPath::Elements;
}

std::unique_ptr<PreparedCase> CaseSetup::prepare(const PlannedCase& c, DrawChoice draw, CaseResult& result) {
  std::unique_ptr<PreparedCase> owned;
  double compile_ms = 0.0;  // what the case paid, on both paths when it probed them
  size_t programs = 0, from_cache = 0;
  auto count = [&](const PreparedCase& p) {
    compile_ms += p.stats.compile_ms, programs += p.stats.programs, from_cache += p.stats.programs_from_cache;
  };
  if (draw == DrawChoice::Auto) {
    auto a = prepare_on(c, DrawPath::Arrays), e = prepare_on(c, DrawPath::Elements);
    count(*a), count(*e);
    // The bake is the first preparation's (the second loads it from the run's cache): what the case paid.
    e->stats.bake_ms = a->stats.bake_ms, e->stats.bake_cache = a->stats.bake_cache;
    e->stats.bake_note = a->stats.bake_note;
    owned = probe(c, *a, *e, result) == DrawPath::Arrays ? std::move(a) : std::move(e);
  } else {
    owned = prepare_on(c, draw == DrawChoice::Elements ? DrawPath::Elements : DrawPath::Arrays);
    count(*owned);
  }
  auto add_note = [&](const std::string& n) { result.note += (result.note.empty() ? "" : "; ") + n; };
  if (!owned->stats.bake_note.empty()) add_note(owned->stats.bake_note);
  if (!owned->stats.variant_note.empty()) add_note(owned->stats.variant_note);
  if (!owned->stats.draw_note.empty()) add_note(owned->stats.draw_note);
  if (programs > 0 && from_cache == programs)
    add_note("programs from the program cache");
  else if (from_cache > 0)
    add_note(std::to_string(from_cache) + " of " + std::to_string(programs) + " programs from the program cache");
  const PreparedCase& p = *owned;
  result.draw_path = to_string(p.geometry->path());
  result.compile_ms = compile_ms;
  result.upload_ms = p.geometry->upload_ms() + p.gpu_lights->upload_ms() + p.stats.upload_ms;
  if (p.stats.bake_ms >= 0) result.bake_ms = p.stats.bake_ms;
  result.bake_cache = p.stats.bake_cache;
  if (p.stats.atlas_utilization >= 0) result.atlas_utilization = p.stats.atlas_utilization;
  if (p.stats.lightmap_texels) result.lightmap_texels = p.stats.lightmap_texels;
  result.texture_bytes = p.stats.texture_bytes + p.geometry->texture_bytes();  // the variant's and the scene's albedo
  result.geometry_bytes = p.geometry->bytes() + p.stats.geometry_bytes;
  result.guards = p.stats.guards;
  return owned;
}

std::unique_ptr<PreparedCase> CaseSetup::restore(const PlannedCase& c, const CaseResult& result) {
  return prepare_on(c, parse_draw_path(result.draw_path));
}

}  // namespace shadebench
