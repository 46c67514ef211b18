// Hostile input by class (issue 26): each class's rule, drawn with many members rather than the one
// reproducer that found it. docs/robustness.md lists the rule and the file that enforces each.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "harness/app/cli/run_options.h"
#include "harness/app/run_folder/run_folder.h"
#include "harness/app/sweep/plan.h"
#include "harness/core/csv.h"
#include "harness/core/input_error.h"
#include "scenes/obj_loader.h"
#include "tests/support/process.h"

namespace shadebench {
namespace {
namespace fs = std::filesystem;

#define EXPECT_CONTAINS(text, needle) EXPECT_NE(std::string(text).find(needle), std::string::npos) << (text)

void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

void expect_one_line_refusal(const test::CommandResult& r, const std::string& needle, const std::string& what) {
  EXPECT_EQ(r.exit_status, 2) << what << ": " << r.out << r.err;
  EXPECT_CONTAINS(r.err, needle) << what;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << what << ": " << r.err;
}

// Every file under `dir` (links not followed) with its bytes, and every link with its target.
std::map<std::string, std::string> snapshot(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (auto it = fs::recursive_directory_iterator(dir); it != fs::recursive_directory_iterator(); ++it) {
    const std::string rel = fs::relative(it->path(), dir).string();
    if (it->is_symlink())
      out[rel] = "-> " + fs::read_symlink(it->path()).string();
    else if (it->is_regular_file())
      out[rel] = test::read_file(it->path().string());
    else
      out[rel] = "(folder)";
  }
  return out;
}

// A folder outside every run folder, holding what a write through a link would change: a file of
// every name a run folder has, a temporary that a clean-up would delete, a sub-folder.
std::string outside_folder(const std::string& root, const std::vector<std::string>& names) {
  const std::string out = root + "/outside";
  fs::create_directories(out + "/sub");
  for (const auto& n : names) write(out + "/" + n, "outside's own " + n + "\n");
  write(out + "/.results.csv.tmp-abcdef.csv", "a temporary that is not the run's\n");
  write(out + "/sub/kept", "kept\n");
  return out;
}

// Class 1: a run folder holds data, never a path to follow (harness/core/folder.h). Every entry a run
// folder has, replaced in turn by a link to an outside folder or file: --resume, compare and merge refuse
// it in one line, and nothing outside is written, renamed or deleted.
TEST(RunFolderLinks, EveryEntryReplacedByALinkIsRefusedAndNothingOutsideChanges) {
  const std::string root = test::temp_dir("links");
  const std::string good = test::shared_sweep_run();
  std::vector<std::string> entries;  // relative to the run folder
  for (const auto& e : fs::directory_iterator(good)) entries.push_back(e.path().filename().string());
  for (const char* sub : {kImagesDir, kScenesDir}) {
    std::set<std::string> kinds;  // one file of each kind: .png, .exr, .ids.exr, .ref.exr, .heat.png, .json ...
    for (const auto& e : fs::directory_iterator(fs::path(good) / sub)) {
      const std::string n = e.path().filename().string();
      if (kinds.insert(n.substr(n.find('.'))).second) entries.push_back(std::string(sub) + "/" + n);
    }
  }
  ASSERT_GE(entries.size(), 12u);
  std::vector<std::string> names;
  for (const auto& e : entries) names.push_back(fs::path(e).filename().string());
  const std::string outside = outside_folder(root, names);
  const auto before = snapshot(outside);
  size_t k = 0;
  for (const auto& entry : entries) {
    const std::string run = root + "/run" + std::to_string(k++);
    fs::copy(good, run, fs::copy_options::recursive);
    const fs::path at = fs::path(run) / entry;
    const bool folder = fs::is_directory(at);
    fs::remove_all(at);
    fs::create_symlink(folder ? fs::path(outside) : fs::path(outside) / at.filename(), at);
    expect_one_line_refusal(test::run_shadebench(test::kSweep + "--resume --out " + run), "is a symbolic link", entry + " (--resume)");
    expect_one_line_refusal(test::run_shadebench("compare " + good + " " + run), "is a symbolic link", entry + " (compare)");
    expect_one_line_refusal(test::run_shadebench("merge " + run + "-merged " + run), "is a symbolic link", entry + " (merge)");
    EXPECT_FALSE(fs::exists(run + "-merged")) << entry;
    EXPECT_EQ(snapshot(outside), before) << "a link at " << entry << " led a write, rename or removal outside";
  }
  // The report script, for the folders it reads and the one it writes (plots/).
  for (const std::string entry : {"images", "results.csv", "plots"}) {
    const std::string run = root + "/report-" + entry;
    fs::copy(good, run, fs::copy_options::recursive);
    fs::remove_all(fs::path(run) / entry);
    fs::create_symlink(entry == "results.csv" ? fs::path(outside) / entry : fs::path(outside), fs::path(run) / entry);
    const auto r =
        test::run_command("SHADEBENCH=" SHADEBENCH_BINARY " /usr/bin/python3 " SHADEBENCH_SOURCE_DIR "/scripts/report.py " + run);
    expect_one_line_refusal(r, "is a symbolic link", entry + " (report.py)");
    EXPECT_EQ(snapshot(outside), before) << "report.py through a link at " << entry;
  }
}

// The caches: an entry that is a link is a miss, replaced by the real entry, and what it pointed to
// is left alone.
TEST(RunFolderLinks, ACacheEntryThatIsALinkIsReplacedNotFollowed) {
  const std::string root = test::temp_dir("cache-links");
  const std::string args =
      "run --triangles 1e3 --lights 1 --size 64x36 --variants pixel,lightmap --frames 3 --min-time 0 --rounds 1 "
      "--quiet --ref-cache " +
      root + "/cache/reference ";
  ASSERT_EQ(test::run_shadebench(args + "--out " + root + "/first").exit_status, 0);
  std::vector<fs::path> entries;
  for (const char* sub : {"reference", "lightmap"})
    for (const auto& e : fs::directory_iterator(root + "/cache/" + sub)) entries.push_back(e.path());
  ASSERT_GE(entries.size(), 2u);
  const std::string outside = outside_folder(root, {});
  for (const auto& e : entries) {
    write(outside + "/" + e.filename().string(), "not a cache entry\n");
    fs::remove(e);
    fs::create_symlink(fs::path(outside) / e.filename(), e);
  }
  const auto before = snapshot(outside);
  const auto r = test::run_shadebench(args + "--out " + root + "/second");
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(snapshot(outside), before);
  for (const auto& e : entries) EXPECT_FALSE(fs::is_symlink(e)) << e << " is still a link: the entry was not rewritten";
}

// Class 7: a lock that cannot be talked into. Writing one's own pid into .lock (the old way a child was
// admitted) admits no one: only the descriptor a run hands its children does. A refused start changes
// nothing in the folder: no pid written, no temporary removed.
TEST(RunLock, APidInTheLockFileAdmitsNoOneAndARefusedStartChangesNothing) {
  const std::string root = test::temp_dir("lock");
  const std::string run = root + "/run";
  fs::copy(test::shared_sweep_run(), run, fs::copy_options::recursive);
  write(run + "/.lock", "1\n");
  const auto holder = test::run_command("flock " + run +
                                        "/.lock sleep 4 >/dev/null 2>&1 & sleep 0.3; "
                                        "sh -c 'echo $$ > " +
                                        run + "/.lock; " SHADEBENCH_BINARY " " + test::kSweep + "--resume --out " + run +
                                        "; exit $?'");  // exit: the shell stays shadebench's parent, as a forger's would
  expect_one_line_refusal(holder, "is in use by another shadebench run", "a forged pid");
  test::run_command("sleep 4");  // the holder's flock ends
  write(run + "/.lock", "12345\n");
  write(run + "/images/.x.png.tmp-abcdef.png", "a stale temporary\n");
  const auto other = test::run_shadebench(test::kSweep + "--frames 4 --resume --out " + run);  // another configuration
  expect_one_line_refusal(other, "holds a run of another configuration", "another configuration");
  EXPECT_EQ(test::read_file(run + "/.lock"), "12345\n") << "a refused start rewrote the lock";
  EXPECT_TRUE(fs::exists(run + "/images/.x.png.tmp-abcdef.png")) << "a refused start removed a temporary";
  // Refused by the process's own checks (the machine and binary a folder holds), after the run's: a
  // two-process run whose second process is missing, its first measured by "another" binary.
  const std::string two = root + "/two";
  ASSERT_EQ(test::run_shadebench(test::kSweep + "--processes 2 --out " + two).exit_status, 0);
  RunFolder moved = read_run_folder(two);
  moved.meta["build"]["binary_hash"] = "another";
  moved.meta["processes"].erase(1);
  moved.drop_process(2);
  write_tables(moved);
  write_meta(moved);
  write(two + "/.lock", "12345\n");
  write(two + "/images/.x.png.tmp-abcdef.png", "a stale temporary\n");
  const auto refused = test::run_shadebench(test::kSweep + "--processes 2 --resume --out " + two);  // after its "resuming" line
  EXPECT_EQ(refused.exit_status, 2) << refused.err;
  EXPECT_CONTAINS(refused.err, "was measured with another binary");
  EXPECT_EQ(test::read_file(two + "/.lock"), "12345\n") << "a start refused by its process rewrote the lock";
  EXPECT_TRUE(fs::exists(two + "/images/.x.png.tmp-abcdef.png")) << "a start refused by its process removed a temporary";
  // The processes a run starts still work under its lock (handed down as a descriptor).
  const std::string three = root + "/three";
  const auto r = test::run_shadebench(test::kSweep + "--processes 3 --out " + three);
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(read_run_folder(three).finished_processes(), (std::set<uint32_t>{1, 2, 3}));
}

// Class 4: readers accept only what the writer can produce, column by column. The ranges below are
// worked out from what each column means (a time, a share, a ratio, a decibel figure), independently of
// the reader's own table.
TEST(RunFolderReader, EveryColumnTakesOnlyWhatTheWriterMakes) {
  const std::string root = test::temp_dir("columns");
  const std::string good = test::shared_sweep_run();
  const CsvTable results = parse_csv(test::read_file(good + "/results.csv"), "results.csv");
  struct Expect {
    const char* column;
    std::vector<std::string> refused, accepted;
  };
  const std::vector<std::string> never = {"nan", "-inf", "x", "1.5e", " 1"};
  const std::vector<Expect> expects = {
      {"rmse", {"inf", "-1"}, {"0", "0.25"}},
      {"mae", {"inf", "-0.5"}, {"0"}},
      {"max_abs_err", {"inf", "-1"}, {"3"}},
      {"interior_rmse", {"inf", "-1"}, {"0", "0.1"}},
      {"psnr_db", {"-3"}, {"inf", "0", "120"}},
      {"interior_psnr_db", {"-0.5"}, {"inf", "40"}},
      {"ssim", {"inf", "1.5", "-2"}, {"-1", "1", "0.9"}},
      {"flip_mean", {"inf", "1.01", "-0.1"}, {"0", "1"}},
      {"coverage", {"inf", "2", "-0.1"}, {"0", "0.5"}},
      {"compile_ms", {"inf", "-1"}, {"0", "12.5"}},
      {"reference_ms", {"inf", "-1"}, {"3"}},
      {"lights_shaded_avg", {"inf", "-1"}, {"0", "4"}},
      {"triangles", {"inf", "-1", "1.5"}, {"2000"}},
      {"width", {"inf", "-1", "2.5", "0", "16385", "4294967360"}, {"64"}},
      {"height", {"16385"}, {"36"}},
      {"lights", {"1025"}, {"1", "1024"}},
      {"ref_spp", {"17", "1e3"}, {"1", "16"}},
      {"max_abs_err_x", {"16385", "4294967296"}, {"0"}},
      {"clock", {"gpu", "sometimes"}, {"wall"}},
      {"draw_path", {"sideways"}, {"arrays", "elements"}},
      {"specialization", {"folded"}, {"uniform", "n/a"}},
      {"color_format", {"rgba64"}, {"rgba8"}},
  };
  size_t k = 0;
  for (const auto& e : expects) {
    const int col = results.column(e.column);
    ASSERT_GE(col, 0) << e.column;
    std::vector<std::pair<std::string, bool>> values;
    for (const auto& v : never) values.push_back({v, false});
    for (const auto& v : e.refused) values.push_back({v, false});
    for (const auto& v : e.accepted) values.push_back({v, true});
    for (const auto& [value, ok] : values) {
      const std::string dir = root + "/c" + std::to_string(k++);
      fs::copy(good, dir, fs::copy_options::recursive);
      CsvTable t = results;
      for (auto& row : t.rows)
        if (!row[static_cast<size_t>(col)].empty()) row[static_cast<size_t>(col)] = value;
      write(dir + "/results.csv", to_csv(t));
      std::string error;
      try {
        (void)read_run_folder(dir);
      } catch (const InputError& x) {
        error = x.what();
      }
      if (ok)
        EXPECT_EQ(error, "") << e.column << " = " << value;
      else
        EXPECT_CONTAINS(error, std::string("column '") + e.column + "'") << e.column << " = '" << value << "' was accepted";
      fs::remove_all(dir);
    }
  }
  // The gate itself: an impossible error in the new run is bad input (2), never a verdict; the report
  // refuses it too (through shadebench check, the one reader).
  for (const char* value : {"nan", "inf", "-1"}) {
    const std::string dir = root + "/gate-" + value;
    fs::copy(good, dir, fs::copy_options::recursive);
    CsvTable t = results;
    t.rows[0][static_cast<size_t>(t.column("interior_rmse"))] = value;
    write(dir + "/results.csv", to_csv(t));
    expect_one_line_refusal(test::run_shadebench("compare " + good + " " + dir), "column 'interior_rmse'", value);
    expect_one_line_refusal(test::run_shadebench("check " + dir), "column 'interior_rmse'", value);
  }
  const auto report = test::run_command("SHADEBENCH=" SHADEBENCH_BINARY " /usr/bin/python3 " SHADEBENCH_SOURCE_DIR "/scripts/report.py " +
                                        root + "/gate-nan");
  expect_one_line_refusal(report, "column 'interior_rmse'", "report.py");
}

// Frames: a process meta.json does not list, an index past its type, a duplicate row: refused by every
// reader, merge included; a merge that misses a shard is refused unless --partial.
TEST(RunFolderReader, FramesOfUnlistedProcessesDuplicatesAndMissingShardsAreRefused) {
  const std::string root = test::temp_dir("frames");
  const std::string good = test::shared_sweep_run();
  const std::string frames = test::read_file(good + "/frames.csv");
  const std::string first_row = frames.substr(frames.find('\n') + 1, frames.find('\n', frames.find('\n') + 1) - frames.find('\n'));
  auto with_frames = [&](const std::string& name, const std::string& text) {
    const std::string dir = root + "/" + name;
    fs::copy(good, dir, fs::copy_options::recursive);
    write(dir + "/frames.csv", text);
    return dir;
  };
  auto set_process = [&](const std::string& p) {
    CsvTable t = parse_csv(frames, "frames.csv");
    t.rows[0][1] = p;
    return to_csv(t);
  };
  for (const auto& [name, text, needle] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"unlisted", set_process("7"), "process 7 is not in meta.json's processes"},
           {"past-uint32", set_process("4294967297"), "is past the largest index"},
           {"duplicate", frames + first_row, "appears twice"},
       }) {
    const std::string dir = with_frames(name, text);
    expect_one_line_refusal(test::run_shadebench("compare " + good + " " + dir), needle, name + " (compare)");
    expect_one_line_refusal(test::run_shadebench("merge " + dir + "-m " + dir), needle, name + " (merge)");
    EXPECT_FALSE(fs::exists(dir + "-m"));
  }
  ASSERT_EQ(test::run_shadebench(test::kSweep + "--shard 1/3 --out " + root + "/s1").exit_status, 0);
  ASSERT_EQ(test::run_shadebench(test::kSweep + "--shard 3/3 --out " + root + "/s3").exit_status, 0);
  expect_one_line_refusal(test::run_shadebench("merge " + root + "/m " + root + "/s1 " + root + "/s3"), "shard 2/3 is missing", "a shard");
  EXPECT_FALSE(fs::exists(root + "/m"));
  // A shard count the writer never makes (it stops at 10000): refused, not counted up to.
  for (const char* shard : {"1/1000000000000000", "1/-1", " 1/3", "1/3x"}) {
    const std::string forged = root + "/forged";
    fs::remove_all(forged);
    fs::copy(root + "/s1", forged, fs::copy_options::recursive);
    RunFolder r = read_run_folder(forged);
    r.meta["config"]["shard"] = shard;
    write_meta(r);
    expect_one_line_refusal(test::run_shadebench("merge " + root + "/mf " + forged), "field 'config.shard'", shard);
  }
  const auto partial = test::run_shadebench("merge --partial " + root + "/m " + root + "/s1 " + root + "/s3");
  ASSERT_EQ(partial.exit_status, 0) << partial.err;
  EXPECT_TRUE(read_run_folder(root + "/m").meta.value("merged_partial", false));
}

