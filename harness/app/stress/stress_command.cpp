#include "harness/app/stress/stress_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>

#include "harness/app/cli/parse.h"
#include "harness/app/run_folder/meta.h"
#include "harness/app/run_folder/run_lock.h"
#include "harness/app/stress/settings.h"
#include "harness/app/stress/stress_options.h"
#include "harness/core/atomic_file.h"
#include "harness/core/csv.h"
#include "harness/core/file_names.h"
#include "harness/core/folder.h"
#include "harness/core/image_io.h"
#include "harness/core/input_error.h"
#include "harness/core/reference/stress_reference.h"
#include "harness/gl/context.h"
#include "harness/gl/gl_info.h"
#include "scenes/generators.h"
#include "variants/scored_frame.h"

namespace shadebench {
namespace fs = std::filesystem;

std::string stress_usage() {
  return R"(usage: shadebench stress [options]
Renders each stress setting (docs/robustness.md) through every variant that applies and scores it
against the variant's own model in double precision: NaN and Inf pixels before any clamp, the error
relative to the reference's magnitude, and its bound (the float32 evaluation's error twice, plus the
GLSL precision table's and the rasteriser's allowances). Writes stress.csv, scenes/ (every setting as a
scene file), meshes/, images/ and meta.json into the output folder, and a table on stdout.
  --variants LIST   the variants (default: all registered but the approximations)
  --out DIR         a new or empty folder (default: results/stress-<UTC time>)
  --size N          N x N pixels (default 256; the suite's claims are made at 256 or more)
  --triangles N     the spheres' triangle budget (default 20000)
  --only LIST       only these settings (--list names them)
  --raster MODE     where the rasteriser may sample a pixel: snapped (within half a sub-pixel step of
                    GL_SUBPIXEL_BITS, as hardware snaps vertices), float (within 4 ULPs of its window
                    coordinates: rasterisers that interpolate unsnapped, as llvmpipe does), or auto
                    (default: float on a software rasteriser, snapped elsewhere)
  --list            print the settings and exit
Exit status: 0 every gated case finite and within its bound, 1 otherwise, 2 bad input.
)";
}

