#version 450 core
// Per-pixel Blinn-Phong with point-light attenuation: the interpolated normal is renormalised and
// L, d, E and H are exact at each fragment (shading-models.md, 5, with its faults removed).
#include "../common/scene.glsl"
#include "../common/lighting.glsl"
#include "../common/output.glsl"
#include "../common/object_frag.glsl"
in vec3 v_position;
in vec3 v_normal;
void main() {
  vec3 n = normalize(v_normal);
  vec3 e = normalize(u_camera_position - v_position);
  WRITE_OUTPUTS(shade_blinn_phong(v_position, n, e, MATERIAL_OF(OBJECT_INDEX)), OBJECT_INDEX);
}
