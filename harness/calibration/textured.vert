#version 450 core
// The texture calibration's fixed view: the spheres layout (3x3 unit spheres on a 12x12 ground) seen
// from a fixed camera, each object mapping its chart coordinate into its own layer.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec2 a_chart_uv;
layout(location = 2) in uint a_layer;
layout(location = 0) uniform mat4 u_view_projection;
out vec2 v_chart_uv;
flat out uint v_layer;
void main() {
  v_chart_uv = a_chart_uv;
  v_layer = a_layer;
  gl_Position = u_view_projection * vec4(a_position, 1.0);
}
