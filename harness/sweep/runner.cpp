#include "harness/sweep/runner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <random>

#include "harness/calibration/calibration.h"
#include "harness/compare/run_data.h"
#include "harness/gl/context.h"
#include "harness/gl/gl_info.h"
#include "harness/input_error.h"
#include "harness/output/atomic_file.h"
#include "harness/output/heatmap.h"
#include "harness/output/images.h"
#include "harness/reference/reference_cache.h"
#include "harness/output/meta.h"
#include "harness/output/results.h"
#include "harness/sweep/calibration_rows.h"
#include "harness/sweep/case_plan.h"
#include "harness/sweep/process_split.h"
#include "harness/sweep/progress.h"
#include "harness/timing/cpu_affinity.h"
#include "harness/timing/frame_loop.h"
#include "scenes/generators.h"
#include "variants/variant.h"

namespace shadebench {
namespace fs = std::filesystem;
namespace {

struct Targets {
  std::unique_ptr<RenderTarget> timed, scored;
};

struct SceneGeometry {  // one per (scene, requested triangles), shared by the cases that use it
  Scene scene;
  std::unique_ptr<GpuGeometry> arrays, elements;  // uploaded on first use
};

struct Prepared {  // a variant made ready on one draw path
  std::unique_ptr<Variant> variant;
  std::unique_ptr<SceneGpu> scene_gpu;
  PrepareStats stats;
  const GpuGeometry* geometry = nullptr;
};

struct CaseState {
  PlannedCase plan;
  CaseRecord record;
  std::unique_ptr<GpuLights> lights;
  std::vector<Light> light_list;
  Prepared prepared;
  CaseTiming timing;
  bool active = false;  // prepared and not failed
};

}  // namespace

std::string default_run_dir() {
  std::random_device rd;
  char id[16];
  std::snprintf(id, sizeof id, "%06x", rd() & 0xffffffu);
  return (fs::path("results") / (utc_timestamp_compact() + "-" + id)).string();
}

namespace {

RoundBudget budget_for_round(const RunOptions& o, size_t round) {
  const double share = static_cast<double>(round) / static_cast<double>(o.rounds);
  RoundBudget b;
  b.frames_at_least = static_cast<size_t>(std::ceil(static_cast<double>(o.frames) * share - 1e-9));
  b.ms_at_least = o.min_time_s * 1000.0 * share;
  b.frames_cap = std::max(b.frames_at_least, static_cast<size_t>(static_cast<double>(o.max_frames) * share));
  b.ms_cap = o.max_time_s * 1000.0 * share;
  b.warmup = o.warmup_frames;
  b.frames_this_round_at_least = std::max<size_t>(1, o.frames / o.rounds);
  return b;
}

std::string gl_error_text() {
  std::string errors;
  for (GLenum e; (e = glGetError()) != GL_NO_ERROR;) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s0x%04x", errors.empty() ? "" : ",", e);
    errors += buf;
  }
  return errors;
}

class Sweep {
 public:
  Sweep(const RunOptions& o, SweepPlan plan) : o_(o), plan_(std::move(plan)) {}

