#include "harness/app/sweep/scoring.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "harness/core/file_names.h"
#include "harness/core/heatmap.h"
#include "harness/core/image_io.h"
#include "harness/gl/gl_info.h"

namespace shadebench {
namespace fs = std::filesystem;

ReferenceProvider::Reference ReferenceProvider::get(const Scene& scene, const std::vector<Light>& lights, Size size) {
  const uint64_t key = reference_key(scene, lights, size.width, size.height, spp_);
  auto it = memory_.find(key);
  if (it != memory_.end()) return {it->second, true, 0.0};
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<ReferenceImage> img = cache_.load(key, size.width, size.height);
  const bool cached = img.has_value();
  if (!img) {
    img = render_reference(scene, lights, size.width, size.height, spp_);
    try {
      cache_.store(key, *img);
    } catch (const std::exception& e) {
      std::cerr << "shadebench: warning: " << e.what() << " (the reference is not cached)\n";
    }
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  auto shared = std::make_shared<const ReferenceImage>(std::move(*img));
  memory_.emplace(key, shared);
  return {shared, cached, ms};
}

ScoredImages score_case(const PlannedCase& c, const PreparedCase& prepared, const RenderTarget& target, const Scene& scene,
                        ReferenceProvider* references, const std::string& images_dir, CaseResult& result) {
  const float background[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  target.bind();
  target.clear(background);
  prepared.variant->draw(Pass::Scored, 0);
  glFinish();
  const std::string err = gl_errors();
  if (!err.empty()) throw std::runtime_error("GL error in the scored frame: " + err);
  ScoredImages out{target.read_color(), target.read_ids(), nullptr};
  const ImageRgbaF& color = out.color;
  const ImageIds& ids = out.ids;
  const NonFiniteCount nf = count_non_finite(color);
  result.nan_pixels = nf.nan_pixels;
  result.inf_pixels = nf.inf_pixels;
  result.coverage = coverage_of(ids);
  // The lights evaluated per covered pixel: each pixel's object and the lights its program reads.
  const auto& per_object = prepared.stats.lights_per_object;
  double shaded = 0.0;
  size_t covered = 0;
  for (int32_t id : ids.ids)
    if (id > 0 && static_cast<size_t>(id) <= per_object.size()) shaded += per_object[static_cast<size_t>(id - 1)], ++covered;
  if (covered) result.lights_shaded_avg = shaded / static_cast<double>(covered);
  const std::string base = path_inside(images_dir, c.id);  // the plan made ids plain; checked again where they become paths
  save_png_srgb(color, base + ".png");
  save_exr(color, base + ".exr");
  save_ids_exr(ids, base + ".ids.exr");
  if (!references) return out;
  const ReferenceProvider::Reference ref = references->get(scene, prepared.lights, c.size);
  result.error = compare_images(color, ids, ref.image->color, ref.image->ids);
  result.reference_ms = ref.ms;
  result.reference_cached = ref.cached;
  result.ref_spp = static_cast<size_t>(references->spp());
  save_png_srgb(ref.image->color, base + ".ref.png");
  save_exr(ref.image->color, base + ".ref.exr");
  save_ids_exr(ref.image->ids, base + ".ref.ids.exr");
  save_error_heatmap(color, ref.image->color, base + ".heat.png");
  out.reference = ref.image;
  return out;
}

void score_against_sibling(const std::string& id, const ScoredImages& approximation, const ImageRgbaF& sibling,
                           const std::string& images_dir, CaseResult& result) {
  const ImageRgbaF& color = approximation.color;
  if (!approximation.reference || sibling.width != color.width || sibling.height != color.height) return;
  const ReferenceImage& ref = *approximation.reference;
  const SiblingDifference d = sibling_difference(color, sibling, ref.color, interior_mask(approximation.ids, ref.ids), 1.0 / 255.0);
  result.sibling_differ_share = d.differ_share;
  result.sibling_error_grew_share = d.error_grew_share;
  save_error_heatmap(color, sibling, path_inside(images_dir, id) + ".sibling.heat.png");
}

}  // namespace shadebench
