#version 450 core
// Per-pixel Blinn-Phong with point-light attenuation: the interpolated normal is renormalised and
// L, d, E and H are exact at each fragment (docs/shading-models.md, 5, with its faults removed).
#include "../common/scene.glsl"
#if defined(INTERPOLATED_DISTANCE) && NUM_LIGHTS > 0
in vec4 v_light_distance[(NUM_LIGHTS + 3) / 4];
#define INTERPOLATED_LIGHT_DISTANCE(i) v_light_distance[(i) / 4][(i) % 4]
#elif defined(INTERPOLATED_DISTANCE)
#define INTERPOLATED_LIGHT_DISTANCE(i) 0.0  // no light reaches this object: never read
#endif
#include "../common/lighting.glsl"
#include "../common/output.glsl"
#include "../common/object_frag.glsl"
in vec3 v_position;
in vec3 v_normal;
#ifdef HAS_ALBEDO
in vec2 v_uv;
#endif
// Trap: normals that oppose across a triangle interpolate to (near) zero length, and normalize(0) is
// NaN: where |n| < 1e-3 the face normal, turned towards the eye, stands in. The derivatives are taken
// outside the branch, where they are defined.
vec3 surface_normal(vec3 interpolated, vec3 e) {
#if defined(FLAT_NORMALS)
  // An approximation (flat, variants/registry/registry.cpp): one normal per face, the triangle's own, towards the eye.
  vec3 f = normalize(cross(dFdx(v_position), dFdy(v_position)));
  return dot(f, e) < 0.0 ? -f : f;
#elif defined(NO_RENORMALIZE)
  return interpolated;  // an approximation (pixel-no-renormalize): shorter than 1 inside a face
#elif defined(GUARD_VANISHING_NORMALS)
  vec3 dpdx = dFdx(v_position), dpdy = dFdy(v_position);
  float len2 = dot(interpolated, interpolated);
  if (len2 >= 1e-6) return interpolated * inversesqrt(len2);
  vec3 f = normalize(cross(dpdx, dpdy));
  return dot(f, e) < 0.0 ? -f : f;
#else
  return normalize(interpolated);  // no triangle's normals can vanish (scenes/trap_checks.h)
#endif
}

void main() {
  vec3 e = eye_vector(v_position, vec3(0.0, 0.0, 1.0));  // the fallback only behind the near plane
  vec3 n = surface_normal(v_normal, e);
  Material m = MATERIAL_OF(OBJECT_INDEX);
#ifdef HAS_ALBEDO
  vec3 albedo = albedo_of(m, v_uv);  // multiplies Ma and Md, not Ms
  m.ambient.rgb *= albedo;
  m.diffuse.rgb *= albedo;
#endif
  WRITE_OUTPUTS(shade_blinn_phong(v_position, n, e, m), OBJECT_INDEX);
}
