// The sweep through the binary, as a user runs it: a complete run folder, processes, resume, shards and
// merge, the other backends and clocks, and ab.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "harness/app/run_folder/run_folder.h"
#include "harness/core/csv.h"
#include "harness/core/image_io.h"
#include "harness/core/render_switches.h"
#include "tests/support/process.h"
#include "variants/variant.h"

namespace shadebench {
namespace {
namespace fs = std::filesystem;

using test::kSweep;

std::set<uint32_t> processes_of(const std::vector<FrameRecord>& frames) {
  std::set<uint32_t> p;
  for (const auto& f : frames) p.insert(f.process);
  return p;
}

TEST(Sweep, WritesACompleteRunFolder) {
  const std::string out = test::shared_sweep_run();
  const std::string said = test::read_file(out + ".out");
  EXPECT_NE(said.find("6 cases (6 ok, 0 skipped, 0 failed)"), std::string::npos) << said;
  EXPECT_NE(said.find("run folder: "), std::string::npos);
  const RunFolder run = read_run_folder(out);
  ASSERT_EQ(run.cases.size(), 6u);
  EXPECT_EQ(run.meta["schema"], kRunSchema);
  for (const char* key : {"date", "host", "cpu", "gl", "mesa_version", "environment", "git", "build", "command_line", "config", "clock",
                          "calibration", "variants", "processes"})
    EXPECT_TRUE(run.meta.contains(key)) << key;
  for (const RenderSwitchInfo& s : render_switch_table()) EXPECT_TRUE(run.meta["config"].contains(s.json_key)) << s.json_key;
  EXPECT_EQ(run.meta["clock"], "wall");  // llvmpipe: timer queries miss rasterisation
  EXPECT_EQ(run.finished_processes(), (std::set<uint32_t>{1}));
  for (const auto& c : run.cases) {
    EXPECT_EQ(c.status, CaseStatus::Ok) << c.id << ": " << c.note;
    EXPECT_EQ(c.clock, "wall");
    ASSERT_TRUE(c.error.has_value()) << c.id;
    EXPECT_EQ(c.nan_pixels, 0u);
    EXPECT_GT(*c.coverage, 0.3);
    EXPECT_EQ(c.ref_spp, 1u);
    const auto& frames = run.frames.at(c.id);
    EXPECT_EQ(frames.size(), 3u);  // 2 in round 1 (its half of 3, rounded up), 1 in round 2
    for (const auto& f : frames) EXPECT_TRUE(f.cpu_ms > 0 && f.t_s >= 0) << c.id;
    for (const char* ext : {".png", ".exr", ".ids.exr", ".ref.png", ".ref.exr", ".ref.ids.exr", ".heat.png"})
      EXPECT_TRUE(fs::exists(out + "/images/" + c.id + ext)) << c.id << ext;
  }
  EXPECT_EQ(run.cases[0].id, "spheres-t1000-l1-simple-64x36");
  EXPECT_EQ(run.cases[0].triangles, 1008u);
  EXPECT_GT(run.cases[1].error->interior_psnr_db, run.cases[0].error->interior_psnr_db);  // pixel beats simple
  EXPECT_TRUE(run.cases[2].bake_ms.has_value());                                          // the lightmap bakes, the others do not
  EXPECT_FALSE(run.cases[0].bake_ms.has_value());
  EXPECT_GT(*run.cases[2].texture_bytes, 0u);
  // The calibration: 3 frames after one warm-up in each round, before the round's cases.
  ASSERT_EQ(run.calibration.size(), 6u);
  EXPECT_LE(run.calibration[0].t_s, run.frames.at(run.cases[0].id)[0].t_s);
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "left behind: " << e.path();
}

// The program cache: cases whose programs have the same source share one, compiled once (the second
// case pays nothing and says so); --no-program-cache compiles every case's own. Both paths of a
// specialised sweep score alike.
TEST(ProgramCache, CasesWithTheSameSourceCompileOnce) {
  const std::string dir = test::temp_dir("program-cache");
  const std::string sweep =
      "run --triangles 1e3,4e3 --lights 3 --size 64x36 --variants pixel --frames 2 --min-time 0 --rounds 1 "
      "--quiet --ref-cache none --draw arrays --specialize uniform,constant ";
  auto r = test::run_shadebench(sweep + "--out " + dir + "/cached");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const RunFolder cached = read_run_folder(dir + "/cached");
  ASSERT_EQ(cached.cases.size(), 4u);
  std::map<std::string, const CaseResult*> by_id;
  for (const auto& c : cached.cases) by_id[c.id] = &c;
  for (const char* path : {"", "-constant"}) {
    const CaseResult& first = *by_id.at(std::string("spheres-t1000-l3-pixel") + path + "-64x36");
    const CaseResult& second = *by_id.at(std::string("spheres-t4000-l3-pixel") + path + "-64x36");
    EXPECT_GT(*first.compile_ms, 0.0) << first.id;
    EXPECT_EQ(first.note.find("program cache"), std::string::npos) << first.note;
    EXPECT_EQ(*second.compile_ms, 0.0) << second.id;
    EXPECT_NE(second.note.find("programs from the program cache"), std::string::npos) << second.note;
    EXPECT_EQ(second.specialization, *path ? "constant" : "uniform");
  }
  // The folded program renders what the buffered one does.
  EXPECT_NEAR(by_id.at("spheres-t1000-l3-pixel-constant-64x36")->error->interior_psnr_db,
              by_id.at("spheres-t1000-l3-pixel-64x36")->error->interior_psnr_db, 1e-3);
  r = test::run_shadebench(sweep + "--no-program-cache --out " + dir + "/uncached");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  for (const auto& c : read_run_folder(dir + "/uncached").cases) {
    EXPECT_GT(*c.compile_ms, 0.0) << c.id;
    EXPECT_EQ(c.note.find("program cache"), std::string::npos) << c.note;
  }
}

// On `field` the lights are culled per object: lights_shaded_avg, from the scored frame's object ids,
// is far below the light count, and --no-cull evaluates every light (the scored images are the same).
TEST(LightCulling, TheFieldShadesFewLightsPerPixelAndNoCullShadesAll) {
  const std::string dir = test::temp_dir("field");
  std::ofstream(dir + "/small-field.json") << R"({"generator": "field", "params": {"grid": [6, 6]},
    "lights": {"attenuation": [1, 0, 0.5], "ambient": [0, 0, 0], "diffuse": [0.45, 0.42, 0.35], "specular": [0.4, 0.4, 0.4]}})";
  const std::string sweep = "run --scene " + dir +
                            "/small-field.json --triangles 2e4 --lights 64 --size 96x54 --variants pixel,lightmap "
                            "--frames 1 --min-time 0 --rounds 1 --quiet --ref-cache none --draw arrays ";
  auto r = test::run_shadebench(sweep + "--out " + dir + "/culled");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  r = test::run_shadebench(sweep + "--no-cull --variants pixel --out " + dir + "/all");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const RunFolder culled = read_run_folder(dir + "/culled"), all = read_run_folder(dir + "/all");
  ASSERT_EQ(culled.cases.size(), 2u);
  const CaseResult& pixel = culled.cases[0];
  EXPECT_EQ(pixel.variant, "pixel");
  EXPECT_GT(*pixel.lights_shaded_avg, 0.5);
  EXPECT_LT(*pixel.lights_shaded_avg, 32.0) << pixel.note;  // 64 lights over 6 x 6 cells: about 8 reach each object
  EXPECT_NE(pixel.note.find("(culled)"), std::string::npos) << pixel.note;
  EXPECT_EQ(*culled.cases[1].lights_shaded_avg, 0.0);  // the lightmap evaluates no light per pixel
  EXPECT_EQ(*all.cases[0].lights_shaded_avg, 64.0);
  EXPECT_NEAR(all.cases[0].error->interior_psnr_db, pixel.error->interior_psnr_db, 1e-3);
  EXPECT_EQ(all.meta["config"]["light_culling"], false);
}