  int run() {
    context_ = create_context(o_.backend);  // ContextError: exit 2, nothing written
    info_ = query_gl_info();
    const int max_size = info_.max_framebuffer_size();
    for (const Size& s : o_.sizes)
      if (s.width > max_size || s.height > max_size)
        throw InputError("--size: " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                         " exceeds this context's maximum framebuffer size of " + std::to_string(max_size));
    clock_ = resolve_clock(o_.clock, info_.software_rasteriser);

    out_dir_ = o_.out_dir.empty() ? default_run_dir() : o_.out_dir;
    if (o_.resume) load_previous_run();
    else if (fs::exists(fs::path(out_dir_) / "results.csv"))
      throw InputError("--out: '" + out_dir_ + "' already holds a run (--resume continues it; or choose another --out)");
    std::error_code ec;
    fs::create_directories(fs::path(out_dir_) / "images", ec);
    if (ec) throw InputError("--out: cannot create '" + out_dir_ + "': " + ec.message());
    write_meta();

    for (const Size& s : o_.sizes) {
      auto& t = targets_[{s.width, s.height}];
      t.timed = std::make_unique<RenderTarget>(s.width, s.height, o_.color_format, false);
      t.scored = std::make_unique<RenderTarget>(s.width, s.height, ColorFormat::Rgba32f, true);
    }
    calibration_ = std::make_unique<Calibration>();
    calibration_record_ = make_calibration_record(CalibrationRow::Light);
    dense_record_ = make_calibration_record(CalibrationRow::Dense);
    texture_record_ = make_calibration_record(CalibrationRow::Texture);
    restore_frames(calibration_record_, calibration_timing_);
    restore_frames(dense_record_, dense_timing_);
    restore_frames(texture_record_, texture_timing_);
    for (const auto& c : plan_.cases) {
      CaseState st;
      st.plan = c;
      states_.push_back(std::move(st));
    }

    // Every case is set up (compiled, uploaded, probed, scored against the reference) before the first
    // timed round, so that the rounds run back to back with nothing heavy between a case's frames and
    // the calibration burst before them: round 1 measured right after each case's set-up was spread
    // over 15 s of reference rendering and image encoding, and ran in another machine state than the
    // calibration measured at its start.
    const size_t last_round = o_.stop_after_round ? o_.stop_after_round : o_.rounds;  // --processes: this one's share
    Progress progress(states_.size() + last_round * states_.size(), !o_.quiet);
    size_t step = 0;
    for (auto& st : states_) {
      progress.step(step++, "set up " + st.plan.id);
      set_up_or_restore(st);
      write_results();
    }
    mark_run_start();  // frames.csv t_s counts from the first timed round
    for (size_t round = 1; round <= last_round; ++round) {
      const RoundBudget budget = budget_for_round(o_, round);
      measure_dense_calibration(round);
      for (auto& st : states_) {
        progress.step(step++, "round " + std::to_string(round) + "/" + std::to_string(o_.rounds) + " " + st.plan.id);
        if (!st.active || o_.no_timing || done_round(st.timing, round)) continue;
        try {
          measure_calibration_burst(round);
          if (has_own_texture(st.record)) measure_texture_burst(round);
          const Size& s = st.plan.size;
          Variant* v = st.prepared.variant.get();
          measure_round(*targets_.at({s.width, s.height}).timed, [v](int frame) { v->draw(Pass::Timed, frame); },
                        clock_, budget, static_cast<uint32_t>(round), st.timing);
          st.record.frames = st.timing.frames;
          st.record.gpu_ms = st.timing.gpu_ms;
          std::string err = gl_error_text();
          if (!err.empty()) fail(st, "GL error during timed frames: " + err);
        } catch (const std::exception& e) {
          fail(st, e.what());
        }
        write_results();  // after every case and round: an interruption loses at most this one
      }
      write_results();
    }
    progress.finish();
    if (last_round == o_.rounds) {
      for (auto& st : states_) note_caps(st);
      write_results();
    }

    size_t ok = 0, skipped = 0, failed = 0, nonfinite = 0;
    for (const auto& st : states_) {
      ok += st.record.status == "ok";
      skipped += st.record.status == "skipped";
      failed += st.record.status == "failed";
      nonfinite += st.record.nan_pixels.value_or(0) + st.record.inf_pixels.value_or(0) > 0;
    }
    if (last_round < o_.rounds) return failed || nonfinite ? 1 : 0;  // a later process continues the run
    std::cout << "shadebench: " << states_.size() << " cases (" << ok << " ok, " << skipped << " skipped, " << failed
              << " failed) on " << info_.renderer << ", clock " << to_string(clock_) << "\n"
              << "run folder: " << fs::absolute(out_dir_).lexically_normal().string() << "\n";
    if (nonfinite) std::cerr << "shadebench: " << nonfinite << " case(s) rendered NaN or Inf pixels (see nan_pixels, inf_pixels)\n";
    return failed || nonfinite ? 1 : 0;
  }

