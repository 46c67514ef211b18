#include "harness/core/phong_match.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadebench {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kThetaSteps = 384, kPhiSteps = 192;  // phi over [0, pi]: the lobes are symmetric about the L-E plane
constexpr double kLightAngles[] = {0.0, kPi / 6.0, kPi / 3.0};

// The grid of one (s, light angle): each normal's weight (N.E) d(omega), Blinn-Phong's factor and
// log(R.E) (-inf where R.E <= 0), so that trying an exponent costs one exp per normal.
struct LobeGrid {
  std::vector<double> weight, blinn, log_phong;
};

LobeGrid make_grid(double s, double light_angle) {
  // Beyond 16/sqrt(s) from H both lobes (p >= s/16) are below 1e-10 of their peak.
  const double theta_max = s > 0.0 ? std::min(kPi / 2.0, 16.0 / std::sqrt(s)) : kPi / 2.0;
  const double half = light_angle / 2.0;
  // E = z; L in the x-z plane; H between them; the frame (x', y, H).
  const double lx = std::sin(light_angle), lz = std::cos(light_angle);
  const double hx = std::sin(half), hz = std::cos(half), ux = std::cos(half), uz = -std::sin(half);
  const double dtheta = theta_max / kThetaSteps, dphi = kPi / kPhiSteps;
  LobeGrid g;
  g.weight.reserve(static_cast<size_t>(kThetaSteps) * kPhiSteps);
  for (int i = 0; i < kThetaSteps; ++i) {
    const double theta = (i + 0.5) * dtheta, st = std::sin(theta), ct = std::cos(theta);
    for (int j = 0; j < kPhiSteps; ++j) {
      const double phi = (j + 0.5) * dphi, a = st * std::cos(phi);
      const double nx = a * ux + ct * hx, nz = a * uz + ct * hz;  // (N.y = sin(theta) sin(phi) enters no dot product)
      const double n_dot_e = nz, n_dot_l = nx * lx + nz * lz;
      if (n_dot_e <= 0.0 || n_dot_l <= 0.0) continue;
      const double r_dot_e = 2.0 * n_dot_l * n_dot_e - lz;     // R = 2 (N.L) N - L
      g.weight.push_back(2.0 * n_dot_e * st * dtheta * dphi);  // 2: both halves of phi
      g.blinn.push_back(s == 0.0 ? 1.0 : std::pow(ct, s));     // N.H = cos(theta)
      g.log_phong.push_back(r_dot_e > 0.0 ? std::log(r_dot_e) : -INFINITY);
    }
  }
  return g;
}

double difference(const LobeGrid& g, double p) {
  double sum = 0.0;
  for (size_t k = 0; k < g.weight.size(); ++k) {
    const double phong = p == 0.0 ? 1.0 : std::exp(p * g.log_phong[k]);  // exp(-inf) = 0: R.E <= 0
    const double d = g.blinn[k] - phong;
    sum += g.weight[k] * d * d;
  }
  return sum;
}
}  // namespace

double lobe_difference(double blinn_exponent, double phong_exponent, double light_angle) {
  return difference(make_grid(blinn_exponent, light_angle), phong_exponent);
}

PhongMatch match_phong_exponent(double s) {
  if (!(s >= 0.0 && s <= 1e4)) throw std::invalid_argument("shininess " + std::to_string(s) + " is outside [0, 1e4]");
  static std::mutex mutex;
  static std::map<double, PhongMatch> memo;
  std::lock_guard<std::mutex> lock(mutex);
  if (auto it = memo.find(s); it != memo.end()) return it->second;
  PhongMatch m;
  m.shininess = s;
  if (s == 0.0) return memo[s] = m;
  std::vector<LobeGrid> grids;
  double blinn_energy = 0.0;  // the sum of max(N.H, 0)^(2s) (N.E) d(omega): what the relative errors divide
  for (double a : kLightAngles) {
    grids.push_back(make_grid(s, a));
    for (size_t k = 0; k < grids.back().weight.size(); ++k)
      blinn_energy += grids.back().weight[k] * grids.back().blinn[k] * grids.back().blinn[k];
  }
  auto total = [&](double p) {
    ++m.evaluations;
    double sum = 0.0;
    for (const LobeGrid& g : grids) sum += difference(g, p);
    return sum;
  };
  constexpr int kScan = 33;
  const double lo = std::log(s / 16.0), hi = std::log(s);
  std::vector<double> scan(kScan);
  int best = 0;
  for (int k = 0; k < kScan; ++k) {
    scan[static_cast<size_t>(k)] = total(std::exp(lo + (hi - lo) * k / (kScan - 1)));
    if (scan[static_cast<size_t>(k)] < scan[static_cast<size_t>(best)]) best = k;
  }
  m.at_range_end = best == 0 || best == kScan - 1;
  // Golden section on log p between the best scanned exponent's neighbours.
  double a = lo + (hi - lo) * std::max(best - 1, 0) / (kScan - 1), b = lo + (hi - lo) * std::min(best + 1, kScan - 1) / (kScan - 1);
  const double r = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - r * (b - a), d = a + r * (b - a), fc = total(std::exp(c)), fd = total(std::exp(d));
  while (b - a > 1e-6) {
    if (fc < fd)
      b = d, d = c, fd = fc, c = b - r * (b - a), fc = total(std::exp(c));
    else
      a = c, c = d, fc = fd, d = a + r * (b - a), fd = total(std::exp(d));
  }
  m.exponent = std::exp((a + b) / 2.0);
  m.error_matched = std::sqrt(total(m.exponent) / blinn_energy);
  m.error_same = std::sqrt(total(s) / blinn_energy);
  return memo[s] = m;
}

}  // namespace shadebench
