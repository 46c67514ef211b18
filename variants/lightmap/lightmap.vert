#version 450 core
// Lightmap: the vertex's atlas coordinate (s, t, page) and its page's scale come from the bake
// (variants/lightmap/lightmap_variant.cpp); lightmap-spec also passes the position and normal on.
#include "../common/scene.glsl"
#include "../common/object_vert.glsl"
#include "../common/albedo_vert.glsl"
layout(location = 0) in vec3 a_position;
layout(location = 3) in vec4 a_lightmap;  // s, t, page, the page's scale
out vec3 v_lightmap;
flat out float v_lightmap_scale;
#ifdef LIGHTMAP_SPECULAR
layout(location = 1) in vec3 a_normal;
out vec3 v_position;
out vec3 v_normal;
#endif
void main() {
  v_lightmap = a_lightmap.xyz;
  v_lightmap_scale = a_lightmap.w;
#ifdef LIGHTMAP_SPECULAR
  v_position = a_position;
  v_normal = a_normal;
#endif
  PASS_OBJECT_INDEX();
  PASS_UV();
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