TEST(Processes, EachProcessMeasuresEveryCaseAndTheFirstScoresThem) {
  const std::string d = test::temp_dir("processes");
  auto r = test::run_shadebench(kSweep + "--processes 3 --out " + d + "/run");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const RunFolder run = read_run_folder(d + "/run");
  EXPECT_EQ(run.finished_processes(), (std::set<uint32_t>{1, 2, 3}));
  std::set<int> pids;
  for (const auto& p : run.meta["processes"]) pids.insert(p["pid"].get<int>());
  EXPECT_EQ(pids.size(), 3u);  // three fresh processes
  for (const auto& c : run.cases) {
    EXPECT_EQ(processes_of(run.frames.at(c.id)), (std::set<uint32_t>{1, 2, 3})) << c.id;
    EXPECT_EQ(run.frames.at(c.id).size(), 9u) << c.id;
    EXPECT_TRUE(c.reference_ms.has_value()) << c.id;  // scored once, by the first
  }
  EXPECT_EQ(run.calibration.size(), 3u * 2u * 3u);
  EXPECT_NE(test::read_file(d + "/run/results.csv").find(",elements,1000,3,"), std::string::npos);  // processes_measured
}

TEST(Resume, MeasuresWhatIsMissingAndAnInterruptedProcessAgain) {
  const std::string d = test::temp_dir("resume"), out = d + "/run";
  ASSERT_EQ(test::run_shadebench(kSweep + "--processes 3 --process 1 --out " + out).exit_status, 0);
  RunFolder after_one = read_run_folder(out);
  // An interrupted process 2: a record without an end and some frames of its own.
  after_one.meta["processes"].push_back({{"index", 2}, {"start", "then"}});
  after_one.frames[after_one.cases[0].id].push_back({2, 1, 0, 1.0, 1.0, 0.0});
  write_tables(after_one);
  write_meta(after_one);

  auto fresh = test::run_shadebench(kSweep + "--processes 3 --out " + out);
  EXPECT_EQ(fresh.exit_status, 2);  // an existing run is never overwritten without --resume
  EXPECT_NE(fresh.err.find("--resume"), std::string::npos) << fresh.err;
  auto other = test::run_shadebench(kSweep + "--processes 3 --lights 8 --resume --out " + out);
  EXPECT_EQ(other.exit_status, 2);
  EXPECT_NE(other.err.find("another configuration (lights"), std::string::npos) << other.err;
  auto again = test::run_shadebench(kSweep + "--processes 3 --process 1 --out " + out);
  EXPECT_EQ(again.exit_status, 2);
  EXPECT_NE(again.err.find("--process: 1 of '" + out + "' is already measured"), std::string::npos) << again.err;

  auto resumed = test::run_shadebench(kSweep + "--processes 3 --resume --out " + out);
  ASSERT_EQ(resumed.exit_status, 0) << resumed.err;
  const RunFolder run = read_run_folder(out);
  EXPECT_EQ(run.finished_processes(), (std::set<uint32_t>{1, 2, 3}));
  for (size_t i = 0; i < run.cases.size(); ++i) {
    EXPECT_EQ(run.frames.at(run.cases[i].id).size(), 9u) << run.cases[i].id;  // process 2 once, from its start
    // The scores and set-up are the first process's, kept, not measured again.
    EXPECT_EQ(run.cases[i].compile_ms, after_one.cases[i].compile_ms);
    EXPECT_EQ(run.cases[i].error->rmse, after_one.cases[i].error->rmse);
  }
  RunFolder moved = read_run_folder(out);  // one folder holds one machine's and one binary's processes
  moved.meta["build"]["binary_hash"] = "another";
  moved.meta["processes"].erase(2);
  moved.drop_process(3);  // its frames too: a folder's frames belong to the processes meta.json lists
  write_tables(moved);
  write_meta(moved);
  auto other_binary = test::run_shadebench(kSweep + "--processes 3 --resume --out " + out);
  EXPECT_EQ(other_binary.exit_status, 2);
  EXPECT_NE(other_binary.err.find("was measured with another binary"), std::string::npos) << other_binary.err;
  auto empty = test::run_shadebench(kSweep + "--processes 3 --process 2 --out " + d + "/empty");
  EXPECT_EQ(empty.exit_status, 2);
  EXPECT_NE(empty.err.find("holds no run yet"), std::string::npos) << empty.err;
}

