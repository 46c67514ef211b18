// The scene as every variant sees it: lights and per-object materials in SSBOs (std430 layouts
// mirrored by harness/gl/gpu_scene.cpp), the camera and the global ambient as uniforms.
struct Light {
  vec4 position;     // w = 1: point light at xyz; w = 0: directional, xyz towards the light
  vec4 attenuation;  // k0, k1, k2
  vec4 ambient;      // La
  vec4 diffuse;      // Ld
  vec4 specular;     // Ls
};
layout(std430, binding = 0) readonly buffer LightBlock { Light u_lights[NUM_LIGHTS]; };

struct Material {
  vec4 ambient;             // Ma
  vec4 diffuse;             // Md
  vec4 specular_shininess;  // Ms, s
};
layout(std430, binding = 1) readonly buffer MaterialBlock { Material u_materials[NUM_OBJECTS]; };

uniform mat4 u_view_projection;
uniform vec3 u_camera_position;
uniform vec3 u_global_ambient;  // G
