#version 450 core
// Lightmap: one bilinear lookup of the baked light (ambient + attenuated diffuse), times the albedo
// texture where the scene has one. No specular: a plain lightmap cannot store it.
#include "../common/scene.glsl"
#include "../common/output.glsl"
#include "../common/object_frag.glsl"
layout(binding = 0) uniform sampler2DArray u_lightmap;
in vec2 v_lightmap_uv;
flat in float v_lightmap_scale;  // each layer is stored divided by its peak (half floats' range)
#ifdef HAS_ALBEDO
in vec2 v_uv;
#endif
void main() {
  vec3 light = texture(u_lightmap, vec3(v_lightmap_uv, float(OBJECT_INDEX))).rgb * v_lightmap_scale;
#ifdef HAS_ALBEDO
  light *= albedo_of(MATERIAL_OF(OBJECT_INDEX), v_uv);
#endif
  WRITE_OUTPUTS(light, OBJECT_INDEX);
}
