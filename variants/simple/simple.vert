#version 450 core
// Simple shading: ambient + attenuated Lambert at each vertex, interpolated (docs/shading-models.md, 1).
#include "../common/scene.glsl"
#include "../common/object_vert.glsl"
#include "../common/albedo_vert.glsl"
#include "../common/lighting.glsl"
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
out vec3 v_color;
#ifdef HAS_ALBEDO
out vec3 v_specular;  // none: simple shading has no specular
#endif
void main() {
  v_color = shade_lambert(a_position, normalize(a_normal), MATERIAL_OF(OBJECT_INDEX));
#ifdef HAS_ALBEDO
  v_specular = vec3(0.0);
#endif
  PASS_OBJECT_INDEX();
  PASS_UV();
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
