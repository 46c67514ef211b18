#pragma once
// The lecture's model as C++ (docs/shading-models.md, section 5, with its faults removed) and the trap
// rules of docs/design.md, Conventions, in any floating-point type: double is the reference, float is
// the stress suite's float32 evaluation of the same formula. It shares no code with the GLSL.
#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "scenes/scene.h"

namespace shadebench {

// A light in a frame's coordinates (positions relative to the frame's origin, as the GPU sees them).
template <class T>
struct FrameLight {
  bool point = true;
  glm::tvec3<T> position;  // point: position in the frame; directional: unit direction towards the light
  T k0 = 1, k1 = 0, k2 = 0;
  T inv_range2 = 0;  // 1 / R^2 of a ranged point light, 0 without a range
  glm::tvec3<T> ambient, diffuse, specular;
};

// The range window (1 - (d/R)^4)^2 within R, 0 beyond: 1 at d = 0, with zero slope at R.
template <class T>
T range_window(T d2, T inv_range2) {
  const T x2 = d2 * inv_range2, w = std::clamp(T(1) - x2 * x2, T(0), T(1));
  return w * w;
}

template <class T>
std::vector<FrameLight<T>> frame_lights(const std::vector<Light>& lights, const glm::dvec3& frame_origin) {
  std::vector<FrameLight<T>> out;
  out.reserve(lights.size());
  for (const Light& l : lights) {
    FrameLight<T> f;
    f.point = l.type == Light::Type::Point;
    f.position = f.point ? glm::tvec3<T>(l.position - frame_origin) : glm::tvec3<T>(glm::normalize(l.position));
    f.k0 = l.attenuation.x, f.k1 = l.attenuation.y, f.k2 = l.attenuation.z;
    f.inv_range2 = f.point && l.range > 0.0 ? static_cast<T>(1.0 / (l.range * l.range)) : T(0);
    f.ambient = glm::tvec3<T>(l.ambient), f.diffuse = glm::tvec3<T>(l.diffuse), f.specular = glm::tvec3<T>(l.specular);
    out.push_back(f);
  }
  return out;
}

enum class LightingTerms { BlinnPhong, Lambert };  // Lambert: ambient + diffuse only (simple, lightmap)

// Trap rule: no specular where |L + E|^2 is below this (L = -E has no half vector); as lighting.glsl.
constexpr double kMinHalfVectorLength2 = 1e-10;

// Traps: s = 0 gives 1 (GLSL leaves pow(0, 0) undefined); the base is clamped to [0, 1] (N.H can
// round past 1, and pow of a negative base is undefined); a zero base with s > 0 gives 0.
template <class T>
T specular_power(T n_dot_h, T s) {
  const T x = std::clamp(n_dot_h, T(0), T(1));
  return s == T(0) ? T(1) : (x == T(0) ? T(0) : std::pow(x, s));
}

// The colour at point p (frame coordinates) with unit normal n and unit eye vector e. `albedo`
// multiplies Ma and Md. d_min: attenuation and L use max(d, d_min), and L = n within d_min (a light on
// the surface stays finite); specular is 0 where |L + E|^2 < 1e-10 (L = -E has no half vector).
// `lit`, where given, says per light whether it reaches p: a shadowed light keeps its ambient term only.
template <class T>
glm::tvec3<T> shade_model(const glm::tvec3<T>& p, const glm::tvec3<T>& n, const glm::tvec3<T>& e, const Material& m,
                          const glm::tvec3<T>& global_ambient, const std::vector<FrameLight<T>>& lights, T d_min, LightingTerms terms,
                          const glm::tvec3<T>& albedo = glm::tvec3<T>(1), const unsigned char* lit = nullptr) {
  const glm::tvec3<T> ma = glm::tvec3<T>(m.ambient) * albedo, md = glm::tvec3<T>(m.diffuse) * albedo, ms(m.specular);
  const T s = static_cast<T>(m.shininess);
  glm::tvec3<T> c = global_ambient * ma;
  for (size_t k = 0; k < lights.size(); ++k) {
    const FrameLight<T>& light = lights[k];
    glm::tvec3<T> l;
    T att = 1;
    if (light.point) {
      const glm::tvec3<T> v = light.position - p;
      const T d2 = glm::dot(v, v), clamped_d2 = std::max(d2, d_min * d_min);
      const T d = std::sqrt(clamped_d2);
      l = d2 < d_min * d_min ? n : v / d;
      att = T(1) / (light.k0 + light.k1 * d + light.k2 * clamped_d2);
      if (light.inv_range2 > T(0)) att *= range_window(clamped_d2, light.inv_range2);
    } else {
      l = light.position;
    }
    const T n_dot_l = glm::dot(n, l);
    glm::tvec3<T> lit_color = light.ambient * ma;
    if (n_dot_l > T(0) && (!lit || lit[k])) {
      lit_color += light.diffuse * md * n_dot_l;
      if (terms == LightingTerms::BlinnPhong) {
        const glm::tvec3<T> sum = l + e;
        const T len2 = glm::dot(sum, sum);
        const T spec = len2 < T(kMinHalfVectorLength2) ? T(0) : specular_power(glm::dot(n, sum / std::sqrt(len2)), s);
        lit_color += light.specular * ms * spec;
      }
    }
    c += att * lit_color;
  }
  return c;
}

}  // namespace shadebench
