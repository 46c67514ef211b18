#version 450 core
// One bilinear lookup per fragment in a layer chosen per object, as a lightmap does.
layout(binding = 0) uniform sampler2DArray u_texture;
layout(location = 0) out vec4 o_color;
in vec2 v_chart_uv;
flat in uint v_layer;
void main() {
  o_color = vec4(texture(u_texture, vec3(v_chart_uv, float(v_layer))).rgb, 1.0);
}
