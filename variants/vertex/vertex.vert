#version 450 core
// Per-vertex (Gouraud) Blinn-Phong: the full model at each vertex, with the exact local viewer and the
// exact distance to each light at the vertex; the colour is interpolated (docs/shading-models.md, 4). With
// an albedo texture the ambient + diffuse part and the specular travel apart, so that the fragment
// stage multiplies only the former (as fixed-function GL's separate specular colour did).
#include "../common/scene.glsl"
#include "../common/object_vert.glsl"
#include "../common/albedo_vert.glsl"
#include "../common/lighting.glsl"
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
out vec3 v_color;
#ifdef HAS_ALBEDO
out vec3 v_specular;
#endif
void main() {
  vec3 n = normalize(a_normal);  // unit and never zero: the loader repairs zero normals
  vec3 e = eye_vector(a_position, n);
  vec3 ambient_diffuse, specular;
  shade_blinn_phong_terms(a_position, n, e, MATERIAL_OF(OBJECT_INDEX), ambient_diffuse, specular);
#ifdef HAS_ALBEDO
  v_color = ambient_diffuse;
  v_specular = specular;
#else
  v_color = ambient_diffuse + specular;
#endif
  PASS_OBJECT_INDEX();
  PASS_UV();
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
