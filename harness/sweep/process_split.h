#pragma once
// `run --processes N`: the rounds of one run folder measured by N fresh processes in turn.
//
// Why: two runs of one build, in one machine state, differ per case by 0.4-4% of the median (up to
// 10% in one run of 40), about 2.7x what the spread of a run's own rounds predicts (measured on this
// machine, 5 `--preset ci` runs). What a process draws once at its start (heap and JIT code addresses,
// which core each llvmpipe thread settles on) shifts every round it measures, and rounds of one
// process are therefore not independent samples for `compare`. Measuring the rounds in several
// processes averages that draw instead of letting one draw decide a side (the layout effects of
// Mytkowicz et al., "Producing wrong data without doing anything obviously wrong!", ASPLOS 2009).
#include "harness/cli/run_options.h"

namespace shadebench {

// The last round process k (1-based) of n measures out of `rounds`: rounds are split as evenly as
// they go, earlier processes taking the smaller share.
size_t last_round_of_process(size_t k, size_t n, size_t rounds);

// Runs this executable once per process with --stop-after-round and (after the first) --resume on
// one run folder. Returns the exit status: the worst of the processes', 2 when one could not run or
// ended by a signal (and no later process starts).
int run_in_processes(const RunOptions& options);

}  // namespace shadebench