// An approximation set up by a later process than its sibling (here: its row lost after process 1,
// as a failure or an interruption leaves it) is scored against the sibling's frame that the run folder
// holds (images/CASE.exr): the same shares as when both were scored in one process.
TEST(Resume, AnApproximationIsScoredAgainstASiblingAnEarlierProcessScored) {
  const std::string d = test::temp_dir("resume-sibling"), out = d + "/run";
  const std::string sweep =
      "run --scene spheres --triangles 1e3 --lights 8 --size 64x36 --variants pixel-phong,pixel --frames 1 --min-time 0 --rounds 1 "
      "--draw arrays --processes 2 --quiet --ref-cache none ";
  ASSERT_EQ(test::run_shadebench(sweep + "--process 1 --out " + out).exit_status, 0);
  RunFolder first = read_run_folder(out);
  ASSERT_EQ(first.cases.size(), 2u);
  const CaseResult phong = first.cases[0];
  ASSERT_EQ(phong.variant, "pixel-phong");
  ASSERT_GT(phong.sibling_differ_share.value_or(0), 0.0);
  first.cases.erase(first.cases.begin());
  first.frames.erase(phong.id);
  write_tables(first);
  fs::remove(out + "/images/" + phong.id + ".sibling.heat.png");
  auto resumed = test::run_shadebench(sweep + "--resume --out " + out);
  ASSERT_EQ(resumed.exit_status, 0) << resumed.err;
  const RunFolder run = read_run_folder(out);
  const CaseResult* again = run.find(phong.id);
  ASSERT_NE(again, nullptr);
  EXPECT_EQ(again->sibling_differ_share, phong.sibling_differ_share);
  EXPECT_EQ(again->sibling_error_grew_share, phong.sibling_error_grew_share);
  EXPECT_TRUE(fs::exists(out + "/images/" + phong.id + ".sibling.heat.png"));
  EXPECT_EQ(again->note.find("no sibling comparison"), std::string::npos) << again->note;
}

