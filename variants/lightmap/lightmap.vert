#version 450 core
// Lightmap: the vertex stage maps the object's chart coordinate into its layer of the lightmap array.
#include "../common/scene.glsl"
#include "../common/object_vert.glsl"
#include "../common/albedo_vert.glsl"
layout(location = 0) in vec3 a_position;
layout(location = 3) in vec2 a_chart_uv;
// Per object: texture coordinate = chart_uv * transform.xy + transform.zw (variants/lightmap/chart_baker.cpp),
// and the layer's scale (lightmap_variant.cpp).
struct Chart {
  vec4 transform;
  vec4 scale;
};
layout(std430, binding = 2) readonly buffer ChartBlock { Chart u_charts[NUM_OBJECTS]; };
out vec2 v_lightmap_uv;
flat out float v_lightmap_scale;
void main() {
  vec4 t = u_charts[OBJECT_INDEX].transform;
  v_lightmap_uv = a_chart_uv * t.xy + t.zw;
  v_lightmap_scale = u_charts[OBJECT_INDEX].scale.x;
  PASS_OBJECT_INDEX();
  PASS_UV();
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
