// LDR FLIP: Andersson, Nilsson, Akenine-Moller, Oskarsson, Astrom, Fairchild, "FLIP: A Difference
// Evaluator for Alternating Images", Proc. ACM Comput. Graph. Interact. Tech. 3(2), 2020; implemented
// from the paper's description as docs/metrics.md restates it (no code of the reference implementation).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>
#include <vector>

#include "harness/core/metrics/image_metrics.h"
#include "harness/core/parallel.h"

namespace shadebench {
namespace {
constexpr double kPi = 3.14159265358979323846;
// Linear sRGB to XYZ (D65), as exact ratios of the sRGB primaries; its row sums are the white point.
constexpr double kRgbToXyz[3][3] = {{10135552.0 / 24577794.0, 8788810.0 / 24577794.0, 4435075.0 / 24577794.0},
                                    {2613072.0 / 12288897.0, 8788810.0 / 12288897.0, 887015.0 / 12288897.0},
                                    {1425312.0 / 73733382.0, 8788810.0 / 73733382.0, 70074185.0 / 73733382.0}};
constexpr double kWhite[3] = {0.950428545, 1.0, 1.088900371};  // D65 (docs/metrics.md)
// Contrast sensitivity filters per channel (a1, b1, a2, b2), paper section 4.1 (Yy, Cx, Cz).
constexpr double kCsf[3][4] = {{1.0, 0.0047, 0.0, 1e-5}, {1.0, 0.0053, 0.0, 1e-5}, {34.1, 0.04, 13.5, 0.025}};
constexpr double kCsfBMax = 0.04;        // widest Gaussian: sets the filter radius
constexpr double kQc = 0.7;              // colour-difference exponent
constexpr double kPc = 0.4, kPt = 0.95;  // colour-error remapping
constexpr double kFeatureWidth = 0.082;  // w, in degrees
constexpr double kQf = 0.5;              // feature-difference exponent

struct Vec3 {
  double v[3];
};

void invert3(const double m[3][3], double out[3][3]) {
  double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
               m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
      out[r][c] = (m[r1][c1] * m[r2][c2] - m[r1][c2] * m[r2][c1]) / det;
    }
}

Vec3 mul(const double m[3][3], const Vec3& x) {
  Vec3 y{};
  for (int r = 0; r < 3; ++r) y.v[r] = m[r][0] * x.v[0] + m[r][1] * x.v[1] + m[r][2] * x.v[2];
  return y;
}

Vec3 xyz_to_ycxcz(const Vec3& xyz) {
  double x = xyz.v[0] / kWhite[0], y = xyz.v[1] / kWhite[1], z = xyz.v[2] / kWhite[2];
  return {{116.0 * y - 16.0, 500.0 * (x - y), 200.0 * (y - z)}};
}
Vec3 ycxcz_to_xyz(const Vec3& c) {
  double y = (c.v[0] + 16.0) / 116.0;
  return {{(c.v[1] / 500.0 + y) * kWhite[0], y * kWhite[1], (y - c.v[2] / 200.0) * kWhite[2]}};
}
double lab_f(double t) {
  const double d = 6.0 / 29.0;
  return t > d * d * d ? std::cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0;
}
// CIELAB (D65) with the Hunt adjustment a' = 0.01 L a, b' = 0.01 L b.
Vec3 xyz_to_hunt_lab(const Vec3& xyz) {
  double fx = lab_f(xyz.v[0] / kWhite[0]), fy = lab_f(xyz.v[1] / kWhite[1]), fz = lab_f(xyz.v[2] / kWhite[2]);
  double l = 116.0 * fy - 16.0, a = 500.0 * (fx - fy), b = 200.0 * (fy - fz);
  return {{l, 0.01 * l * a, 0.01 * l * b}};
}
double hyab(const Vec3& p, const Vec3& q) {
  double da = p.v[1] - q.v[1], db = p.v[2] - q.v[2];
  return std::abs(p.v[0] - q.v[0]) + std::sqrt(da * da + db * db);
}

// Separable convolution with clamp-to-edge borders: rows with kx, then columns with ky. Loops run along
// rows (contiguous, so the compiler vectorises them); only the r border columns clamp.
void convolve_row(const double* in, double* out, int w, const std::vector<double>& k) {
  const int r = static_cast<int>(k.size() / 2);
  for (int x = 0; x < w; ++x) out[x] = 0.0;
  for (int t = -r; t <= r; ++t) {
    const double wt = k[t + r];
    const int lo = std::clamp(-t, 0, w), hi = std::clamp(w - t, lo, w);  // x + t stays inside for x in [lo, hi), even when r > w
    for (int x = 0; x < lo; ++x) out[x] += wt * in[0];
    for (int x = lo; x < hi; ++x) out[x] += wt * in[x + t];
    for (int x = hi; x < w; ++x) out[x] += wt * in[w - 1];
  }
}

std::vector<double> convolve(const std::vector<double>& in, int w, int h, const std::vector<double>& kx, const std::vector<double>& ky) {
  const int ry = static_cast<int>(ky.size() / 2);
  std::vector<double> tmp(in.size()), out(in.size(), 0.0);
  parallel_rows(h, [&](int y) { convolve_row(&in[static_cast<size_t>(y) * w], &tmp[static_cast<size_t>(y) * w], w, kx); });
  parallel_rows(h, [&](int y) {
    double* o = &out[static_cast<size_t>(y) * w];
    for (int t = -ry; t <= ry; ++t) {
      const double wt = ky[t + ry];
      const double* src = &tmp[static_cast<size_t>(std::clamp(y + t, 0, h - 1)) * w];
      for (int x = 0; x < w; ++x) o[x] += wt * src[x];
    }
  });
  return out;
}

struct Prepared {
  std::vector<Vec3> hunt_lab;     // filtered, back to linear RGB, clamped, then Hunt-adjusted Lab
  std::vector<double> luminance;  // unfiltered achromatic channel, (Yy + 16) / 116
};

Prepared prepare(const ImageRgbaF& img, double ppd) {
  const int w = img.width, h = img.height;
  const size_t n = static_cast<size_t>(w) * h;
  std::vector<double> ch[3];
  for (auto& c : ch) c.resize(n);
  Prepared p;
  p.luminance.resize(n);
  parallel_rows(h, [&](int row) {
    for (size_t i = static_cast<size_t>(row) * w; i < static_cast<size_t>(row + 1) * w; ++i) {
      Vec3 rgb{{std::clamp<double>(img.pixels[i * 4], 0.0, 1.0), std::clamp<double>(img.pixels[i * 4 + 1], 0.0, 1.0),
                std::clamp<double>(img.pixels[i * 4 + 2], 0.0, 1.0)}};
      if (std::isnan(img.pixels[i * 4]) || std::isnan(img.pixels[i * 4 + 1]) || std::isnan(img.pixels[i * 4 + 2])) rgb = {{0, 0, 0}};
      Vec3 c = xyz_to_ycxcz(mul(kRgbToXyz, rgb));
      for (int k = 0; k < 3; ++k) ch[k][i] = c.v[k];
      p.luminance[i] = (c.v[0] + 16.0) / 116.0;
    }
  });
  // CSF: S(r) = a1 sqrt(pi/b1) exp(-pi^2 r^2 / b1) + a2 sqrt(pi/b2) exp(-pi^2 r^2 / b2), r in degrees,
  // taps 1/ppd apart. Each Gaussian term is separable; the 2-D kernel is normalised to sum 1.
  const int radius = static_cast<int>(std::ceil(3.0 * std::sqrt(kCsfBMax / (2.0 * kPi * kPi)) * ppd));
  for (int k = 0; k < 3; ++k) {
    std::vector<double> filtered(n, 0.0);
    double total = 0.0;
    for (int term = 0; term < 2; ++term) {
      double a = kCsf[k][term * 2], b = kCsf[k][term * 2 + 1];
      if (a == 0.0) continue;
      std::vector<double> g(2 * radius + 1);
      double g_sum = 0.0;
      for (int t = -radius; t <= radius; ++t) {
        double x = t / ppd;
        g_sum += g[t + radius] = std::exp(-kPi * kPi * x * x / b);
      }
      double weight = a * std::sqrt(kPi / b);  // the term's 2-D sum is weight * g_sum^2
      total += weight * g_sum * g_sum;
      std::vector<double> part = convolve(ch[k], w, h, g, g);
      for (size_t i = 0; i < n; ++i) filtered[i] += weight * part[i];
    }
    for (size_t i = 0; i < n; ++i) ch[k][i] = filtered[i] / total;
  }
  double xyz_to_rgb[3][3];
  invert3(kRgbToXyz, xyz_to_rgb);
  p.hunt_lab.resize(n);
  parallel_rows(h, [&](int row) {
    for (size_t i = static_cast<size_t>(row) * w; i < static_cast<size_t>(row + 1) * w; ++i) {
      Vec3 rgb = mul(xyz_to_rgb, ycxcz_to_xyz({{ch[0][i], ch[1][i], ch[2][i]}}));
      for (double& v : rgb.v) v = std::clamp(v, 0.0, 1.0);
      p.hunt_lab[i] = xyz_to_hunt_lab(mul(kRgbToXyz, rgb));
    }
  });
  return p;
}

struct FeatureKernels {
  std::vector<double> g, dg, ddg;
};
FeatureKernels feature_kernels(double ppd) {
  const double sigma = 0.5 * kFeatureWidth * ppd;
  const int r = static_cast<int>(std::ceil(3.0 * sigma));
  FeatureKernels k;
  double g_sum = 0.0;
  for (int x = -r; x <= r; ++x) {
    double g = std::exp(-(x * x) / (2.0 * sigma * sigma));
    k.g.push_back(g);
    k.dg.push_back(-x * g);
    k.ddg.push_back((x * x / (sigma * sigma) - 1.0) * g);
    g_sum += g;
  }
  for (double& v : k.g) v /= g_sum;
  // Positive weights sum to 1 and negative weights to -1.
  for (auto* kernel : {&k.dg, &k.ddg}) {
    double pos = 0.0, neg = 0.0;
    for (double v : *kernel) (v > 0 ? pos : neg) += v;
    for (double& v : *kernel) v = v > 0 ? v / pos : v / -neg;
  }
  return k;
}
}  // namespace