namespace {
ReferenceOptions model_options(VariantModel m) {
  switch (m) {
    case VariantModel::PerVertexLambert: return {LightingTerms::Lambert, true, true};
    case VariantModel::PerVertexBlinnPhong: return {LightingTerms::BlinnPhong, true, true};
    case VariantModel::PerPixelBlinnPhong: return {LightingTerms::BlinnPhong, false, true};
    case VariantModel::BakedPlusSpecular: return {LightingTerms::BlinnPhong, false, false};
    case VariantModel::Baked: break;
  }
  return {LightingTerms::Lambert, false, false};  // the baker's model, per pixel on the exact surfaces
}

const char* model_name(VariantModel m) {
  switch (m) {
    case VariantModel::PerVertexLambert: return "lambert per vertex";
    case VariantModel::PerVertexBlinnPhong: return "blinn-phong per vertex";
    case VariantModel::PerPixelBlinnPhong: return "blinn-phong per pixel";
    case VariantModel::BakedPlusSpecular: return "baked lambert + specular per pixel";
    case VariantModel::Baked: break;
  }
  return "baked lambert";
}

struct Score {
  size_t mismatch = 0, scored = 0, over = 0;               // over: pixels beyond their own per-pixel bound
  bool black = false;                                      // the model is 0 on every scored pixel, and so is the GPU
  double error = 0, f32 = 0, allowance = 0, sampling = 0;  // relative to the reference's RMS over the scored pixels
};

// Over the pixels where both show the same object (a differing object is a coverage mismatch) and
// the GPU's value is finite (count_non_finite counts the others, and they fail the case).
Score score(const ScoredFrame& gpu, const StressReference& ref) {
  Score s;
  double sum_ref = 0, sum_err = 0, sum_f32 = 0, sum_allow = 0, sum_sampling = 0;
  const size_t n = ref.ids.ids.size();
  for (size_t i = 0; i < n; ++i) {
    const float* px = &gpu.color.pixels[4 * i];
    bool finite = true;
    for (int c = 0; c < 3; ++c) finite = finite && std::isfinite(px[c]);
    if (gpu.ids.ids[i] != ref.ids.ids[i]) ++s.mismatch;
    if (!finite || gpu.ids.ids[i] != ref.ids.ids[i] || ref.ids.ids[i] == 0) continue;
    ++s.scored;
    bool over = false;
    for (int c = 0; c < 3; ++c) {
      const double r = ref.exact[3 * i + c], e = std::abs(px[c] - r), f = std::abs(ref.float32[3 * i + c] - r);
      sum_ref += r * r;
      sum_err += e * e;
      sum_f32 += f * f;
      sum_allow += ref.allowance[3 * i + c] * ref.allowance[3 * i + c];
      sum_sampling += ref.sampling[3 * i + c] * ref.sampling[3 * i + c];
      over = over || e > 2.0 * f + ref.allowance[3 * i + c] + ref.sampling[3 * i + c];
    }
    s.over += over;
  }
  if (sum_ref > 0) {
    s.error = std::sqrt(sum_err / sum_ref);
    s.f32 = std::sqrt(sum_f32 / sum_ref);
    s.allowance = std::sqrt(sum_allow / sum_ref);
    s.sampling = std::sqrt(sum_sampling / sum_ref);
  } else if (sum_err > 0) {  // a black truth: any light at all is infinitely wrong
    s.error = INFINITY;
  } else {
    s.black = true;  // nothing to weigh an error against: the case says so rather than pass
  }
  return s;
}

// The stress folder, new or empty, locked, with its three sub-folders (each by descriptor: folder.h).
struct StressFolder {
  std::shared_ptr<const Folder> top, scenes, meshes, images;
};
StressFolder prepare_out_dir(const std::string& dir) {
  std::error_code ec;
  if (fs::exists(fs::symlink_status(dir, ec)) && !(fs::is_directory(dir, ec) && fs::is_empty(dir, ec)))
    throw InputError("--out: '" + dir + "' exists and is not an empty folder (choose a new one)");
  StressFolder f;
  f.top = Folder::open(dir, Folder::Create::Yes);
  lock_run_folder(dir);
  if (f.top->names() != std::vector<std::string>{kLockFile}) throw InputError("--out: '" + dir + "' is not empty (choose a new one)");
  claim_run_folder(dir);
  f.scenes = f.top->sub("scenes", Folder::Create::Yes);
  f.meshes = f.top->sub("meshes", Folder::Create::Yes);
  f.images = f.top->sub("images", Folder::Create::Yes);
  return f;
}

// One row of stress.csv: a setting through one variant.
struct StressRow {
  const StressSetting* setting = nullptr;
  const VariantInfo* variant = nullptr;
  int size = 0;
  size_t triangles = 0, lights = 0;
  size_t nan = 0, inf = 0, reference_non_finite = 0;
  Score score;
  bool bounded = false, skipped = false;
  double bound = 0, ratio = 0;
  std::string status, note;
};

// stress.csv's columns, in order (docs/robustness.md): a data table.
const std::vector<CsvColumn<StressRow>>& stress_columns() {  // NOLINT(readability-function-size)
  using R = StressRow;
  auto scored = [](auto f) {  // empty for a skipped row
    return [f](const R& r) { return r.skipped ? std::string() : f(r); };
  };
  auto count = [](size_t v) { return std::to_string(v); };
  static const std::vector<CsvColumn<StressRow>> columns = {
      {"setting", [](const R& r) { return r.setting->name; }},
      {"parameter", [](const R& r) { return r.setting->parameter; }},
      {"value", [](const R& r) { return r.setting->value; }},
      {"variant", [](const R& r) { return r.variant->name; }},
      {"model", [](const R& r) { return std::string(model_name(r.variant->model)); }},
      {"camera_relative", [](const R& r) { return std::string(r.setting->camera_relative ? "1" : "0"); }},
      {"gated", [](const R& r) { return std::string(r.setting->camera_relative ? "1" : "0"); }},
      {"width", [](const R& r) { return std::to_string(r.size); }},
      {"height", [](const R& r) { return std::to_string(r.size); }},
      {"triangles", [](const R& r) { return std::to_string(r.triangles); }},
      {"lights", [](const R& r) { return std::to_string(r.lights); }},
      {"nan_pixels", scored([=](const R& r) { return count(r.nan); })},
      {"inf_pixels", scored([=](const R& r) { return count(r.inf); })},
      {"reference_non_finite", scored([=](const R& r) { return count(r.reference_non_finite); })},
      {"coverage_mismatch_pixels", scored([=](const R& r) { return count(r.score.mismatch); })},
      {"scored_pixels", scored([=](const R& r) { return count(r.score.scored); })},
      {"pixels_over_bound", scored([=](const R& r) { return count(r.score.over); })},
      {"rel_error", scored([](const R& r) { return format_number(r.score.error); })},
      {"rel_float32", scored([](const R& r) { return format_number(r.score.f32); })},
      {"rel_allowance", scored([](const R& r) { return format_number(r.score.allowance); })},
      {"rel_sampling", scored([](const R& r) { return format_number(r.score.sampling); })},
      {"bound", [](const R& r) { return r.bounded ? format_number(r.bound) : std::string(); }},
      {"ratio", [](const R& r) { return r.bounded ? format_number(r.ratio) : std::string(); }},
      {"status", [](const R& r) { return r.status; }},
      {"scene_file", [](const R& r) { return "scenes/" + r.setting->name + ".json"; }},
      {"note", [](const R& r) { return r.note; }},
  };
  return columns;
}

// The status a scored row gets, and why.
void judge_row(StressRow& r) {
  const Score& s = r.score;
  const bool finite = r.nan == 0 && r.inf == 0 && r.reference_non_finite == 0;
  if (s.scored == 0) {
    r.status = "fail", r.note = "no pixel where both show the same object: nothing to judge";
  } else if (!finite) {
    r.status = "fail", r.note = "non-finite pixels";
  } else if (!r.bounded) {
    r.status = "census";
    r.note = r.variant->approximation()
                 ? "an approximation of " + r.variant->exact_sibling + ": NaN/Inf census only (its error is its simplification)"
                 : "baked in double on the CPU: NaN/Inf census only (error against its model per pixel, unbounded: its resolution)";
  } else if (s.black) {
    r.status = "skipped", r.note = "the model is 0 on every pixel here (no term of it is lit): no error to judge";
  } else {
    r.status = r.ratio <= 1.0 ? "pass" : "fail";
  }
  // A world-space twin's error is reported, not gated; its NaN and Inf still fail the run.
  if (!r.setting->camera_relative && finite) {
    if (r.status == "fail") r.status = "info";
    r.note = "not gated: the world-space path, for comparison";
  }
}

// The suite, phase by phase: the settings and variants chosen, each setting written as a scene file and
// loaded back, each variant rendered and scored against its model's reference, and the folder written.
class StressRun {
 public:
  explicit StressRun(StressOptions opt) : opt_(std::move(opt)) {}

