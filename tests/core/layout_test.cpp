// The layout is the architecture (docs/design.md, Layout): three layers that depend one way, read here
// from the #include lines of the source tree itself.
//   0 core: harness/core/, scenes/     no GL at all
//   1 GL:   harness/gl/, variants/     contexts, targets, frame timing, the variants
//   2 app:  harness/app/, harness/main.cpp
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <regex>
#include <set>

namespace shadebench {
namespace {
namespace fs = std::filesystem;

int layer_of(const std::string& path) {
  for (const char* p : {"harness/core/", "scenes/"})
    if (path.rfind(p, 0) == 0) return 0;
  for (const char* p : {"harness/gl/", "variants/"})
    if (path.rfind(p, 0) == 0) return 1;
  if (path.rfind("harness/app/", 0) == 0 || path == "harness/main.cpp") return 2;
  return -1;
}

struct Source {
  std::vector<std::string> project, system;  // "quoted" and <angled> includes
};

std::map<std::string, Source> sources() {
  std::map<std::string, Source> out;
  const fs::path root = SHADEBENCH_SOURCE_DIR;
  const std::regex include(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  for (const char* top : {"harness", "scenes", "variants"})
    for (const auto& e : fs::recursive_directory_iterator(root / top)) {
      const std::string ext = e.path().extension().string();
      if (!e.is_regular_file() || (ext != ".h" && ext != ".cpp")) continue;
      Source s;
      std::ifstream in(e.path());
      std::smatch m;
      for (std::string line; std::getline(in, line);)
        if (std::regex_search(line, m, include)) (m[1] == "\"" ? s.project : s.system).push_back(m[2]);
      out[fs::relative(e.path(), root).generic_string()] = s;
    }
  return out;
}

TEST(Layout, EveryFileBelongsToALayerAndIncludesOnlyItsOwnOrLower) {
  const auto all = sources();
  ASSERT_GT(all.size(), 50u);
  for (const auto& [file, s] : all) {
    const int layer = layer_of(file);
    EXPECT_GE(layer, 0) << file << " is in no layer";
    for (const auto& inc : s.project) {
      EXPECT_TRUE(all.count(inc)) << file << " includes " << inc << ", which is not a project header";
      EXPECT_LE(layer_of(inc), layer) << file << " (layer " << layer << ") includes " << inc << " (layer " << layer_of(inc) << ")";
    }
  }
}

TEST(Layout, TheCoreKnowsNoGl) {
  for (const auto& [file, s] : sources())
    if (layer_of(file) == 0)
      for (const auto& inc : s.system)
        for (const char* gl : {"glad/", "EGL/", "GL/", "GLFW/", "OpenImageIO/"})
          if (inc.rfind(gl, 0) == 0 && file != "harness/core/image_io_oiio.cpp") ADD_FAILURE() << file << " includes <" << inc << ">";
}

using Graph = std::map<std::string, std::set<std::string>>;  // a node -> the nodes it needs

// Every cycle a depth-first walk of `g` meets, each as "a -> b -> a".
std::vector<std::string> cycles(const Graph& g) {
  std::map<std::string, int> state;  // 1 on the path, 2 done
  std::vector<std::string> path, found;
  std::function<void(const std::string&)> visit = [&](const std::string& n) {
    state[n] = 1;
    path.push_back(n);
    if (auto it = g.find(n); it != g.end())
      for (const auto& next : it->second) {
        if (state[next] == 1) {
          std::string cycle;
          for (auto p = std::find(path.begin(), path.end(), next); p != path.end(); ++p) cycle += *p + " -> ";
          found.push_back(cycle + next);
        } else if (state[next] == 0) {
          visit(next);
        }
      }
    path.pop_back();
    state[n] = 2;
  };
  for (const auto& [n, needs] : g)
    if (state[n] == 0) visit(n);
  return found;
}

TEST(Layout, NoIncludeCycles) {
  Graph includes;
  for (const auto& [file, s] : sources()) includes[file].insert(s.project.begin(), s.project.end());
  for (const auto& c : cycles(includes)) ADD_FAILURE() << "include cycle: " << c;
}

// A module is a folder (harness/app/compare, variants/common, ...): the folders, too, depend one way, so
// that no two modules need each other (file by file, such a cycle can pass the test above unseen).
TEST(Layout, NoModuleCycles) {
  Graph needs;  // module -> the other modules it includes from
  auto module_of = [](const std::string& path) { return fs::path(path).parent_path().generic_string(); };
  for (const auto& [file, s] : sources())
    for (const auto& inc : s.project)
      if (module_of(inc) != module_of(file)) needs[module_of(file)].insert(module_of(inc));
  ASSERT_GT(needs.size(), 8u);
  for (const auto& c : cycles(needs)) ADD_FAILURE() << "module cycle: " << c;
}

// Writers write, the gate judges: the run folder (its files) and compare (its judgement) each read a
// run's records (harness/app/records) and neither includes the other.
TEST(Layout, TheStoreAndTheGateKnowOnlyTheRecords) {
  const std::pair<std::string, std::string> apart[] = {{"harness/app/run_folder", "harness/app/compare"},
                                                       {"harness/app/compare", "harness/app/run_folder"}};
  size_t checked = 0;
  for (const auto& [file, s] : sources())
    for (const auto& [from, to] : apart)
      if (fs::path(file).parent_path().generic_string() == from) {
        ++checked;
        for (const auto& inc : s.project) EXPECT_NE(fs::path(inc).parent_path().generic_string(), to) << file << " includes " << inc;
      }
  EXPECT_GE(checked, 6u);
}

}  // namespace
}  // namespace shadebench
