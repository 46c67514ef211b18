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
#include "harness/core/atomic_file.h"
#include "harness/core/csv.h"
#include "harness/core/file_names.h"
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
struct StressOptions {
  std::vector<std::string> variants, only;
  std::string out;
  int size = 256;
  size_t triangles = 20000;
  bool list = false;
  std::string raster = "auto";
};

StressOptions parse_options(const std::vector<std::string>& args) {
  StressOptions o;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw InputError(a + ": missing value");
      return args[++i];
    };
    if (a == "--variants")
      o.variants = parse_name_list(a, value());
    else if (a == "--out")
      o.out = value();
    else if (a == "--size") {
      const size_t n = parse_count(a, value());
      if (n < 16 || n > 4096) throw InputError("--size: " + std::to_string(n) + " is out of range [16, 4096]");
      o.size = static_cast<int>(n);
    } else if (a == "--triangles") {
      o.triangles = parse_count(a, value());
      if (o.triangles < 100 || o.triangles > 2000000)
        throw InputError("--triangles: " + std::to_string(o.triangles) + " is out of range [100, 2000000]");
    } else if (a == "--only")
      o.only = parse_name_list(a, value());
    else if (a == "--list")
      o.list = true;
    else if (a == "--raster") {
      o.raster = value();
      if (o.raster != "auto" && o.raster != "float" && o.raster != "snapped")
        throw InputError("--raster: unknown rasteriser allowance '" + o.raster + "' (known: auto, snapped, float)");
    } else
      throw InputError("stress: unknown option '" + a + "' (see shadebench stress --help)");
  }
  for (const auto& v : o.variants)
    if (!find_variant(v)) throw InputError("--variants: unknown variant '" + v + "'");
  return o;
}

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

void prepare_out_dir(const std::string& dir) {
  if (fs::exists(dir) && !(fs::is_directory(dir) && fs::is_empty(dir)))
    throw InputError("--out: '" + dir + "' exists and is not an empty folder (choose a new one)");
  std::error_code ec;
  for (const char* sub : {"scenes", "meshes", "images"}) fs::create_directories(fs::path(dir) / sub, ec);
  if (ec) throw InputError("--out: cannot create '" + dir + "': " + ec.message());
  lock_run_folder(dir);
}
}  // namespace