 private:
  // A few frames of the calibration workload before each case's round, so that the round's
  // calibration samples the machine's state all through the round (`compare` matches rounds by it):
  // this machine switches between speed states within seconds, and one calibration block at the start
  // of a round could miss a switch during it.
  void measure_calibration_burst(size_t round) {
    measure_burst(round, 3, [this] { calibration_->draw(); }, calibration_timing_, calibration_record_);
  }

  // The dense calibration once per round, before its first case (its frames cost about 13 ms here, a
  // burst before every case would add a third to the run). Skipped when this round has nothing to time.
  void measure_dense_calibration(size_t round) {
    if (o_.no_timing) return;
    bool any = false;
    for (const auto& st : states_) any = any || (st.active && !done_round(st.timing, round));
    if (!any) return;
    if (!done_round(dense_timing_, round)) measure_burst(round, 5, [this] { calibration_->draw_dense(); }, dense_timing_, dense_record_);
  }

  // The texture calibration right before each case with a texture of its own, after as many warm-up
  // frames as a case gets: measured once per round after the dense calibration, its first 5-10 frames
  // were 10-30% slower than its steady state, so it followed the previous workload, not the machine.
  void measure_texture_burst(size_t round) {
    measure_burst(round, 3, [this] { calibration_->texture().draw(); }, texture_timing_, texture_record_, o_.warmup_frames);
  }

  // `frames` measured frames of a calibration workload after `warmup` frames, appended to its record.
  template <class Draw>
  void measure_burst(size_t round, size_t frames, Draw draw, CaseTiming& timing, CaseRecord& record, size_t warmup = 1) {
    const size_t have = timing.frames.size();
    RoundBudget burst{have + frames, 0.0, have + frames, 1e12, warmup, frames};
    measure_round(*targets_.begin()->second.timed, [&](int) { draw(); }, clock_, burst, static_cast<uint32_t>(round), timing);
    record.frames = timing.frames;
    record.gpu_ms = timing.gpu_ms;
  }

  void restore_frames(CaseRecord& record, CaseTiming& timing) const {
    auto it = previous_frames_.find(record.id);
    if (it == previous_frames_.end()) return;
    timing.frames = it->second;
    for (const auto& f : it->second) timing.measured_ms += f.ms;
    record.frames = it->second;
  }

  // Measured in this round, or in a later one: a case an earlier process (or the interrupted run) took
  // past this round measured no frame in it (its --max-time cap was spent) and must not get a
  // calibration burst under this round's number again, which would mix two processes' states.
  static bool done_round(const CaseTiming& t, size_t round) {
    for (const auto& f : t.frames)
      if (f.round >= round) return true;
    return false;
  }

  // --resume: the interrupted run in --out must have been started with this very configuration.
  void load_previous_run() {
    RunData prev = load_run(out_dir_);
    nlohmann::json then = prev.meta.value("config", nlohmann::json::object()), now = o_.to_json();
    for (const char* k : {"clock_resolved", "out_dir"}) then.erase(k), now.erase(k);  // a run folder may move
    if (!then.contains("cpus")) then["cpus"] = "all";  // folders from before --cpus ran unpinned
    for (auto it = now.begin(); it != now.end(); ++it)
      if (!then.contains(it.key()) || then[it.key()] != it.value())
        throw InputError("--resume: '" + out_dir_ + "' was run with another configuration (" + it.key() + ": " +
                         (then.contains(it.key()) ? then[it.key()].dump() : "absent") + " there, " + it.value().dump() + " now)");
    if (prev.results.header != results_columns())
      throw InputError("--resume: '" + out_dir_ + "/results.csv' comes from another version of shadebench");
    for (const auto& row : prev.results.rows) previous_rows_[row[0]] = row;
    previous_frames_ = prev.frames;
    if (o_.processes > 1 && o_.stop_after_round > 0) {
      if (!o_.quiet)
        std::cerr << "shadebench: a fresh process measures rounds up to " << o_.stop_after_round << " of " << o_.rounds
                  << " (--processes " << o_.processes << ")\n";
    } else {
      std::cerr << "shadebench: resuming " << out_dir_ << ": " << previous_rows_.size() << " case rows and "
                << previous_frames_.size() << " timed cases found\n";
    }
  }

