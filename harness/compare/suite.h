#pragma once
// compare's suite gate (SuiteTest, comparison.h): the matched cases together as one workload per round.
#include <vector>

#include "harness/compare/comparison.h"
#include "harness/compare/machine_state.h"

namespace shadebench {

// Per matched case, its round samples in each run (round_samples on the first gating clock, with the
// calibration when calibrating).
struct SuiteInput {
  std::vector<std::vector<RoundSample>> base, fresh;
};

// Fills the suite's numbers; returns whether it takes part in the tests (enough cases and rounds, gate
// on). Its p-value then joins Holm's family.
bool prepare_suite(SuiteTest& suite, const SuiteInput& input, const CompareOptions& options);

// The suite's verdict, once its significance is known.
void judge_suite(SuiteTest& suite, const CompareOptions& options);

}  // namespace shadebench
