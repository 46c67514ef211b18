#pragma once
// `shadebench stress`'s options, parsed apart from the GL work (the argument fuzzer reaches every
// refusal). Throws InputError naming the option and the value.
#include <string>
#include <vector>

namespace shadebench {

struct StressOptions {
  std::vector<std::string> variants, only;
  std::string out;
  int size = 256;
  size_t triangles = 20000;
  bool list = false;
  std::string raster = "auto";
};

StressOptions parse_stress_options(const std::vector<std::string>& args);

}  // namespace shadebench
