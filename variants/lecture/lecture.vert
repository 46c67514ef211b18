#version 450 core
// The lecture's per-pixel shader pair (docs/shading-models.md, 5) in GLSL 4.50 core with its math
// unchanged, over N lights: per vertex each light's direction, normalised there (its lightDir), and the
// unnormalised light vector (its aux), whose interpolated length is the `dist` the lecture declares but
// never writes. World space stands in for its eye space: the two differ by a rotation and a translation,
// which leave every dot product as it was.
#include "../common/scene.glsl"
#include "../common/object_vert.glsl"
#include "../common/albedo_vert.glsl"
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
out vec3 v_normal;
#ifdef GUARD_VANISHING_NORMALS
out vec3 v_position;  // only for the face normal that stands in for a vanished one
#endif
#if NUM_LIGHTS > 0
out vec3 v_light_direction[NUM_LIGHTS];
out vec3 v_light_vector[NUM_LIGHTS];
#endif
void main() {
  v_normal = normalize(a_normal);
#ifdef GUARD_VANISHING_NORMALS
  v_position = a_position;
#endif
#if NUM_LIGHTS > 0  // an object that light culling left without lights has no light varyings
  for (int i = 0; i < NUM_LIGHTS; ++i) {
    vec3 aux = LIGHT(i).position.xyz - a_position;
#ifdef HAS_DIRECTIONAL_LIGHTS
    if (LIGHT(i).position.w < 0.0) aux = LIGHT(i).position.xyz;  // towards the light, never zero
#endif
    v_light_vector[i] = aux;
#ifdef GUARD_MIN_LIGHT_DISTANCE
    // Trap: a light on the vertex makes normalize(aux) 0/0; there it shines along the normal.
    v_light_direction[i] = dot(aux, aux) < u_min_light_distance * u_min_light_distance ? v_normal : normalize(aux);
#else
    v_light_direction[i] = normalize(aux);
#endif
  }
#endif
  PASS_OBJECT_INDEX();
  PASS_UV();
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
