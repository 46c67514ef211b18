#version 450 core
layout(location = 0) out vec4 o_color;
in vec3 v_normal;
void main() {
  float d = max(dot(normalize(v_normal), normalize(vec3(0.3, 0.5, -0.8))), 0.0);
  o_color = vec4(vec3(0.1 + 0.8 * d), 1.0);
}