  // A case the interrupted run (or an earlier process) finished is kept as it was; one it had set up
  // but not measured in every round continues (continue_case) and keeps its rounds.
  void set_up_or_restore(CaseState& st) {
    auto row = previous_rows_.find(st.plan.id);
    auto frames = previous_frames_.find(st.plan.id);
    if (row != previous_rows_.end()) {
      const auto& cols = results_columns();
      const std::string status = row->second[std::find(cols.begin(), cols.end(), "status") - cols.begin()];
      size_t rounds_done = 0;
      if (frames != previous_frames_.end())
        for (size_t r = 1; r <= o_.rounds; ++r) {
          bool found = false;
          for (const auto& f : frames->second) found = found || f.round == r;
          rounds_done += found;
        }
      if (status != "ok" || o_.no_timing || rounds_done == o_.rounds) {
        st.record = base_record(st.plan);
        st.record.status = status;
        st.record.verbatim_row = row->second;
        if (frames != previous_frames_.end()) st.record.frames = frames->second;
        return;
      }
      continue_case(st, row->second);
    } else {
      set_up(st);
    }
    if (frames == previous_frames_.end()) return;
    st.record.frames = frames->second;  // kept even when the case fails in this process
    if (!st.active) return;
    st.timing.frames = frames->second;
    for (const auto& f : frames->second) {
      st.timing.measured_ms += f.ms;
      if (clock_ == ClockKind::Gpu) st.timing.gpu_ms.push_back(f.ms);  // on the gpu clock ms is the GPU time
    }
    st.timing.next_frame = static_cast<uint32_t>(frames->second.size());
    st.record.gpu_ms = st.timing.gpu_ms;
  }

  // The case's lights, laid out by its scene's rig and uploaded.
  void place_lights(CaseState& st, const Scene& scene) {
    st.light_list = layout_lights(plan_.scenes[st.plan.scene_index].light_rig, static_cast<int>(st.plan.lights), scene);
    st.lights = std::make_unique<GpuLights>(st.light_list);
  }

  // A case an earlier process (or an interrupted run) set up and scored, whose rounds are not all
  // measured: made ready to draw on the draw path it ran on, without scoring it again (the scored
  // frame, reference and metrics are deterministic and already in its row, which is kept).
  void continue_case(CaseState& st, const std::vector<std::string>& row) {
    const auto& cols = results_columns();
    auto cell = [&](const char* name) { return row[std::find(cols.begin(), cols.end(), name) - cols.begin()]; };
    st.record = base_record(st.plan);
    st.record.kept_row = row;
    st.record.note = cell("note");
    try {
      for (auto [name, count] : {std::pair{"nan_pixels", &st.record.nan_pixels}, std::pair{"inf_pixels", &st.record.inf_pixels}})
        if (!cell(name).empty()) *count = std::stoul(cell(name));
      SceneGeometry& g = geometry_for(st.plan);
      place_lights(st, g.scene);
      const DrawPath path = parse_draw_path(cell("draw_path"));
      st.prepared = prepare_on(st, g.scene, upload(g, path));
      st.record.draw_path = to_string(path);
      st.active = true;
    } catch (const std::bad_alloc&) {
      fail(st, "out of memory");
    } catch (const std::exception& e) {
      fail(st, e.what());
    }
  }

  void write_meta() {
    nlohmann::json meta = environment_json(info_);
    meta["date"] = utc_timestamp_iso();
    meta["command_line"] = o_.command_line;
    meta["config"] = o_.to_json();
    meta["config"]["clock_resolved"] = to_string(clock_);
    meta["cases"] = plan_.cases.size();
    write_file_atomic((fs::path(out_dir_) / "meta.json").string(), meta.dump(2) + "\n");
  }