  int run() {
    choose();
    if (opt_.list) {
      for (const auto& s : settings_) std::cout << s.name << "\t" << s.parameter << "\t" << s.value << "\n";
      return 0;
    }
    context_ = create_context(Backend::Egl);  // ContextError: exit 2, nothing written
    info_ = query_gl_info();
    folder_ = prepare_out_dir(out_);
    set_precision();
    const auto t0 = std::chrono::steady_clock::now();
    std::printf("%-28s %-9s %5s %5s %10s %10s %7s  %s\n", "setting", "variant", "nan", "inf", "rel_error", "bound", "ratio", "status");
    for (StressSetting& st : settings_) run_setting(st);
    seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_folder();
    summarize();
    return failures_ ? 1 : 0;
  }

 private:
  void choose() {
    std::vector<StressSetting> all = stress_settings(opt_.triangles);
    for (const auto& name : opt_.only) {
      auto it = std::find_if(all.begin(), all.end(), [&](const StressSetting& s) { return s.name == name; });
      if (it == all.end()) throw InputError("--only: unknown setting '" + name + "' (shadebench stress --list names them)");
      settings_.push_back(*it);
    }
    if (opt_.only.empty() || opt_.list) settings_ = all;
    for (const auto& v : variant_registry())
      // By default every variant but the approximations, whose error is their simplification, not arithmetic.
      if (opt_.variants.empty() ? !v.approximation() : std::find(opt_.variants.begin(), opt_.variants.end(), v.name) != opt_.variants.end())
        variants_.push_back(&v);
    out_ = opt_.out.empty() ? "results/stress-" + utc_timestamp_compact() : opt_.out;
  }

  // auto: float on a software rasteriser (llvmpipe interpolates from unsnapped positions:
  // docs/robustness.md), snapped elsewhere.
  void set_precision() {
    float_raster_ = opt_.raster == "float" || (opt_.raster == "auto" && info_.software_rasteriser);
    precision_.raster = float_raster_ ? PrecisionModel::Raster::Float : PrecisionModel::Raster::Snapped;
    GLint subpixel_bits = 0;
    glGetIntegerv(GL_SUBPIXEL_BITS, &subpixel_bits);
    precision_.subpixel_bits = std::max(4, static_cast<int>(subpixel_bits));  // GL requires 4; fewer would be a driver bug
  }

  // Through the loader, as a user's file would go.
  void run_setting(StressSetting& st) {
    const std::string scene_file = (fs::path(out_) / "scenes" / (st.name + ".json")).string();
    if (!st.obj_name.empty()) {
      folder_.meshes->write(st.obj_name, st.obj_text);
      st.scene["params"]["file"] = "../meshes/" + st.obj_name;  // relative to the scene file: the folder can move
    }
    folder_.scenes->write(st.name + ".json", st.scene.dump(2) + "\n");
    const SceneSpec spec = load_scene_spec(scene_file);
    const Scene scene = build_scene(spec, spec.triangles.value_or(0));
    const std::vector<Light> lights = scene_lights(spec, static_cast<int>(spec.lights.value_or(1)), scene);
    std::map<int, StressReference> references;  // by model
    for (const VariantInfo* v : variants_) {
      StressRow row;
      row.setting = &st, row.variant = v, row.size = opt_.size, row.triangles = scene.triangle_count(), row.lights = lights.size();
      const std::string why = make_variant(*v)->unsupported_reason(scene, lights.size());
      if (!why.empty())
        row.skipped = true, row.status = "skipped", row.note = why;
      else
        score_variant(row, scene, lights, references);
      rows_.push_back(row);
    }
  }

