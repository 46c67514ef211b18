#include "harness/core/reference/stress_reference.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "harness/core/parallel.h"
#include "harness/core/reference/scene_caster.h"

namespace shadebench {
namespace {
constexpr double kUnitRoundoff = 0x1.0p-24;  // float32: half an ULP, relative; one ULP is at most 2u
constexpr double kUlp = 2 * kUnitRoundoff;
// GLSL 4.50, section 4.7.1: inversesqrt 2 ULP, division 2.5 ULP, log2 3 ULP outside [0.5, 2] and
// absolute 2^-21 inside, exp2 (3 + 2|x|) ULP; pow(x, y) inherits exp2(y * log2(x)).
constexpr double kInverseSqrtUlps = 2, kDivisionUlps = 2.5, kLog2AbsoluteNearOne = 0x1.0p-21, kLog2Ulps = 3, kExp2Ulps = 3;

// max(N.H, 0)^s over an uncertain base: the factor's whole range within +-err, plus pow's own error.
double specular_allowance(double x, double s, double err) {
  if (s == 0.0) return 0.0;  // always 1
  const double lo = std::max(x - err, 0.0), hi = std::min(x + err, 1.0);
  const double range = (hi > 0.0 ? std::pow(hi, s) : 0.0) - (lo > 0.0 ? std::pow(lo, s) : 0.0);
  if (x <= 0.0) return range;
  const double log2x = std::log2(x);
  const double log2_error = (x >= 0.5 && x <= 2.0) ? kLog2AbsoluteNearOne : kLog2Ulps * kUlp * std::abs(log2x);
  const double pow_relative = std::log(2.0) * s * log2_error + (kExp2Ulps + 2.0 * std::abs(s * log2x)) * kUlp;
  return range + std::pow(x, s) * pow_relative;
}
}  // namespace

glm::dvec3 arithmetic_allowance(const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& e, const Material& m,
                                const std::vector<FrameLight<double>>& lights, double d_min, LightingTerms terms, double position_error,
                                double normal_error) {
  const glm::dvec3 ma(m.ambient), md(m.diffuse), ms(m.specular);
  const double s = m.shininess, inv_sqrt = kInverseSqrtUlps * kUlp;
  const double err_n = inv_sqrt + normal_error;
  const double err_e = inv_sqrt + position_error / std::max(glm::length(p), 1e-300);
  glm::dvec3 total(0.0);
  for (const FrameLight<double>& light : lights) {
    double att = 1.0, att_rel = 0.0, err_l = inv_sqrt;
    glm::dvec3 l = light.position;
    if (light.point) {
      const glm::dvec3 v = light.position - p;
      const double d = glm::length(v), dc = std::max(d, d_min);
      const double den = light.k0 + light.k1 * dc + light.k2 * dc * dc;
      att = 1.0 / den;
      // The division, d from d^2 * inversesqrt(d^2), and the interpolated position's error in d.
      att_rel = kDivisionUlps * kUlp + inv_sqrt * light.k1 * dc / den +
                (d >= d_min ? position_error * (light.k1 + 2.0 * light.k2 * dc) / den : 0.0);
      l = d < d_min ? n : v / d;
      err_l += d >= d_min ? position_error / d : 0.0;
    }
    const double n_dot_l = glm::dot(n, l), err_ndl = err_l + err_n;  // unit vectors: |d(N.L)| <= |dN| + |dL|
    total += att * light.ambient * ma * att_rel;
    if (n_dot_l <= -err_ndl) continue;  // the GPU cannot see this light's diffuse or specular either
    total += att * light.diffuse * md * (std::max(n_dot_l, 0.0) * att_rel + err_ndl);
    if (terms != LightingTerms::BlinnPhong) continue;
    const glm::dvec3 sum = l + e;
    const double len = glm::length(sum), err_sum = err_l + err_e;
    const double lo = std::max(len - err_sum, 0.0), hi = len + err_sum;
    double spec_allow;
    if (hi * hi < kMinHalfVectorLength2) {
      spec_allow = 0.0;  // inside the L = -E guard beyond doubt: 0 on both sides
    } else if (lo * lo < kMinHalfVectorLength2) {
      spec_allow = 1.0;  // at the guard's edge: the GPU's factor may be 0 or anything
    } else {
      const double x = std::clamp(glm::dot(n, sum / len), 0.0, 1.0);
      const double err_h = inv_sqrt + (err_l + err_e) / len;
      const double value = specular_power(x, s);
      spec_allow = specular_allowance(x, s, err_n + err_h) + value * att_rel;
      if (n_dot_l <= err_ndl) spec_allow += value;  // N.L > 0 may flip on the GPU: the specular may vanish or appear
    }
    total += att * light.specular * ms * spec_allow;
  }
  return total;
}

namespace {
struct PointValue {
  glm::dvec3 exact, f32, allowance;
};

// The model's value at a hit: double, float32 and the arithmetic allowance.
PointValue evaluate(const Scene& scene, const SurfaceHit& hit, const glm::dvec3& eye, const std::vector<FrameLight<double>>& ld,
                    const std::vector<FrameLight<float>>& lf, const ReferenceOptions& options, const PrecisionModel& precision) {
  const SceneObject& o = scene.objects[hit.object];
  const Material& m = o.material;
  const double d_min = scene.min_light_distance;
  const glm::dvec3 g(scene.global_ambient);
  PointValue out;
  out.exact = reference_color(scene, hit, eye, ld, options);
  if (scene.albedo_layer(m) >= 0) throw std::logic_error("the stress reference takes no albedo texture");
  if (options.per_vertex) {
    glm::vec3 f(0.0f);
    glm::dvec3 allow(0.0);
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = o.mesh.indices[3 * static_cast<size_t>(hit.triangle) + k];
      // Exactly what the GPU is given: the position in the eye's frame rounded once, the normal as stored.
      const glm::vec3 pf(o.origin + glm::dvec3(o.mesh.positions[v]) - eye);
      const glm::vec3 nf = glm::normalize(o.mesh.normals[v]);
      f += static_cast<float>(hit.barycentric[k]) *
           shade_model<float>(pf, nf, glm::normalize(-pf), m, glm::vec3(g), lf, static_cast<float>(d_min), options.terms);
      const glm::dvec3 pd(pf), nd = glm::normalize(glm::dvec3(o.mesh.normals[v]));
      allow += hit.barycentric[k] * arithmetic_allowance(pd, nd, glm::normalize(-pd), m, ld, d_min, options.terms, 0.0, 0.0);
    }
    out.f32 = glm::dvec3(f);
    out.allowance = allow + precision.varying_ulps * kUlp * glm::abs(out.exact);  // the colour's interpolation
    return out;
  }
  const glm::dvec3 p = hit.p - eye;
  const glm::vec3 pf(p), nf(hit.n);
  out.f32 = glm::dvec3(shade_model<float>(pf, nf, glm::normalize(-pf), m, glm::vec3(g), lf, static_cast<float>(d_min), options.terms));
  const double position_error = precision.varying_ulps * kUlp * glm::length(p);
  out.allowance =
      arithmetic_allowance(p, hit.n, glm::normalize(-p), m, ld, d_min, options.terms, position_error, precision.varying_ulps * kUlp);
  return out;
}
}  // namespace