int run_stress(const std::vector<std::string>& args) {
  const StressOptions opt = parse_options(args);
  std::vector<StressSetting> settings = stress_settings(opt.triangles);
  if (opt.list) {
    for (const auto& s : settings) std::cout << s.name << "\t" << s.parameter << "\t" << s.value << "\n";
    return 0;
  }
  if (!opt.only.empty()) {
    std::vector<StressSetting> chosen;
    for (const auto& name : opt.only) {
      auto it = std::find_if(settings.begin(), settings.end(), [&](const StressSetting& s) { return s.name == name; });
      if (it == settings.end()) throw InputError("--only: unknown setting '" + name + "' (shadebench stress --list names them)");
      chosen.push_back(*it);
    }
    settings = chosen;
  }
  std::vector<const VariantInfo*> variants;
  for (const auto& v : variant_registry())
    // By default every variant but the approximations, whose error is their simplification, not arithmetic.
    if (opt.variants.empty() ? !v.approximation() : std::find(opt.variants.begin(), opt.variants.end(), v.name) != opt.variants.end())
      variants.push_back(&v);
  const std::string out = opt.out.empty() ? "results/stress-" + utc_timestamp_compact() : opt.out;

  auto context = create_context(Backend::Egl);  // ContextError: exit 2, nothing written
  const GlInfo info = query_gl_info();
  prepare_out_dir(out);
  PrecisionModel precision;
  // auto: float on a software rasteriser (llvmpipe interpolates from unsnapped positions: docs/robustness.md),
  // snapped elsewhere.
  const bool float_raster = opt.raster == "float" || (opt.raster == "auto" && info.software_rasteriser);
  precision.raster = float_raster ? PrecisionModel::Raster::Float : PrecisionModel::Raster::Snapped;
  GLint subpixel_bits = 0;
  glGetIntegerv(GL_SUBPIXEL_BITS, &subpixel_bits);
  precision.subpixel_bits = std::max(4, static_cast<int>(subpixel_bits));  // GL requires 4; fewer would be a driver bug

  CsvTable table;
  table.header = {"setting",
                  "parameter",
                  "value",
                  "variant",
                  "model",
                  "camera_relative",
                  "gated",
                  "width",
                  "height",
                  "triangles",
                  "lights",
                  "nan_pixels",
                  "inf_pixels",
                  "reference_non_finite",
                  "coverage_mismatch_pixels",
                  "scored_pixels",
                  "pixels_over_bound",
                  "rel_error",
                  "rel_float32",
                  "rel_allowance",
                  "rel_sampling",
                  "bound",
                  "ratio",
                  "status",
                  "scene_file",
                  "note"};
  const auto t0 = std::chrono::steady_clock::now();
  size_t failures = 0;
  std::map<std::string, double> pixel_error;  // setting -> the pixel variant's error, for the camera-relative summary
  std::printf("%-28s %-9s %5s %5s %10s %10s %7s  %s\n", "setting", "variant", "nan", "inf", "rel_error", "bound", "ratio", "status");
  for (StressSetting& st : settings) {
    const std::string scene_file = (fs::path(out) / "scenes" / (st.name + ".json")).string();
    if (!st.obj_name.empty()) {
      const std::string obj = path_inside((fs::path(out) / "meshes").string(), st.obj_name);
      write_file_atomic(obj, st.obj_text);
      st.scene["params"]["file"] = "../meshes/" + st.obj_name;  // relative to the scene file: the folder can move
    }
    write_file_atomic(path_inside((fs::path(out) / "scenes").string(), st.name + ".json"), st.scene.dump(2) + "\n");
    const SceneSpec spec = load_scene_spec(scene_file);  // through the loader, as a user's file would go
    const Scene scene = build_scene(spec, spec.triangles.value_or(0));
    const std::vector<Light> lights = scene_lights(spec, static_cast<int>(spec.lights.value_or(1)), scene);
    std::map<int, StressReference> references;  // by model
    for (const VariantInfo* v : variants) {
      std::vector<std::string> row = {st.name,
                                      st.parameter,
                                      st.value,
                                      v->name,
                                      model_name(v->model),
                                      st.camera_relative ? "1" : "0",
                                      st.camera_relative ? "1" : "0",
                                      std::to_string(opt.size),
                                      std::to_string(opt.size),
                                      std::to_string(scene.triangle_count()),
                                      std::to_string(lights.size())};
      const std::string why = v->make()->unsupported_reason(scene, lights.size());
      if (!why.empty()) {
        row.resize(table.header.size());
        row[23] = "skipped", row[24] = "scenes/" + st.name + ".json", row[25] = why;
        table.rows.push_back(row);
        continue;
      }
      auto ref = references.find(static_cast<int>(v->model));
      if (ref == references.end())
        ref = references
                  .emplace(static_cast<int>(v->model),
                           render_stress_reference(scene, lights, opt.size, opt.size, model_options(v->model), precision))
                  .first;
      FrameOptions sw;
      sw.switches.camera_relative = st.camera_relative;
      // Culling drops what is below 1/255 in absolute terms; the suite measures relative error.
      sw.switches.cull_lights = false;
      const ScoredFrame gpu = render_scored_frame(*v, scene, lights, opt.size, opt.size, sw);
      save_png_srgb(gpu.color, path_inside((fs::path(out) / "images").string(), st.name + "-" + v->name + ".png"));
      const Score s = score(gpu, ref->second);
      const NonFiniteCount census = count_non_finite(gpu.color);  // as run counts them
      const size_t nan = census.nan_pixels, inf = census.inf_pixels;
      const bool bounded = !v->bakes() && !v->approximation();
      const double bound = 2.0 * s.f32 + s.allowance + s.sampling;
      const double ratio = bound > 0 ? s.error / bound : (s.error == 0 ? 0.0 : INFINITY);
      std::string status, note;
      const bool finite = nan == 0 && inf == 0 && ref->second.non_finite == 0;
      if (s.scored == 0)
        status = "fail", note = "no pixel where both show the same object: nothing to judge";
      else if (!finite)
        status = "fail", note = "non-finite pixels";
      else if (!bounded)
        status = "census",
        note = v->approximation()
                   ? "an approximation of " + v->exact_sibling + ": NaN/Inf census only (its error is its simplification)"
                   : "baked in double on the CPU: NaN/Inf census only (error against its model per pixel, unbounded: its resolution)";
      else if (s.black)
        status = "skipped", note = "the model is 0 on every pixel here (no term of it is lit): no error to judge";
      else
        status = ratio <= 1.0 ? "pass" : "fail";
      // A world-space twin's error is reported, not gated; its NaN and Inf still fail the run.
      if (!st.camera_relative && finite) {
        if (status == "fail") status = "info";
        note = "not gated: the world-space path, for comparison";
      }
      if (status == "fail") ++failures;
      if (v->model == VariantModel::PerPixelBlinnPhong) pixel_error[st.name] = s.error;
      row.insert(row.end(), {std::to_string(nan), std::to_string(inf), std::to_string(ref->second.non_finite), std::to_string(s.mismatch),
                             std::to_string(s.scored), std::to_string(s.over), format_number(s.error), format_number(s.f32),
                             format_number(s.allowance), format_number(s.sampling), bounded ? format_number(bound) : "",
                             bounded ? format_number(ratio) : "", status, "scenes/" + st.name + ".json", note});
      table.rows.push_back(row);
      char bound_text[32] = "-", ratio_text[32] = "-";
      if (bounded) std::snprintf(bound_text, sizeof bound_text, "%.3g", bound), std::snprintf(ratio_text, sizeof ratio_text, "%.3g", ratio);
      std::printf("%-28s %-9s %5zu %5zu %10.3g %10s %7s  %s\n", st.name.c_str(), v->name.c_str(), nan, inf, s.error, bound_text, ratio_text,
                  status.c_str());
      std::fflush(stdout);
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_file_atomic(path_inside(out, "stress.csv"), to_csv(table));
  nlohmann::json meta = environment_json(info);
  meta["date"] = utc_timestamp_iso();
  meta["command"] = "stress";
  meta["options"] = {{"size", opt.size}, {"triangles", opt.triangles}, {"variants", opt.variants}, {"only", opt.only}};
  meta["precision"] = {{"subpixel_bits", precision.subpixel_bits},
                       {"varying_ulps", precision.varying_ulps},
                       {"raster", float_raster ? "float" : "snapped"},
                       {"raster_option", opt.raster},
                       {"sample_shift_px", precision.sample_shift_px(opt.size, opt.size)}};
  meta["seconds"] = seconds;
  write_file_atomic(path_inside(out, "meta.json"), meta.dump(2) + "\n");
  for (const char* d : {"1e3", "1e5", "1e7"}) {
    const std::string rel = std::string("offset-") + d, world = rel + "-world";
    if (pixel_error.count(rel) && pixel_error.count(world) && pixel_error[rel] > 0)
      std::printf("camera-relative positions, offset %s: pixel error %.3g with, %.3g without (%.3gx)\n", d, pixel_error[rel],
                  pixel_error[world], pixel_error[world] / pixel_error[rel]);
  }
  std::printf("%zu cases, %zu failed, in %.1f s\nstress folder: %s\n", table.rows.size(), failures, seconds,
              fs::absolute(out).lexically_normal().string().c_str());
  return failures ? 1 : 0;
}

}  // namespace shadebench