  void score_variant(StressRow& row, const Scene& scene, const std::vector<Light>& lights, std::map<int, StressReference>& references) {
    const VariantInfo& v = *row.variant;
    auto ref = references.find(static_cast<int>(v.model));
    if (ref == references.end())
      ref = references
                .emplace(static_cast<int>(v.model),
                         render_stress_reference(scene, lights, opt_.size, opt_.size, model_options(v.model), precision_))
                .first;
    FrameOptions options;
    options.switches.camera_relative = row.setting->camera_relative;
    options.switches.cull_lights = false;  // culling drops what is below 1/255 in absolute terms; the suite measures relative error
    const ScoredFrame gpu = render_scored_frame(v, scene, lights, opt_.size, opt_.size, options);
    save_png_srgb(gpu.color, folder_.images->fd_path(row.setting->name + "-" + v.name + ".png"));
    row.score = score(gpu, ref->second);
    const NonFiniteCount census = count_non_finite(gpu.color);  // as run counts them
    row.nan = census.nan_pixels, row.inf = census.inf_pixels, row.reference_non_finite = ref->second.non_finite;
    row.bounded = !v.bakes() && !v.approximation();
    row.bound = 2.0 * row.score.f32 + row.score.allowance + row.score.sampling;
    row.ratio = row.bound > 0 ? row.score.error / row.bound : (row.score.error == 0 ? 0.0 : INFINITY);
    judge_row(row);
    failures_ += row.status == "fail";
    if (v.model == VariantModel::PerPixelBlinnPhong) pixel_error_[row.setting->name] = row.score.error;
    char bound_text[32] = "-", ratio_text[32] = "-";
    if (row.bounded)
      std::snprintf(bound_text, sizeof bound_text, "%.3g", row.bound), std::snprintf(ratio_text, sizeof ratio_text, "%.3g", row.ratio);
    std::printf("%-28s %-9s %5zu %5zu %10.3g %10s %7s  %s\n", row.setting->name.c_str(), v.name.c_str(), row.nan, row.inf, row.score.error,
                bound_text, ratio_text, row.status.c_str());
    std::fflush(stdout);
  }

  void write_folder() const {
    CsvTable table;
    table.header = csv_header(stress_columns());
    for (const StressRow& r : rows_) table.rows.push_back(csv_row(stress_columns(), r));
    folder_.top->write("stress.csv", to_csv(table));
    nlohmann::json meta = environment_json(info_);
    meta["date"] = utc_timestamp_iso();
    meta["command"] = "stress";
    meta["options"] = {{"size", opt_.size}, {"triangles", opt_.triangles}, {"variants", opt_.variants}, {"only", opt_.only}};
    meta["precision"] = {{"subpixel_bits", precision_.subpixel_bits},
                         {"varying_ulps", precision_.varying_ulps},
                         {"raster", float_raster_ ? "float" : "snapped"},
                         {"raster_option", opt_.raster},
                         {"sample_shift_px", precision_.sample_shift_px(opt_.size, opt_.size)}};
    meta["seconds"] = seconds_;
    folder_.top->write("meta.json", meta.dump(2) + "\n");
  }

  void summarize() {
    for (const char* d : {"1e3", "1e5", "1e7"}) {
      const std::string rel = std::string("offset-") + d, world = rel + "-world";
      if (pixel_error_.count(rel) && pixel_error_.count(world) && pixel_error_[rel] > 0)
        std::printf("camera-relative positions, offset %s: pixel error %.3g with, %.3g without (%.3gx)\n", d, pixel_error_[rel],
                    pixel_error_[world], pixel_error_[world] / pixel_error_[rel]);
    }
    std::printf("%zu cases, %zu failed, in %.1f s\nstress folder: %s\n", rows_.size(), failures_, seconds_,
                fs::absolute(out_).lexically_normal().string().c_str());
  }

  const StressOptions opt_;
  std::vector<StressSetting> settings_;
  std::vector<const VariantInfo*> variants_;
  std::string out_;
  StressFolder folder_;
  std::unique_ptr<GlContext> context_;
  GlInfo info_;
  PrecisionModel precision_;
  bool float_raster_ = false;
  std::vector<StressRow> rows_;
  size_t failures_ = 0;
  std::map<std::string, double> pixel_error_;  // setting -> the pixel variant's error, for the camera-relative summary
  double seconds_ = 0;
};
}  // namespace

int run_stress(const std::vector<std::string>& args) { return StressRun(parse_stress_options(args)).run(); }

}  // namespace shadebench