  CaseRecord base_record(const PlannedCase& c) const {
    CaseRecord r;
    r.id = c.id;
    r.scene = plan_.scenes[c.scene_index].name;
    r.variant = c.variant;
    r.backend = to_string(o_.backend);
    r.renderer = info_.renderer;
    r.clock = to_string(clock_);
    r.color_format = to_string(o_.color_format);
    r.draw_path = to_string(o_.draw_choice);
    r.requested_triangles = c.requested_triangles;
    r.triangles = c.triangles;
    r.lights = c.lights;
    r.width = c.size.width;
    r.height = c.size.height;
    return r;
  }

  CaseRecord make_calibration_record(CalibrationRow row) const {
    CaseRecord r = base_record(calibration_case(row, *calibration_, o_.sizes.front()));
    describe_calibration(row, *calibration_, r);
    return r;
  }

  SceneGeometry& geometry_for(const PlannedCase& c) {
    auto key = std::make_pair(c.scene_index, c.requested_triangles);
    auto it = geometry_.find(key);
    if (it != geometry_.end()) return it->second;
    SceneGeometry g;
    g.scene = build_scene(plan_.scenes[c.scene_index], c.requested_triangles, 1);
    g.scene.lights.clear();  // each case brings its own
    return geometry_.emplace(key, std::move(g)).first->second;
  }

  const GpuGeometry& upload(SceneGeometry& g, DrawPath path) {
    auto& slot = path == DrawPath::Arrays ? g.arrays : g.elements;
    if (!slot) slot = std::make_unique<GpuGeometry>(g.scene, path);
    return *slot;
  }

  Prepared prepare_on(const CaseState& st, const Scene& scene, const GpuGeometry& geometry) {
    Prepared p;
    p.geometry = &geometry;
    p.variant = find_variant(st.plan.variant)->make();
    p.scene_gpu = std::make_unique<SceneGpu>(SceneGpu{scene, st.light_list, geometry, *st.lights,
                                                      view_projection(scene.camera, st.plan.size.width, st.plan.size.height)});
    p.variant->prepare(*p.scene_gpu, p.stats);
    std::string err = gl_error_text();
    if (!err.empty()) throw std::runtime_error("GL error while preparing: " + err);
    return p;
  }

  // --draw auto: time interleaved frames of the case on both draw paths and keep the faster (llvmpipe
  // draws the bunny's indices slower than unindexed triangles, the spheres' grids faster). Each path
  // gets warm-up frames first and then alternating pairs of frames: with the 6 cold frames an earlier
  // probe took, two runs of the same build picked different paths for a fifth of the cases, and a
  // path that is 20% slower then looked like a regression to `compare`.
  Prepared choose_draw_path(CaseState& st, SceneGeometry& g) {
    Prepared a = prepare_on(st, g.scene, upload(g, DrawPath::Arrays));
    Prepared e = prepare_on(st, g.scene, upload(g, DrawPath::Elements));
    const RenderTarget& target = *targets_.at({st.plan.size.width, st.plan.size.height}).timed;
    constexpr uint32_t kMinPairs = 4, kMaxPairs = 12;
    constexpr double kProbeMs = 250.0;  // per path, beyond the minimum pairs
    CaseTiming ta, te;
    Variant* va = a.variant.get();
    Variant* ve = e.variant.get();
    for (uint32_t k = 1; k <= kMaxPairs; ++k) {
      const size_t warmup = k == 1 ? 2 : 0;
      RoundBudget b{2 * k, 0.0, 2 * k, 1e9, warmup};
      measure_round(target, [va](int f) { va->draw(Pass::Timed, f); }, ClockKind::Wall, b, k, ta);
      measure_round(target, [ve](int f) { ve->draw(Pass::Timed, f); }, ClockKind::Wall, b, k, te);
      if (k >= kMinPairs && std::max(ta.measured_ms, te.measured_ms) > kProbeMs) break;
    }
    auto median = [](const CaseTiming& t) {
      std::vector<double> ms;
      for (const auto& f : t.frames) ms.push_back(f.ms);
      std::sort(ms.begin(), ms.end());
      return ms[ms.size() / 2];
    };
    double ma = median(ta), me = median(te);
    char note[128];
    std::snprintf(note, sizeof note, "draw auto: arrays %.3g ms, elements %.3g ms (%zu-frame probe each)", ma, me,
                  ta.frames.size());
    st.record.note = note;
    return ma <= me ? std::move(a) : std::move(e);
  }