TEST(Resume, AFolderInterruptedAtAnyPointCanBeContinued) {
  // Killed a little later each time, from before its first file into its set-up and rounds: the folder
  // either holds no run yet or one that --resume completes.
  for (const char* after : {"0.05", "0.2", "0.38"}) {
    const std::string out = test::temp_dir(std::string("kill-") + after) + "/run";
    test::run_shadebench(kSweep + "--out " + out, std::string("timeout -s KILL ") + after);
    // timeout returns when it has sent the signal; the killed process may hold its lock a moment longer,
    // while it exits (and then lingers as a zombie, holding none): wait for the lock itself.
    const int lock = ::open((out + "/.lock").c_str(), O_RDONLY);
    for (int i = 0; i < 500 && lock >= 0 && flock(lock, LOCK_EX | LOCK_NB) != 0; ++i) usleep(10000);
    if (lock >= 0) ::close(lock);
    const bool holds = fs::exists(out + "/meta.json");
    auto r = test::run_shadebench(kSweep + (holds ? "--resume " : "") + "--out " + out);
    ASSERT_EQ(r.exit_status, 0) << "killed after " << after << " s: " << r.err;
    const RunFolder run = read_run_folder(out);
    EXPECT_EQ(run.cases.size(), 6u) << after;
    for (const auto& c : run.cases) EXPECT_EQ(run.frames.at(c.id).size(), 3u) << after << " " << c.id;
  }
}

TEST(Shard, SlicesAreDisjointAndMergeIntoTheWholeSweep) {
  const std::string d = test::temp_dir("shards");
  fs::copy(test::shared_sweep_run(), d + "/all", fs::copy_options::recursive);
  ASSERT_EQ(test::run_shadebench(kSweep + "--processes 2 --shard 1/2 --out " + d + "/s1").exit_status, 0);
  ASSERT_EQ(test::run_shadebench(kSweep + "--processes 2 --shard 2/2 --out " + d + "/s2").exit_status, 0);
  const RunFolder all = read_run_folder(d + "/all"), s1 = read_run_folder(d + "/s1"), s2 = read_run_folder(d + "/s2");
  EXPECT_EQ(s1.cases.size() + s2.cases.size(), all.cases.size());
  for (const auto& c : s1.cases) EXPECT_FALSE(s2.find(c.id)) << c.id;
  auto merged = test::run_shadebench("merge " + d + "/merged/ " + d + "/s1 " + d + "/s2");  // a trailing slash names the folder too
  ASSERT_EQ(merged.exit_status, 0) << merged.err;
  const RunFolder m = read_run_folder(d + "/merged");
  EXPECT_EQ(m.cases.size(), all.cases.size());
  EXPECT_EQ(m.finished_processes(), (std::set<uint32_t>{1, 2, 3, 4}));  // shard 2's processes are 3 and 4
  EXPECT_EQ(processes_of(m.frames.at(s2.cases[0].id)), (std::set<uint32_t>{3, 4}));
  EXPECT_EQ(m.calibration.size(), all.calibration.size() * 4);  // 2 shards of 2 processes
  EXPECT_TRUE(fs::exists(d + "/merged/images/" + s2.cases[0].id + ".heat.png"));
  auto cmp = test::run_shadebench("compare " + d + "/all " + d + "/merged");
  EXPECT_NE(cmp.exit_status, 2) << cmp.err;
  EXPECT_NE(cmp.out.find("6 cases:"), std::string::npos) << cmp.out;

  ASSERT_EQ(test::run_shadebench(kSweep + "--shard 2/2 --out " + d + "/other").exit_status, 0);  // 1 process, not 2
  auto mixed = test::run_shadebench("merge " + d + "/m2 " + d + "/s1 " + d + "/other");
  EXPECT_EQ(mixed.exit_status, 2);
  EXPECT_NE(mixed.err.find("another configuration"), std::string::npos) << mixed.err;
  auto twice = test::run_shadebench("merge " + d + "/m3 " + d + "/s1 " + d + "/s1");
  EXPECT_EQ(twice.exit_status, 2);
  EXPECT_NE(twice.err.find("is given twice"), std::string::npos) << twice.err;
  EXPECT_FALSE(fs::exists(d + "/m3")) << "a refused merge writes nothing";
  fs::copy(d + "/s1", d + "/s1copy", fs::copy_options::recursive);
  auto same_cases = test::run_shadebench("merge " + d + "/m4 " + d + "/s1 " + d + "/s1copy");
  EXPECT_EQ(same_cases.exit_status, 2);
  EXPECT_NE(same_cases.err.find("appears in more than one run"), std::string::npos) << same_cases.err;
  EXPECT_FALSE(fs::exists(d + "/m4")) << "a refused merge writes nothing";
  for (const auto& e : fs::directory_iterator(d)) EXPECT_EQ(e.path().filename().string().find(".m"), std::string::npos) << e.path();
}

