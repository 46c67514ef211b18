#version 450 core
layout(location = 0) out vec4 o_color;
void main() { o_color = vec4(0.2, 0.3, 0.4, 1.0); }