double flip_ldr(const ImageRgbaF& reference, const ImageRgbaF& test, double ppd, std::vector<float>* error_map) {
  if (reference.width != test.width || reference.height != test.height) throw std::invalid_argument("FLIP: image sizes differ");
  if (!(ppd > 0.0)) throw std::invalid_argument("FLIP: pixels per degree must be positive");
  const int w = reference.width, h = reference.height;
  const size_t n = static_cast<size_t>(w) * h;
  Prepared ref = prepare(reference, ppd), tst = prepare(test, ppd);

  // Colour error remapping constants from the largest difference of the gamut, green against blue.
  auto hunt_of = [](double r, double g, double b) { return xyz_to_hunt_lab(mul(kRgbToXyz, {{r, g, b}})); };
  const double cmax = std::pow(hyab(hunt_of(0, 1, 0), hunt_of(0, 0, 1)), kQc);
  const double pccmax = kPc * cmax;

  FeatureKernels k = feature_kernels(ppd);
  std::vector<double> edge[2][2], point[2][2];  // [image][axis]
  for (int im = 0; im < 2; ++im) {
    const std::vector<double>& lum = im == 0 ? ref.luminance : tst.luminance;
    edge[im][0] = convolve(lum, w, h, k.dg, k.g);
    edge[im][1] = convolve(lum, w, h, k.g, k.dg);
    point[im][0] = convolve(lum, w, h, k.ddg, k.g);
    point[im][1] = convolve(lum, w, h, k.g, k.ddg);
  }
  if (error_map) error_map->assign(n, 0.0f);
  std::vector<double> row_sum(h, 0.0);
  parallel_rows(h, [&](int row) {
    double sum = 0.0;
    for (size_t i = static_cast<size_t>(row) * w; i < static_cast<size_t>(row + 1) * w; ++i) {
      double e = std::pow(hyab(ref.hunt_lab[i], tst.hunt_lab[i]), kQc);
      double dec = e < pccmax ? (kPt / pccmax) * e : kPt + ((e - pccmax) / (cmax - pccmax)) * (1.0 - kPt);
      double edge_r = std::hypot(edge[0][0][i], edge[0][1][i]), edge_t = std::hypot(edge[1][0][i], edge[1][1][i]);
      double point_r = std::hypot(point[0][0][i], point[0][1][i]), point_t = std::hypot(point[1][0][i], point[1][1][i]);
      double def = std::pow(std::max(std::abs(edge_r - edge_t), std::abs(point_r - point_t)) / std::sqrt(2.0), kQf);
      double flip = std::pow(dec, 1.0 - def);
      sum += flip;
      if (error_map) (*error_map)[i] = static_cast<float>(flip);
    }
    row_sum[row] = sum;
  });
  double sum = 0.0;
  for (double v : row_sum) sum += v;
  return sum / static_cast<double>(n);
}

}  // namespace shadebench
