#include "harness/app/cli/phong_match_command.h"

#include <chrono>
#include <cstdio>

#include "harness/app/cli/parse.h"
#include "harness/core/input_error.h"
#include "harness/core/phong_match.h"

namespace shadebench {

std::string phong_match_usage() {
  return "usage: shadebench phong-match [S ...]\n"
         "  For each Blinn-Phong exponent S (default 1 4 8 16 32 64 128 1000; each in [0, 1e4]), the Phong exponent p\n"
         "  that matches its highlight on the fixed scene of docs/design.md, Approximations (what vertex-phong-matched\n"
         "  and pixel-phong-matched use), the relative L2 difference of the two lobes at p = S and at p, the exponents\n"
         "  the search tried and the milliseconds it took.\n";
}

int run_phong_match(const std::vector<std::string>& args) {
  std::vector<double> values;
  for (const std::string& a : args) {
    const double s = parse_number("phong-match", a);
    if (s < 0.0 || s > 1e4) throw InputError("phong-match: '" + a + "' is outside [0, 1e4]");
    values.push_back(s);
  }
  if (values.empty()) values = {1, 4, 8, 16, 32, 64, 128, 1000};
  std::printf("%10s %12s %8s %14s %14s %6s %8s\n", "s", "p", "p/s", "diff at p=s", "diff at p", "tried", "ms");
  for (double s : values) {
    const auto t0 = std::chrono::steady_clock::now();
    const PhongMatch m = match_phong_exponent(s);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%10.6g %12.6g %8.4f %14.4f %14.4f %6d %8.1f%s\n", s, m.exponent, s > 0 ? m.exponent / s : 0.0, m.error_same,
                m.error_matched, m.evaluations, ms, m.at_range_end ? "  (at the end of the searched range)" : "");
  }
  return 0;
}

}  // namespace shadebench