double PrecisionModel::sample_shift_px(int width, int height) const {
  if (raster == Raster::Snapped) return std::ldexp(1.0, -(subpixel_bits + 1));
  return varying_ulps * kUlp * std::max(width, height);
}

StressReference render_stress_reference(const Scene& scene, const std::vector<Light>& lights, int width, int height,
                                        const ReferenceOptions& options, const PrecisionModel& precision) {
  StressReference out;  // see the header
  out.width = out.ids.width = width;
  out.height = out.ids.height = height;
  const size_t n = static_cast<size_t>(width) * height;
  out.ids.ids.assign(n, 0);
  out.exact.assign(3 * n, 0.0);
  out.float32.assign(3 * n, 0.0);
  out.allowance.assign(3 * n, 0.0);
  out.sampling.assign(3 * n, 0.0);
  const CameraRays rays(scene.camera, width, height);
  const SceneCaster caster(scene, options.mesh_surfaces || options.per_vertex);
  const auto ld = frame_lights<double>(lights, rays.origin);
  const auto lf = frame_lights<float>(lights, rays.origin);
  const double h = precision.sample_shift_px(width, height);
  std::vector<size_t> non_finite(static_cast<size_t>(height), 0);
  parallel_rows(height, [&](int j) {
    for (int i = 0; i < width; ++i) {
      const size_t at = static_cast<size_t>(j) * width + i;
      const SurfaceHit hit = caster.cast(rays.origin, rays.direction(i + 0.5, j + 0.5));
      out.ids.ids[at] = hit.object + 1;
      if (hit.object < 0) continue;
      const PointValue v = evaluate(scene, hit, rays.origin, ld, lf, options, precision);
      glm::dvec3 sampling(0.0);
      for (const auto& shift : {glm::dvec2(h, 0), glm::dvec2(-h, 0), glm::dvec2(0, h), glm::dvec2(0, -h)}) {
        const SurfaceHit near = caster.cast(rays.origin, rays.direction(i + 0.5 + shift.x, j + 0.5 + shift.y));
        if (near.object == hit.object)  // another object there is a coverage question, counted apart
          sampling = glm::max(sampling, glm::abs(reference_color(scene, near, rays.origin, ld, options) - v.exact));
      }
      for (int c = 0; c < 3; ++c) {
        out.exact[3 * at + c] = v.exact[c];
        out.float32[3 * at + c] = v.f32[c];
        out.allowance[3 * at + c] = v.allowance[c];
        out.sampling[3 * at + c] = sampling[c];
      }
      if (!std::isfinite(v.exact.x + v.exact.y + v.exact.z)) ++non_finite[static_cast<size_t>(j)];
    }
  });
  for (size_t k : non_finite) out.non_finite += k;
  return out;
}

}  // namespace shadebench
