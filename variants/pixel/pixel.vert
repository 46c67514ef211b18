#version 450 core
// Per-pixel Blinn-Phong: the vertex stage passes only the world position and normal on.
#include "../common/scene.glsl"
#include "../common/object_vert.glsl"
#include "../common/albedo_vert.glsl"
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
out vec3 v_position;
out vec3 v_normal;
#if defined(INTERPOLATED_DISTANCE) && NUM_LIGHTS > 0
// An approximation (pixel-interpolated-distance, variants/registry/registry.cpp): each light's distance, four to a slot.
out vec4 v_light_distance[(NUM_LIGHTS + 3) / 4];
#endif
void main() {
  v_position = a_position;
  v_normal = a_normal;
#if defined(INTERPOLATED_DISTANCE) && NUM_LIGHTS > 0
  for (int i = 0; i < NUM_LIGHTS; ++i) v_light_distance[i / 4][i % 4] = length(LIGHT(i).position.xyz - a_position);
#endif
  PASS_OBJECT_INDEX();
  PASS_UV();
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
