#pragma once
// `run --cpus`: the CPUs the process may run on. Set before any GL context exists: llvmpipe sizes its
// pool of rasteriser threads by the CPUs it may use (Mesa's util_cpu_detect counts sched_getaffinity),
// so on one CPU it has none and rasterises in the calling thread; on several, its threads inherit the
// mask.
//
// Why: on a shared machine each core changes speed on its own, and a process spread over two cores also
// pays for their interplay; a process kept on one core sees one speed state at a time (docs/machine.md).
#include <string>
#include <vector>

namespace shadebench {

// The CPUs this process may run on now (sched_getaffinity), ascending.
std::vector<int> allowed_cpus();

// The threads a pool of CPU work should start: one per CPU this process may use (not the machine's
// count, which taskset and --cpus do not change), at least 1 and at most 64.
unsigned worker_count();

// "all" (leave the mask alone: an empty list), "last" (the highest-numbered allowed CPU: CPU 0 takes
// more of the kernel's housekeeping), or a list such as "1" or "0,2-3". Throws InputError naming
// --cpus and the value for a malformed list or a CPU outside `allowed`.
std::vector<int> resolve_cpus(const std::string& spec, const std::vector<int>& allowed);

// Restricts the calling thread (and the threads it creates afterwards) to `cpus`; an empty list does
// nothing. Throws InputError when the kernel refuses.
void pin_to_cpus(const std::vector<int>& cpus);

std::string format_cpu_list(const std::vector<int>& cpus);  // "0-1,3"
// The inverse: "0-1,3" -> {0, 1, 3}, ascending, once each. Throws InputError naming `what` and the list.
std::vector<int> parse_cpu_list(const std::string& list, const std::string& what);

}  // namespace shadebench
