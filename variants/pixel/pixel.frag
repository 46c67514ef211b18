#version 450 core
// Per-pixel Blinn-Phong with point-light attenuation: the interpolated normal is renormalised and
// L, d, E and H are exact at each fragment (docs/shading-models.md, 5, with its faults removed).
#include "../common/scene.glsl"
#include "../common/lighting.glsl"
#include "../common/output.glsl"
#include "../common/object_frag.glsl"
in vec3 v_position;
in vec3 v_normal;
#ifdef HAS_ALBEDO
in vec2 v_uv;
#endif
void main() {
  vec3 n = normalize(v_normal);
  vec3 e = normalize(u_camera_position - v_position);
  Material m = MATERIAL_OF(OBJECT_INDEX);
#ifdef HAS_ALBEDO
  vec3 albedo = albedo_of(m, v_uv);  // multiplies Ma and Md, not Ms
  m.ambient.rgb *= albedo;
  m.diffuse.rgb *= albedo;
#endif
  WRITE_OUTPUTS(shade_blinn_phong(v_position, n, e, m), OBJECT_INDEX);
}
