// Run folders: the input is split at lines "@@@@" into meta.json, results.csv, frames.csv and
// calibration.csv; the folder is either read (and then compared with itself, as compare does) or
// refused with one InputError, never a crash, a hang or another exception.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "harness/app/compare/comparison.h"
#include "harness/app/run_folder/run_folder.h"
#include "harness/core/input_error.h"

namespace {
const std::string& folder() {
  static const std::string dir = [] {
    std::string d = "/dev/shm/shadebench-fuzz-" + std::to_string(getpid());
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const char* files[] = {shadebench::kMetaFile, shadebench::kResultsFile, shadebench::kFramesFile, shadebench::kCalibrationFile};
  size_t from = 0;
  for (const char* f : files) {
    const size_t at = text.find("\n@@@@\n", from);
    const std::string part = text.substr(from, at == std::string::npos ? std::string::npos : at + 1 - from);  // with its last newline
    std::ofstream(folder() + "/" + f, std::ios::binary | std::ios::trunc) << part;
    from = at == std::string::npos ? text.size() : at + 6;
  }
  try {
    const shadebench::RunFolder run = shadebench::read_run_folder(folder());
    (void)run.finished_processes();
    (void)run.cpu_count();
    shadebench::CompareOptions options;
    (void)shadebench::compare_runs(run, run, options).exit_status();
  } catch (const shadebench::InputError&) {}
  return 0;
}