TEST(Ab, AlternatesTheBuildsAndComparesThemAsPairs) {
  const std::string d = test::temp_dir("ab") + "/ab";
  auto r = test::run_shadebench(std::string("ab ") + SHADEBENCH_BINARY + " " + SHADEBENCH_BINARY + " --out " + d +
                                " --triangles 1e3 --lights 1 --size 64x36 --variants simple,pixel --frames 2 --min-time 0 --rounds 1 "
                                "--processes 3 --ref-cache none");
  // Three pairs can never reach Holm's level: inconclusive, never a pass.
  EXPECT_EQ(r.exit_status, 3) << r.err << r.out;
  EXPECT_NE(r.out.find("design: paired"), std::string::npos) << r.out;
  // 2 / 2^10 < 0.01 / 3; unless this loaded machine changed speed within every tiny pair, which leaves none to test.
  if (r.out.find("pairs: 0 of 3 kept") == std::string::npos)
    EXPECT_NE(r.out.find("over 3 tests (Holm), which needs 10 pairs"), std::string::npos) << r.out;
  else
    EXPECT_NE(r.out.find("every pair was left out"), std::string::npos) << r.out;
  const auto ab = nlohmann::json::parse(test::read_file(d + "/ab.json"));
  const auto config = read_run_folder(d + "/a").meta["config"];
  EXPECT_EQ(config["preset"], "ci");  // under any run options, unless another preset is given
  EXPECT_EQ(config["processes"], 3);
  EXPECT_EQ(config["cpus"], "last");
  EXPECT_EQ(ab["order"], (nlohmann::json{"a1", "b1", "b2", "a2", "a3", "b3"}));
  for (const char* side : {"/a", "/b"}) EXPECT_EQ(read_run_folder(d + side).finished_processes(), (std::set<uint32_t>{1, 2, 3}));
  EXPECT_NE(test::read_file(d + "/compare.json").find("\"paired\": true"), std::string::npos);
  EXPECT_EQ(test::read_file(d + "/compare.txt"), r.out.substr(0, test::read_file(d + "/compare.txt").size()));
  auto reused = test::run_shadebench(std::string("ab ") + SHADEBENCH_BINARY + " " + SHADEBENCH_BINARY + " --out " + d);
  EXPECT_EQ(reused.exit_status, 2);
  EXPECT_NE(reused.err.find("already holds an ab comparison"), std::string::npos) << reused.err;
  EXPECT_EQ(test::run_shadebench("ab /nonexistent " + std::string(SHADEBENCH_BINARY)).exit_status, 2);
  // A build whose options expand otherwise (here a wrapper adding --frames 4) is refused after the first pair.
  const std::string wrapper = test::temp_dir("wrapper") + "/other-shadebench";
  std::ofstream(wrapper) << "#!/bin/sh\nexec " << SHADEBENCH_BINARY << " \"$@\" --frames 4\n";
  fs::permissions(wrapper, fs::perms::owner_all);
  auto differ = test::run_shadebench(std::string("ab ") + SHADEBENCH_BINARY + " " + wrapper + " --out " + d + "2 " +
                                     "--triangles 1e3 --lights 1 --size 64x36 --variants simple --frames 2 --min-time 0 --rounds 1 "
                                     "--processes 3 --ref-cache none");
  EXPECT_EQ(differ.exit_status, 2);
  EXPECT_NE(differ.err.find("expand the run options differently (frames: 2 in a, 4 in b)"), std::string::npos) << differ.err;
}

TEST(Backends, OsMesaRunsTheSameSweep) {
  const std::string out = test::temp_dir("osmesa") + "/run";
  auto r = test::run_shadebench(kSweep + "--triangles 1e3 --variants vertex --backend osmesa --out " + out);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const RunFolder run = read_run_folder(out);
  EXPECT_EQ(run.cases[0].backend, "osmesa");
  EXPECT_EQ(run.cases[0].status, CaseStatus::Ok);
}

TEST(Backends, TheGpuClockRunsTimerQueriesEvenOnLlvmpipe) {
  const std::string out = test::temp_dir("gpuclock") + "/run";
  auto r = test::run_shadebench(kSweep + "--triangles 1e3 --variants pixel --clock gpu --no-error --out " + out);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const RunFolder run = read_run_folder(out);
  EXPECT_EQ(run.cases[0].clock, "gpu");
  EXPECT_EQ(run.frames.at(run.cases[0].id).size(), 3u);
  EXPECT_NE(test::read_file(out + "/results.csv").find(",gpu,rgba8,"), std::string::npos);
}

// The room renders through every variant (its faces' planar charts and its spheres' feed the lightmap),
// closed: nearly every pixel covered, finite, close to the reference.
TEST(Scenes, TheRoomRendersThroughEveryVariant) {
  const std::string out = test::temp_dir("room") + "/run";
  auto r = test::run_shadebench(
      "run --scene room --triangles 3e3 --lights 2 --size 64x36 --variants simple,vertex,pixel,lightmap "
      "--frames 1 --min-time 0 --rounds 1 --quiet --ref-cache none --draw arrays --out " +
      out);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const RunFolder run = read_run_folder(out);
  ASSERT_EQ(run.cases.size(), 4u);
  for (const auto& c : run.cases) {
    EXPECT_EQ(c.status, CaseStatus::Ok) << c.id << ": " << c.note;
    EXPECT_GT(*c.coverage, 0.99) << c.id;
    EXPECT_EQ(*c.nan_pixels, 0u) << c.id;
    EXPECT_GT(c.error->interior_psnr_db, 25.0) << c.id;
  }
}

