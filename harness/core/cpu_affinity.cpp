#include "harness/core/cpu_affinity.h"

#include <sched.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "harness/core/input_error.h"

namespace shadebench {

std::vector<int> allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> out;
  if (sched_getaffinity(0, sizeof set, &set) != 0) return out;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) out.push_back(c);
  return out;
}

unsigned worker_count() {
  const size_t allowed = allowed_cpus().size();
  return static_cast<unsigned>(std::clamp<size_t>(allowed, 1, 64));
}

std::string format_cpu_list(const std::vector<int>& cpus) {
  std::string s;
  for (size_t i = 0; i < cpus.size();) {
    size_t j = i;
    while (j + 1 < cpus.size() && cpus[j + 1] == cpus[j] + 1) ++j;
    if (!s.empty()) s += ",";
    s += std::to_string(cpus[i]);
    if (j > i) s += "-" + std::to_string(cpus[j]);
    i = j + 1;
  }
  return s;
}

namespace {
int parse_cpu(const std::string& what, const std::string& list, const std::string& token) {
  if (token.empty() || token.size() > 4 || !std::all_of(token.begin(), token.end(), [](char ch) { return ch >= '0' && ch <= '9'; }))
    throw InputError(what + ": '" + list + "': '" + token + "' is not a CPU number (expected a list such as 0,2-3)");
  return std::stoi(token);
}
}  // namespace

std::vector<int> parse_cpu_list(const std::string& list, const std::string& what) {
  std::vector<int> cpus;
  size_t start = 0;
  while (start <= list.size()) {
    size_t comma = list.find(',', start);
    if (comma == std::string::npos) comma = list.size();
    const std::string item = list.substr(start, comma - start);
    const size_t dash = item.find('-');
    const int lo = parse_cpu(what, list, item.substr(0, dash));
    const int hi = dash == std::string::npos ? lo : parse_cpu(what, list, item.substr(dash + 1));
    if (hi < lo) throw InputError(what + ": '" + list + "': the range '" + item + "' runs backwards");
    for (int c = lo; c <= hi; ++c) cpus.push_back(c);
    start = comma + 1;
  }
  std::sort(cpus.begin(), cpus.end());
  cpus.erase(std::unique(cpus.begin(), cpus.end()), cpus.end());
  return cpus;
}

std::vector<int> resolve_cpus(const std::string& spec, const std::vector<int>& allowed) {
  if (spec == "all") return {};
  const std::string allowed_text = allowed.empty() ? "none" : format_cpu_list(allowed);
  if (spec == "last") {
    if (allowed.empty()) throw InputError("--cpus: 'last': the CPUs this process may run on are unknown");
    return {allowed.back()};
  }
  const std::vector<int> cpus = parse_cpu_list(spec, "--cpus");
  for (int c : cpus)
    if (!std::binary_search(allowed.begin(), allowed.end(), c))
      throw InputError("--cpus: '" + spec + "': CPU " + std::to_string(c) + " is not one this process may run on (" + allowed_text + ")");
  return cpus;
}

void pin_to_cpus(const std::vector<int>& cpus) {
  if (cpus.empty()) return;
  cpu_set_t set;
  CPU_ZERO(&set);
  for (int c : cpus) CPU_SET(c, &set);
  if (sched_setaffinity(0, sizeof set, &set) != 0)
    throw InputError("--cpus: " + format_cpu_list(cpus) + ": sched_setaffinity failed: " + std::strerror(errno));
}

}  // namespace shadebench
