#version 450 core
// Per-pixel Blinn-Phong: the vertex stage passes only the world position and normal on.
#include "../common/scene.glsl"
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 4) in uint a_object;
out vec3 v_position;
out vec3 v_normal;
flat out uint v_object;
void main() {
  v_position = a_position;
  v_normal = a_normal;
  v_object = a_object;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
