#pragma once
// compare's suite gate (SuiteTest, comparison.h): the geometric mean of the cases' calibrated ratios
// and Wilcoxon's signed-rank test over the cases.
#include "harness/compare/comparison.h"

namespace shadebench {

// Fills cmp.suite from the cases' suite ratios (ClockTest::suite_ratio); returns whether the suite
// takes part in the tests (enough cases, gate on). Its p-value then joins Holm's family.
bool prepare_suite(Comparison& cmp, const CompareOptions& options);

// The suite's verdict, once its significance is known.
void judge_suite(SuiteTest& suite, const CompareOptions& options);

}  // namespace shadebench