// Class 5: exit status and stderr tell the truth. merge into the current folder is refused before it
// writes; a file that cannot be written because a folder is there says so (not "Success"); a name with
// control characters is printed escaped, on one line.
TEST(Messages, MergeIntoTheCurrentFolderWritingOntoAFolderAndControlCharacters) {
  const std::string root = test::temp_dir("messages");
  fs::create_directories(root + "/here");
  const auto r = test::run_command("cd " + root + "/here && " SHADEBENCH_BINARY " merge . " + test::shared_sweep_run());
  expect_one_line_refusal(r, "is the current folder or holds it", "merge .");
  EXPECT_TRUE(fs::is_empty(root + "/here"));
  const auto parent = test::run_command("cd " + root + "/here && " SHADEBENCH_BINARY " merge .. " + test::shared_sweep_run());
  expect_one_line_refusal(parent, "is the current folder or holds it", "merge ..");
  fs::create_directories(root + "/a-folder");
  const auto onto =
      test::run_shadebench("compare " + test::shared_sweep_run() + " " + test::shared_sweep_run() + " --json " + root + "/a-folder");
  EXPECT_EQ(onto.exit_status, 2) << onto.err;
  EXPECT_CONTAINS(onto.err, "a-folder: cannot write (a folder is there)");
  EXPECT_EQ(onto.err.find("Success"), std::string::npos) << onto.err;
  for (const std::string name : {"two\nlines", "tab\there", "bell\a", "esc\x1b[31m"}) {
    write(root + "/s.json", nlohmann::json({{"name", name}, {"generator", "spheres"}}).dump());
    const auto bad = test::run_shadebench("run --scene " + root + "/s.json --out " + root + "/never");
    expect_one_line_refusal(bad, "field 'name'", "a name with a control character");
    EXPECT_FALSE(fs::exists(root + "/never"));
  }
}

