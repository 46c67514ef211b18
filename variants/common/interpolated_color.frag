#version 450 core
// For per-vertex variants: the fragment stage writes the interpolated colour (times the albedo, plus
// the separate specular, when the scene has an albedo texture).
#include "scene.glsl"
#include "output.glsl"
#include "object_frag.glsl"
in vec3 v_color;
#ifdef HAS_ALBEDO
in vec3 v_specular;
in vec2 v_uv;
#endif
void main() {
#ifdef HAS_ALBEDO
  vec3 c = v_color * albedo_of(MATERIAL_OF(OBJECT_INDEX), v_uv) + v_specular;
#else
  vec3 c = v_color;
#endif
  WRITE_OUTPUTS(c, OBJECT_INDEX);
}
