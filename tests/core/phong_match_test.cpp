// The matched Phong exponent's search (harness/core/phong_match.h): its integral against closed forms
// worked out by hand, and its result against the rule of thumb and its own neighbourhood.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "harness/core/phong_match.h"

namespace shadebench {
namespace {
constexpr double kPi = 3.14159265358979323846;

// With the light on the view axis, N.H = cos(theta) and R.E = cos(2 theta) for N at theta from it, and
// the integral over the hemisphere has closed forms. s = 0, p = 1: pi - 2 pi / 4 + pi / 6 = 2 pi / 3
// (the cross term 2 pi int cos(2t) cos(t) sin(t) dt over [0, pi/4] is pi / 4; the Phong term pi / 6).
// s = 2, p = 1: 2 pi / 6 + pi / 6 - 2 (5 pi / 24) = pi / 12 (the cross term's integral of
// c^3 (2 c^2 - 1) dc over [1 / sqrt 2, 1] is 5 / 48).
TEST(PhongMatch, TheLobeIntegralMatchesClosedForms) {
  EXPECT_NEAR(lobe_difference(0.0, 1.0, 0.0), 2.0 * kPi / 3.0, 1e-5);
  EXPECT_NEAR(lobe_difference(2.0, 1.0, 0.0), kPi / 12.0, 1e-5);
  EXPECT_EQ(lobe_difference(0.0, 0.0, 1.0), 0.0);  // both factors are 1 wherever they are added
}

// Phong needs about a quarter of Blinn-Phong's exponent (on the light's plane R.E = cos(2 theta) against
// N.H = cos(theta): p = s/4 for narrow lobes); the search's minimum beats its neighbours and the lecture's
// same exponent.
TEST(PhongMatch, TheSearchFindsAQuarterAndAMinimum) {
  for (double s : {8.0, 32.0, 128.0, 1000.0}) {
    const PhongMatch m = match_phong_exponent(s);
    EXPECT_GT(m.exponent / s, 0.2) << s;
    EXPECT_LT(m.exponent / s, 0.3) << s;
    EXPECT_LT(m.error_matched, m.error_same / 4.0) << s;
    double at = 0.0, below = 0.0, above = 0.0;
    for (double a : {0.0, kPi / 6.0, kPi / 3.0}) {
      at += lobe_difference(s, m.exponent, a);
      below += lobe_difference(s, m.exponent * 0.98, a);
      above += lobe_difference(s, m.exponent * 1.02, a);
    }
    EXPECT_LT(at, below) << s;
    EXPECT_LT(at, above) << s;
  }
  // An independent numpy implementation (tests/fixtures/phong_match.py: the sphere's orthographic image
  // at 2400 x 2400 pixels, a scan in log p) gives 3.8953 (differences 0.6497 and 0.0738) at s = 16 and
  // 8.1384 (0.6520, 0.0641) at s = 32.
  EXPECT_NEAR(match_phong_exponent(16.0).exponent, 3.8953, 2e-3);
  EXPECT_NEAR(match_phong_exponent(32.0).exponent, 8.1384, 4e-3);
  EXPECT_NEAR(match_phong_exponent(32.0).error_same, 0.6520, 1e-3);
  EXPECT_NEAR(match_phong_exponent(32.0).error_matched, 0.0641, 1e-3);
  EXPECT_FALSE(match_phong_exponent(32.0).at_range_end);
  EXPECT_EQ(match_phong_exponent(0.0).exponent, 0.0);
  EXPECT_EQ(match_phong_exponent(32.0).exponent, match_phong_exponent(32.0).exponent);  // memoised, deterministic
  EXPECT_THROW(match_phong_exponent(-1.0), std::invalid_argument);
  EXPECT_THROW(match_phong_exponent(NAN), std::invalid_argument);
}

}  // namespace
}  // namespace shadebench
