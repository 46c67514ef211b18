#version 450 core
// Lightmap: the vertex stage maps the object's chart coordinate into its layer of the lightmap array.
#include "../common/scene.glsl"
#include "../common/object_vert.glsl"
#include "../common/albedo_vert.glsl"
layout(location = 0) in vec3 a_position;
layout(location = 3) in vec2 a_chart_uv;
// Per object: texture coordinate = chart_uv * xy + zw (see variants/lightmap/chart_baker.cpp).
layout(std430, binding = 2) readonly buffer ChartBlock { vec4 u_chart_transform[NUM_OBJECTS]; };
out vec2 v_lightmap_uv;
void main() {
  vec4 t = u_chart_transform[OBJECT_INDEX];
  v_lightmap_uv = a_chart_uv * t.xy + t.zw;
  PASS_OBJECT_INDEX();
  PASS_UV();
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