// Class 3: bad input fails before work, exit 2 and nothing written (through the binary; the options'
// table in options_test.cpp draws the members in-process).
TEST(BadInputEarly, RefusedBeforeAnyFolderExists) {
  const std::string root = test::temp_dir("early");
  const std::vector<std::pair<std::string, std::string>> files = {
      {R"({"generator":"spheres","materials":{"nosuch":{"shininess":3}}})", "materials.nosuch"},
      {R"({"generator":"spheres","lights":{"list":[{"position":[0,2,0],"range":1e-20}]}})", "range"},
      {R"({"generator":"spheres","lights":{"attenuation":[1e-40,0,0]}})", "lights.attenuation"},
      {R"({"generator":"spheres","lights":{"count":1.5}})", "lights.count"},
      {R"({"generator":"spheres","placement":{"scale":1e6}})", "--lightmap-density"},
  };
  size_t k = 0;
  for (const auto& [text, needle] : files) {
    const std::string scene = root + "/s" + std::to_string(k) + ".json", out = root + "/out" + std::to_string(k++);
    write(scene, text);
    expect_one_line_refusal(test::run_shadebench(test::kSweep + "--specialize constant --scene " + scene + " --out " + out), needle, text);
    EXPECT_FALSE(fs::exists(out)) << text;
  }
  for (const auto& [args, needle] : std::vector<std::pair<std::string, std::string>>{
           {"--size 10x10", "--size: '10x10': smaller than 11 a side"},
           {"--size 1x1", "--size: '1x1': smaller than 11 a side"},
           {"--specialize constant --lights 1024", "--specialize: constant on scene 'spheres' folds 1024 lights and 10 objects"},
           {"--lightmap-density 1024",
            "--lightmap-density: 1.02e+03 on scene 'spheres' (built-in scene 'spheres') needs at least 3.37e+08"},
           {"--shard 1/100000", "--shard: '1/100000': more than 10000 shards"}}) {
    const std::string out = root + "/out" + std::to_string(k++);
    expect_one_line_refusal(test::run_shadebench("run --variants pixel,lightmap --quiet " + args + " --out " + out), needle, args);
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  for (const std::string command : {"stress --out ''", "ab " SHADEBENCH_BINARY " " SHADEBENCH_BINARY " --out ''"}) {
    const auto r = test::run_command("cd " + root + " && " SHADEBENCH_BINARY " " + command);
    expect_one_line_refusal(r, "--out: '' is not a folder", command);
  }
  const auto empty = test::run_command("cd " + root + " && " SHADEBENCH_BINARY " run --out '' --quiet");
  expect_one_line_refusal(empty, "--out: '' is not a folder", "--out ''");
  EXPECT_FALSE(fs::exists(root + "/results")) << "--out '' wrote the default folder";
}

// A path the system cannot look up (a name past NAME_MAX, a loop of links), wherever a user names one:
// one line naming it and the system's reason, never another exception (the argument fuzzer found the
// first: `--scene /sp<300 bytes>`, which std::filesystem::exists threw on).
TEST(BadInputEarly, PathsTheSystemCannotLookUpAreOneLine) {
  const std::string root = test::temp_dir("lookup");
  const std::string longname = root + "/" + std::string(300, 'n');
  fs::create_symlink(root + "/loop-b", root + "/loop-a");
  fs::create_symlink(root + "/loop-a", root + "/loop-b");
  const std::string loop = root + "/loop-a/x";
  for (const std::string& bad : {longname, loop}) {
    const std::string why = bad == loop ? "Too many levels of symbolic links" : "File name too long";
    write(root + "/obj.json", nlohmann::json({{"generator", "mesh"}, {"params", {{"file", bad + ".obj"}}}}).dump());
    write(root + "/tex.json",
          nlohmann::json({{"generator", "spheres"}, {"params", {{"ground_material", {{"albedo_texture", bad + ".png"}}}}}}).dump());
    for (const auto& [args, needle] : std::vector<std::pair<std::string, std::string>>{
             {"run --scene " + bad + ".json", "cannot look up the scene file (" + why + ")"},
             {"run --scene " + bad + ".obj", "cannot look up the OBJ file (" + why + ")"},
             {"run --scene " + root + "/obj.json", "field 'params.file': " + bad + ".obj: cannot look up the OBJ file (" + why + ")"},
             {"run --scene " + root + "/tex.json", "cannot look up the albedo texture (" + why + ")"},
             {"diff " + bad + ".png " + bad + ".png", "cannot look up the image (" + why + ")"},
         })
      expect_one_line_refusal(test::run_shadebench(args), needle, args);
  }
  for (const std::string& args : {"run --quiet --out " + longname, "stress --out " + longname, "merge " + longname + " " + root})
    expect_one_line_refusal(test::run_shadebench(args), "a path longer than the system allows", args);
}

// Class 6: numbers parse exactly; OBJ as exporters write it. Each form of one cube loads to the same
// triangles; junk after a number is refused, naming the line.
TEST(ObjForms, WhatExportersWriteLoadsAndJunkIsRefused) {
  const std::string v = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";
  const std::string f = "f 1 2 3 4\nf 5 8 7 6\nf 1 5 6 2\nf 2 6 7 3\nf 3 7 8 4\nf 5 1 4 8\n";
  auto load = [](const std::string& text) {
    std::istringstream in(text);
    return parse_obj(in, "cube.obj");
  };
  const Mesh plain = load(v + f);
  ASSERT_EQ(plain.triangle_count(), 12u);
  std::string comments, continued;
  for (std::istringstream in(v + f); std::getline(in, comments);) continued += comments + "  # a trailing comment\n";
  std::string split_faces = v;
  for (std::istringstream in(f); std::getline(in, comments);) split_faces += comments.substr(0, 6) + " \\\n  " + comments.substr(6) + "\n";
  std::string crlf;
  for (char c : v + f) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const std::vector<std::pair<std::string, std::string>> forms = {
      {"trailing comments", continued},
      {"a UTF-8 BOM", "\xEF\xBB\xBF" + v + f},
      {"CRLF line ends", crlf},
      {"line continuation", split_faces},
      {"vt and vn before v", "vt 0 0\nvt 1 0 0\nvn 0 0 1\n" + v + f},
      {"statements a triangle renderer skips", "mtllib a.mtl\no cube\ng side\ns 1\nusemtl grey\n" + v + "l 1 2\np 3\n" + f},
      {"v with w, and with colours", "v 0 0 0 1\n" + v.substr(8, 8) + "v 1 1 0 0.5 0.5 0.5\n" + v.substr(24) + f},
  };
  for (const auto& [what, text] : forms) {
    Mesh m;
    try {
      m = load(text);
    } catch (const InputError& e) {
      ADD_FAILURE() << what << ": " << e.what();
      continue;
    }
    EXPECT_EQ(m.triangle_count(), plain.triangle_count()) << what;
    EXPECT_EQ(m.positions, plain.positions) << what;
  }
  for (const auto& [what, text, needle] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"junk after a coordinate", "v 0 0 0x\n" + v.substr(8) + f, "cube.obj:1: malformed or non-finite 'v' statement ('0x')"},
           {"too few coordinates", "v 0 0\n" + v.substr(8) + f, "cube.obj:1: 'v' takes 3 to 7 numbers, not 2"},
           {"junk after a corner", v + "f 1 2 3x\n", "cube.obj:9: malformed face corner '3x'"},
           {"a normal with a fourth number", "vn 0 0 1 1\n" + v + f, "cube.obj:1: 'vn' takes 3 numbers, not 4"},
       }) {
    try {
      (void)load(text);
      ADD_FAILURE() << what << ": accepted";
    } catch (const InputError& e) {
      EXPECT_CONTAINS(e.what(), needle) << what;
    }
  }
}

}  // namespace
}  // namespace shadebench