// The bake cache (beside the reference cache): a second run loads the bake (bake_cache hit, the same
// image); other lights, or a corrupted file, bake again.
TEST(BakeCache, ASecondRunLoadsTheBakeAndAMovedLightBakesAgain) {
  const std::string dir = test::temp_dir("bake-cache");
  auto run = [&](const std::string& name, const std::string& lights) {
    auto r = test::run_shadebench("run --scene spheres --triangles 2e3 --lights " + lights +
                                  " --size 64x36 --variants lightmap "
                                  "--frames 1 --min-time 0 --rounds 1 --quiet --draw arrays --ref-cache " +
                                  dir + "/cache/reference " + "--out " + dir + "/" + name);
    EXPECT_EQ(r.exit_status, 0) << r.err;
    return read_run_folder(dir + "/" + name).cases.at(0);
  };
  const CaseResult first = run("a", "1"), second = run("b", "1"), other = run("c", "2");
  EXPECT_EQ(first.bake_cache, "miss");
  EXPECT_EQ(second.bake_cache, "hit");
  EXPECT_EQ(other.bake_cache, "miss");  // another light set: another bake
  EXPECT_EQ(second.error->interior_psnr_db, first.error->interior_psnr_db);
  EXPECT_TRUE(second.bake_ms.has_value());
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir + "/cache/lightmap")) files.push_back(e.path());
  ASSERT_EQ(files.size(), 2u);
  for (const auto& f : files) {  // flip a byte in the payload of each: never trusted
    std::fstream io(f, std::ios::in | std::ios::out | std::ios::binary);
    io.seekg(100);
    const char c = static_cast<char>(io.get());
    io.seekp(100);
    io.put(static_cast<char>(~c));
  }
  EXPECT_EQ(run("d", "1").bake_cache, "miss");
  // One light moved by 1 unit bakes again; put back, it is a hit.
  auto room =
      [&](const std::string& name, double x) {
        std::ofstream(dir + "/" + name + ".json")
            << R"({"name": "lit", "generator": "room", "shadows": true, "lights": {"list": [{"position": [)" << x << R"(, 2.5, 0]}]}})";
        auto r = test::run_shadebench("run --scene " + dir + "/" + name +
                                      ".json --triangles 2e3 --size 64x36 --variants lightmap --no-timing "
                                      "--quiet --ref-cache " +
                                      dir + "/cache/reference --out " + dir + "/" + name + "-run");
        EXPECT_EQ(r.exit_status, 0) << r.err;
        return read_run_folder(dir + "/" + name + "-run").cases.at(0).bake_cache;
      };
  EXPECT_EQ(room("at0", 0.0), "miss");
  EXPECT_EQ(room("at0again", 0.0), "hit");
  EXPECT_EQ(room("at1", 1.0), "miss");
}

TEST(Scenes, AMeshGetsItsOwnChartsAndBakes) {
  const std::string dir = test::temp_dir("meshcharts");
  std::ofstream(dir + "/tet.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  auto r = test::run_shadebench(
      "run --lights 1 --size 64x36 --frames 3 --min-time 0 --rounds 1 --quiet --ref-cache none "
      "--variants pixel,lightmap --scene " +
      dir + "/tet.obj --out " + dir + "/run");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const RunFolder run = read_run_folder(dir + "/run");
  ASSERT_EQ(run.cases.size(), 2u);
  EXPECT_EQ(run.cases[0].triangles, 4u);  // the file's own count, not a preset's
  for (const auto& c : run.cases) EXPECT_EQ(c.status, CaseStatus::Ok) << c.id << ": " << c.note;
  EXPECT_GT(*run.cases[1].lightmap_texels, 0u);  // four faces at 90 degrees or more apart: four charts
  EXPECT_GT(run.cases[1].error->interior_psnr_db, 20.0);
}

// The lightmap's quality against its density (docs/benchmarks.md, Lightmaps; here at 160x90): on room-diffuse (no
// shadows, no specular: the reference holds what a lightmap can) stored in RGBA32F, interior PSNR
// grows by 9 to 15 dB per doubling from 2 to 16 (the default) texels per unit (bilinear error falls as
// h^2, 12 dB); with shadows on the room, the lightmap beats pixel, which has none.
TEST(Lightmap, ErrorFallsWithDensityAndShadowsAreWhereTheLightmapWins) {
  const std::string dir = test::temp_dir("lmcurve");
  auto r = test::run_shadebench(
      "run --scene room-diffuse --triangles 2e5 --lights 8 --size 160x90 --variants lightmap "
      "--lightmap-density 2,4,8,16 --lightmap-format rgba32f --no-timing --quiet --ref-cache none --out " +
      dir + "/curve");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const RunFolder curve = read_run_folder(dir + "/curve");
  ASSERT_EQ(curve.cases.size(), 4u);
  EXPECT_EQ(curve.meta["config"]["lightmap_format"], "rgba32f");
  for (size_t i = 0; i + 1 < curve.cases.size(); ++i) {
    EXPECT_EQ(*curve.cases[i + 1].lightmap_density, 2 * *curve.cases[i].lightmap_density);
    const double gain = curve.cases[i + 1].error->interior_psnr_db - curve.cases[i].error->interior_psnr_db;
    EXPECT_GE(gain, 9.0) << curve.cases[i + 1].id;
    EXPECT_LE(gain, 15.0) << curve.cases[i + 1].id;
  }
  r = test::run_shadebench(
      "run --scene room --triangles 2e5 --lights 8 --size 160x90 --variants lightmap,pixel --no-timing --quiet "
      "--ref-cache none --out " +
      dir + "/shadows");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const RunFolder shadows = read_run_folder(dir + "/shadows");
  ASSERT_EQ(shadows.cases.size(), 2u);
  EXPECT_GT(shadows.cases[0].error->interior_psnr_db, shadows.cases[1].error->interior_psnr_db + 10.0);
  EXPECT_NE(shadows.cases[0].note.find("shadow rays"), std::string::npos);
}