  void fail(CaseState& st, const std::string& why) {
    st.active = false;
    st.record.status = "failed";
    st.record.note = why;
  }

  void set_up(CaseState& st) {
    st.record = base_record(st.plan);
    try {
      SceneGeometry& g = geometry_for(st.plan);
      st.record.triangles = g.scene.triangle_count();
      std::string why = find_variant(st.plan.variant)->make()->unsupported_reason(g.scene);
      if (!why.empty()) {
        st.record.status = "skipped";
        st.record.note = why;
        return;
      }
      place_lights(st, g.scene);
      if (o_.draw_choice == DrawChoice::Auto && !o_.no_timing)
        st.prepared = choose_draw_path(st, g);
      else
        st.prepared = prepare_on(st, g.scene, upload(g, o_.draw_choice == DrawChoice::Elements ? DrawPath::Elements : DrawPath::Arrays));
      const PrepareStats& stats = st.prepared.stats;
      const GpuGeometry& geometry = *st.prepared.geometry;
      st.record.draw_path = to_string(geometry.path());
      st.record.compile_ms = stats.compile_ms;
      st.record.upload_ms = geometry.upload_ms() + st.lights->upload_ms() + stats.upload_ms;
      if (stats.bake_ms >= 0) st.record.bake_ms = stats.bake_ms;
      st.record.texture_bytes = stats.texture_bytes + geometry.texture_bytes();  // + the scene's albedo
      st.record.geometry_bytes = geometry.bytes() + stats.geometry_bytes;
      st.record.lights_shaded_avg = static_cast<double>(st.plan.lights);  // no culling yet
      st.active = true;
      render_scored(st, g.scene);
    } catch (const std::bad_alloc&) {
      fail(st, "out of memory");
    } catch (const std::exception& e) {
      fail(st, e.what());
    }
  }

  // Frame 0 into the RGBA32F target with object ids, outside the timed loop (design.md, Image error).
  void render_scored(CaseState& st, const Scene& scene) {
    const RenderTarget& target = *targets_.at({st.plan.size.width, st.plan.size.height}).scored;
    const float background[4] = {0.0f, 0.0f, 0.0f, 1.0f};
    target.bind();
    target.clear(background);
    st.prepared.variant->draw(Pass::Scored, 0);
    glFinish();
    std::string err = gl_error_text();
    if (!err.empty()) throw std::runtime_error("GL error in the scored frame: " + err);
    ImageRgbaF color = target.read_color();
    ImageIds ids = target.read_ids();
    NonFiniteCount nf = count_non_finite(color);  // before anything clamps
    st.record.nan_pixels = nf.nan_pixels;
    st.record.inf_pixels = nf.inf_pixels;
    size_t covered = 0;
    for (int32_t id : ids.ids) covered += id != 0;
    st.record.coverage = static_cast<double>(covered) / static_cast<double>(ids.ids.size());
    const fs::path images = fs::path(out_dir_) / "images";
    save_png_srgb(color, (images / (st.plan.id + ".png")).string());
    save_exr(color, (images / (st.plan.id + ".exr")).string());
    save_ids_exr(ids, (images / (st.plan.id + ".ids.exr")).string());
    if (o_.no_error) return;
    bool cached = false;
    double ms = 0.0;
    std::shared_ptr<const ReferenceImage> ref = reference_for(scene, st.light_list, st.plan.size, cached, ms);
    st.record.error = compare_images(color, ids, ref->color, ref->ids);
    st.record.reference_ms = ms;
    st.record.reference_cached = cached;
    st.record.ref_spp = o_.ref_spp;
    save_png_srgb(ref->color, (images / (st.plan.id + ".ref.png")).string());
    save_exr(ref->color, (images / (st.plan.id + ".ref.exr")).string());
    save_ids_exr(ref->ids, (images / (st.plan.id + ".ref.ids.exr")).string());
    save_error_heatmap(color, ref->color, (images / (st.plan.id + ".heat.png")).string());
  }

