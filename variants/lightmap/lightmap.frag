#version 450 core
// Lightmap: one bilinear lookup of the baked light (ambient + attenuated diffuse), times the albedo
// (1 until scenes carry albedo textures). No specular: a plain lightmap cannot store it.
#include "../common/output.glsl"
#include "../common/object_frag.glsl"
layout(binding = 0) uniform sampler2DArray u_lightmap;
in vec2 v_lightmap_uv;
void main() {
  vec3 light = texture(u_lightmap, vec3(v_lightmap_uv, float(OBJECT_INDEX))).rgb;
  WRITE_OUTPUTS(light, OBJECT_INDEX);
}
