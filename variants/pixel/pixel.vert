#version 450 core
// Per-pixel Blinn-Phong: the vertex stage passes only the world position and normal on.
#include "../common/scene.glsl"
#include "../common/object_vert.glsl"
#include "../common/albedo_vert.glsl"
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
out vec3 v_position;
out vec3 v_normal;
void main() {
  v_position = a_position;
  v_normal = a_normal;
  PASS_OBJECT_INDEX();
  PASS_UV();
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
