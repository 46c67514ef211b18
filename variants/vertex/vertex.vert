#version 450 core
// Per-vertex (Gouraud) Blinn-Phong: the full model at each vertex, with the exact local viewer and the
// exact distance to each light at the vertex; the colour is interpolated (shading-models.md, 4).
#include "../common/scene.glsl"
#include "../common/object_vert.glsl"
#include "../common/lighting.glsl"
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
out vec3 v_color;
void main() {
  vec3 e = normalize(u_camera_position - a_position);
  v_color = shade_blinn_phong(a_position, normalize(a_normal), e, MATERIAL_OF(OBJECT_INDEX));
  PASS_OBJECT_INDEX();
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