  // One reference per scene configuration: from memory, else the disk cache, else rendered (and cached).
  std::shared_ptr<const ReferenceImage> reference_for(const Scene& scene, const std::vector<Light>& lights, Size size,
                                                      bool& cached, double& ms) {
    const int spp = static_cast<int>(o_.ref_spp);
    const uint64_t key = reference_key(scene, lights, size.width, size.height, spp);
    auto it = references_.find(key);
    if (it != references_.end()) {
      cached = true;
      return it->second;
    }
    auto t0 = std::chrono::steady_clock::now();
    std::optional<ReferenceImage> img = reference_cache_.load(key, size.width, size.height);
    cached = img.has_value();
    if (!img) {
      img = render_reference(scene, lights, size.width, size.height, spp);
      try {
        reference_cache_.store(key, *img);
      } catch (const std::exception& e) {
        std::cerr << "shadebench: warning: " << e.what() << " (the reference is not cached)\n";
      }
    }
    ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    auto shared = std::make_shared<const ReferenceImage>(std::move(*img));
    references_.emplace(key, shared);
    return shared;
  }

  void note_caps(CaseState& st) {
    if (st.record.status != "ok" || o_.no_timing || !st.record.verbatim_row.empty()) return;
    if (st.record.frames.size() < o_.frames)
      st.record.note += std::string(st.record.note.empty() ? "" : "; ") + "measured " + std::to_string(st.record.frames.size()) + " of " + std::to_string(o_.frames) +
                       " frames: capped by --max-time";
  }

  void write_results() {
    std::vector<CaseRecord> records;
    records.push_back(calibration_record_);
    records.push_back(dense_record_);
    if (!texture_record_.frames.empty()) records.push_back(texture_record_);  // only runs with textured cases
    for (const auto& st : states_)
      if (!st.record.id.empty()) records.push_back(st.record);
    write_file_atomic((fs::path(out_dir_) / "results.csv").string(), to_csv(results_table(records)));
    write_file_atomic((fs::path(out_dir_) / "frames.csv").string(), to_csv(frames_table(records)));
  }

  const RunOptions& o_;
  SweepPlan plan_;
  std::unique_ptr<GlContext> context_;
  GlInfo info_;
  ClockKind clock_ = ClockKind::Wall;
  std::string out_dir_;
  std::map<std::pair<int, int>, Targets> targets_;
  std::map<std::pair<size_t, size_t>, SceneGeometry> geometry_;
  std::unique_ptr<Calibration> calibration_;
  CaseRecord calibration_record_;
  CaseTiming calibration_timing_;
  CaseRecord dense_record_;  // calibration-dense
  CaseTiming dense_timing_;
  CaseRecord texture_record_;  // calibration-texture
  CaseTiming texture_timing_;
  std::vector<CaseState> states_;
  ReferenceCache reference_cache_{o_.ref_cache_dir};
  std::map<std::string, std::vector<std::string>> previous_rows_;
  std::map<std::string, std::vector<FrameSample>> previous_frames_;
  std::map<uint64_t, std::shared_ptr<const ReferenceImage>> references_;
};
}  // namespace

int run_sweep(const RunOptions& options) {
  // Before any GL context exists, so that the driver's worker threads inherit the mask; the processes
  // of --processes inherit it too (and pin themselves again from the same options).
  pin_to_cpus(options.pinned_cpus);
  if (options.processes > 1 && options.stop_after_round == 0) {
    (void)plan_sweep(options);  // bad input is reported once, before any process starts
    return run_in_processes(options);
  }
  SweepPlan plan = plan_sweep(options);  // every scene file and option checked before any GL or output
  Sweep sweep(options, std::move(plan));
  return sweep.run();
}

}  // namespace shadebench
