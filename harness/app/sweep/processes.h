#pragma once
// `run --processes N`: the processes of one run folder, each a fresh execution of this binary with
// `--process K`, started one after the other. What a process draws once at its start (heap and JIT code
// addresses, where the driver's threads settle) shifts every frame it measures, so a run's processes
// are the independent samples that compare tests (docs/ci.md).
#include <cstdint>
#include <string>
#include <vector>

namespace shadebench {

// Runs `argv` (argv[0] is ignored: this executable runs) with `--process K --out DIR` appended, for
// each K in `processes`. Returns the worst exit status; 2 as soon as one exits 2 or ends by a signal
// (no later one starts).
int run_processes(const std::vector<std::string>& argv, const std::string& out_dir, const std::vector<uint32_t>& processes);

// Runs `program` with `args` and waits: its exit status, or 128 + the signal that ended it. A child
// whose parent dies is stopped too (a cancelled CI job leaves nothing writing into its folder).
// `lock_fd` (>= 0): this process's run lock, kept open in the child and named to it by the
// environment (harness/app/run_folder/run_lock.h), so that the child works under its parent's lock.
int run_child(const std::string& program, const std::vector<std::string>& args, int lock_fd = -1);

}  // namespace shadebench
