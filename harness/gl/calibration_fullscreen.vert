#version 450 core
// One triangle that covers the viewport, from gl_VertexID alone (no vertex buffer).
void main() {
  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  gl_Position = vec4(p, 0.999, 1.0);
}
