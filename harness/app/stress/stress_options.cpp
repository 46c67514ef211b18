#include "harness/app/stress/stress_options.h"

#include "harness/app/cli/parse.h"
#include "harness/core/input_error.h"
#include "variants/catalog.h"

namespace shadebench {

StressOptions parse_stress_options(const std::vector<std::string>& args) {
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
      o.out = parse_folder(a, value());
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

}  // namespace shadebench
