#version 450 core
// The lecture's per-pixel fragment shader over N lights (see lecture.vert): L the renormalised
// interpolated direction, dist the length of the interpolated light vector, the fixed-function half
// vector of a directional light and an infinite viewer, and specular without the N.L > 0 test.
#include "../common/scene.glsl"
#include "../common/lighting.glsl"
#include "../common/output.glsl"
#include "../common/object_frag.glsl"
in vec3 v_normal;
#ifdef GUARD_VANISHING_NORMALS
in vec3 v_position;
#endif
#if NUM_LIGHTS > 0
in vec3 v_light_direction[NUM_LIGHTS];
in vec3 v_light_vector[NUM_LIGHTS];
#endif
#ifdef HAS_ALBEDO
in vec2 v_uv;
#endif

// gl_LightSource[i].halfVector: the light's position taken as a direction from the eye, plus the view
// axis, (0, 0, 1) in eye space. Traps: a light at the eye has no direction (the view axis stands in), and
// one straight ahead of the eye on its axis has no half vector (no specular).
vec3 fixed_function_half_vector(Light light, out bool defined) {
  vec3 towards = light.position.w < 0.0 ? light.position.xyz : light.position.xyz - u_camera_position;
  float len2 = dot(towards, towards);
  vec3 sum = (len2 > 0.0 ? towards * inversesqrt(len2) : u_view_back) + u_view_back;
  defined = dot(sum, sum) >= 1e-10;
  return defined ? normalize(sum) : u_view_back;
}

void main() {
  vec3 n = normalize(v_normal);
#ifdef GUARD_VANISHING_NORMALS
  // Trap: opposing vertex normals interpolate to zero; the face normal towards the eye stands in.
  vec3 dpdx = dFdx(v_position), dpdy = dFdy(v_position);
  if (dot(v_normal, v_normal) < 1e-6) {
    vec3 f = normalize(cross(dpdx, dpdy));
    n = dot(f, u_camera_position - v_position) < 0.0 ? -f : f;
  }
#endif
  Material m = MATERIAL_OF(OBJECT_INDEX);
#ifdef HAS_ALBEDO
  vec3 albedo = albedo_of(m, v_uv);
  m.ambient.rgb *= albedo;
  m.diffuse.rgb *= albedo;
#endif
  vec3 color = u_global_ambient * m.ambient.rgb;  // ambientGlobal
#if NUM_LIGHTS > 0  // an object that light culling left without lights has no light varyings
  for (int i = 0; i < NUM_LIGHTS; ++i) {
#ifdef GUARD_MIN_LIGHT_DISTANCE
    // Trap: a light in a triangle's plane, inside it, interpolates opposite directions to zero.
    float len2 = dot(v_light_direction[i], v_light_direction[i]);
    float n_dot_l = len2 > 0.0 ? max(dot(n, v_light_direction[i] * inversesqrt(len2)), 0.0) : 1.0;
#else
    float n_dot_l = max(dot(n, normalize(v_light_direction[i])), 0.0);
#endif
    float dist = length(v_light_vector[i]);
#ifdef GUARD_MIN_LIGHT_DISTANCE
    dist = max(dist, u_min_light_distance);
#endif
    float att = distance_attenuation(LIGHT(i), dist, dist * dist);
#ifdef HAS_DIRECTIONAL_LIGHTS
    if (LIGHT(i).position.w < 0.0) att = 1.0;
#endif
    color += att * (LIGHT(i).diffuse_k1.rgb * m.diffuse.rgb * n_dot_l + LIGHT(i).ambient_k0.rgb * m.ambient.rgb);
    bool has_half;
    vec3 half_v = fixed_function_half_vector(LIGHT(i), has_half);
    if (has_half)
      color += att * m.specular_shininess.rgb * LIGHT(i).specular_k2.rgb * specular_power(dot(n, half_v), m.specular_shininess.w);
  }
#endif
  WRITE_OUTPUTS(color, OBJECT_INDEX);
}