TEST(Scenes, AnAlbedoTextureResolvesAgainstItsSceneFileAndCounts) {
  const std::string dir = test::temp_dir("albedoscene");
  save_png_rgb8(2, 2, std::vector<unsigned char>(12, 200), "test texture", dir + "/tex.png");
  std::ofstream(dir + "/s.json") << R"({"generator": "spheres", "params": {"sphere_material": {"albedo_texture": "tex.png"}}})";
  auto ok = test::run_shadebench("run --scene " + dir +
                                 "/s.json --triangles 1e4 --lights 2 --size 96x54 --variants pixel,lightmap "
                                 "--no-timing --quiet --ref-cache none --out " +
                                 dir + "/run");
  ASSERT_EQ(ok.exit_status, 0) << ok.err;
  const RunFolder run = read_run_folder(dir + "/run");
  EXPECT_GT(run.cases[0].error->interior_psnr_db, 40.0);
  EXPECT_GT(*run.cases[0].texture_bytes, 0u);  // the albedo counts
  // Two textures of a scene are two layers of one array: a 2 x 2 file beside the room's 256 x 256
  // bricks is refused in one line naming the field; two of one size render.
  std::ofstream(dir + "/room.json") << R"({"generator": "room", "params": {"floor_material": {"albedo_texture": "tex.png"}}})";
  auto bad = test::run_shadebench("run --scene " + dir + "/room.json --lights 1 --size 64x36 --no-timing --quiet --out " + dir + "/bad");
  EXPECT_EQ(bad.exit_status, 2);
  EXPECT_NE(bad.err.find("field 'params.floor_material.albedo_texture': a 2x2 texture, but the wall_material's is 256x256"),
            std::string::npos)
      << bad.err;
  EXPECT_FALSE(fs::exists(dir + "/bad"));
  std::ofstream(dir + "/two.json")
      << R"({"generator": "spheres", "params": {"sphere_material": {"albedo_texture": "tex.png"}, "ground_material": {"albedo_texture": "other.png"}}})";
  save_png_rgb8(2, 2, std::vector<unsigned char>{255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255}, "test texture", dir + "/other.png");
  ok = test::run_shadebench("run --scene " + dir +
                            "/two.json --triangles 1e4 --lights 2 --size 96x54 --variants pixel,vertex,lightmap "
                            "--no-timing --quiet --ref-cache none --out " +
                            dir + "/two");
  ASSERT_EQ(ok.exit_status, 0) << ok.err;
  for (const auto& c : read_run_folder(dir + "/two").cases) {
    EXPECT_EQ(*c.texture_bytes - (c.variant == "lightmap" ? *c.lightmap_texels * 8 : 0), 2u * 2 * 2 * 12) << c.id;  // two layers
    EXPECT_GT(c.error->interior_psnr_db, c.variant == "pixel" ? 40.0 : 25.0) << c.id;
  }
}

}  // namespace
}  // namespace shadebench

