#version 450 core
// Lightmap: the vertex stage maps the object's chart coordinate into its layer of the lightmap array.
#include "../common/scene.glsl"
layout(location = 0) in vec3 a_position;
layout(location = 3) in vec2 a_chart_uv;
layout(location = 4) in uint a_object;
// Per object: texture coordinate = chart_uv * xy + zw (see variants/lightmap/chart_baker.cpp).
layout(std430, binding = 2) readonly buffer ChartBlock { vec4 u_chart_transform[NUM_OBJECTS]; };
out vec2 v_lightmap_uv;
flat out uint v_object;
void main() {
  vec4 t = u_chart_transform[a_object];
  v_lightmap_uv = a_chart_uv * t.xy + t.zw;
  v_object = a_object;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
