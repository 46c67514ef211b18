#version 450 core
// A fixed sphere in clip space with a fixed directional light: no camera, no scene, no variant.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
out vec3 v_normal;
void main() {
  v_normal = a_normal;
  gl_Position = vec4(a_position.x * 0.5625, a_position.y, -a_position.z * 0.5, 1.0);
}