namespace shadebench {
namespace {
// `--variants approximations` runs every approximation beside vertex and pixel; each is scored against
// its sibling's frame too (a heatmap, and the shares that differ by more than 1/255); on spheres at 1e5
// triangles and 8 lights none is closer to the reference than its sibling, and the ungated specular
// (the seeded lights all on the camera's side) changes nothing there.
TEST(Approximations, TheGroupRunsBesideItsSiblingsAndIsScoredAgainstThem) {
  const std::string dir = test::temp_dir("approx");
  auto r = test::run_shadebench(
      "run --scene spheres --triangles 1e5 --lights 8 --size 160x90 --variants approximations --no-timing "
      "--quiet --ref-cache none --out " +
      dir + "/run");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const RunFolder run = read_run_folder(dir + "/run");
  std::map<std::string, CaseResult> by;
  for (const auto& c : run.cases) by[c.variant] = c;
  ASSERT_EQ(by.size(), 12u);
  for (const auto& [name, c] : by) {
    const VariantInfo* info = find_variant(name);
    ASSERT_NE(info, nullptr) << name;
    if (!info->approximation()) {
      EXPECT_FALSE(c.sibling_differ_share.has_value()) << name;
      continue;
    }
    ASSERT_TRUE(c.sibling_differ_share.has_value()) << name;
    EXPECT_LE(c.error->interior_psnr_db, by.at(info->exact_sibling).error->interior_psnr_db + 1e-9) << name;
    EXPECT_TRUE(fs::exists(dir + "/run/images/" + c.id + ".sibling.heat.png")) << name;
    EXPECT_EQ(c.sibling_case, by.at(info->exact_sibling).id) << name;
  }
  EXPECT_EQ(*by.at("pixel-ungated-specular").sibling_differ_share, 0.0);
  // The report's approximations table and its row of sibling heatmaps, one per approximation.
  r = test::run_command("/usr/bin/python3 " SHADEBENCH_SOURCE_DIR "/scripts/report.py " + dir + "/run");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const std::string report = test::read_file(dir + "/run/report.html");
  const size_t section = report.find("<h2>Approximations</h2>");
  ASSERT_NE(section, std::string::npos);
  for (const auto& [name, c] : by)
    if (find_variant(name)->approximation()) {
      EXPECT_NE(report.find("images/" + c.id + ".sibling.heat.png", section), std::string::npos) << name;
    }
  // The faults this case shows (docs/design.md, Approximations, names a case for each).
  for (const char* v : {"vertex-phong", "pixel-phong", "vertex-phong-matched", "pixel-phong-matched", "flat", "lecture"})
    EXPECT_GT(*by.at(v).sibling_differ_share, 0.01) << v;
  EXPECT_GT(*by.at("flat").sibling_error_grew_share, 0.01);
  // The cases that show what spheres at 1e5 hides: `backlit` (lights under the ground and behind the
  // spheres: the ungated specular lights the ground through itself), `ground-close` (a wide view low
  // over the ground: the infinite viewer's E is far from the exact one at the image's edges; at 1e3
  // triangles its ground cells are 1.7 units wide under a light 0.8 above them: the interpolated
  // distance), and spheres at 1e3 (coarse rings: the unrenormalised normal).
  struct Fault {
    std::string scene, triangles, variant;
  };
  for (const Fault& f :
       {Fault{"backlit", "1e5", "pixel-ungated-specular"}, Fault{"ground-close", "1e5", "pixel-infinite-viewer"},
        Fault{"ground-close", "1e3", "pixel-interpolated-distance"}, Fault{"spheres --lights 8", "1e3", "pixel-no-renormalize"}}) {
    const std::string out = dir + "/" + f.variant;
    r = test::run_shadebench("run --scene " + f.scene + " --triangles " + f.triangles + " --size 160x90 --variants pixel," + f.variant +
                             " --no-timing --quiet --ref-cache none --out " + out);
    ASSERT_EQ(r.exit_status, 0) << r.err;
    const CaseResult c = read_run_folder(out).cases.at(1);
    EXPECT_EQ(c.variant, f.variant);
    EXPECT_GT(*c.sibling_differ_share, 0.01) << f.scene << " " << f.variant;
  }
  // Timed in 6 processes (the fewest that give a 95% interval), the approximation listed before its
  // sibling: it waits for the sibling's frame to be scored against it, and the time ratio to the
  // sibling and its interval come from the frames of both.
  r = test::run_shadebench(
      "run --scene ground-close --triangles 1e3 --size 160x90 --variants pixel-phong,pixel --frames 2 "
      "--rounds 1 --warmup 0 --min-time 0 --processes 6 --draw arrays --quiet --ref-cache none --out " +
      dir + "/timed");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const CsvTable t = parse_csv(test::read_file(dir + "/timed/results.csv"), "results.csv");
  const auto& row = t.rows.at(0);
  auto cell = [&](const std::vector<std::string>& of, const char* column) { return of[static_cast<size_t>(t.column(column))]; };
  ASSERT_EQ(cell(row, "variant"), "pixel-phong");
  EXPECT_EQ(cell(row, "sibling_case"), cell(t.rows.at(1), "case"));
  EXPECT_GT(std::stod(cell(row, "sibling_differ_share")), 0.01);
  EXPECT_NE(cell(row, "sibling_error_grew_share"), "");
  EXPECT_TRUE(fs::exists(dir + "/timed/images/" + cell(row, "case") + ".sibling.heat.png"));
  EXPECT_EQ(cell(row, "sibling_time_processes"), "6");
  const double ratio = std::stod(cell(row, "sibling_time_ratio"));
  const double lo = std::stod(cell(row, "sibling_time_ratio_lo")), hi = std::stod(cell(row, "sibling_time_ratio_hi"));
  EXPECT_GT(ratio, 0.0);
  EXPECT_LE(lo, ratio);
  EXPECT_LE(ratio, hi);
  EXPECT_EQ(t.rows.at(1)[static_cast<size_t>(t.column("sibling_time_ratio"))], "");  // the exact sibling has none
}
}  // namespace
}  // namespace shadebench
