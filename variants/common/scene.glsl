// The scene as every variant sees it: lights and per-object materials in uniform blocks (std140
// layouts mirrored by harness/gl/gpu_scene.cpp), the camera and the global ambient as uniforms.
// A light is 64 bytes, so that 1024 of them fit the 64 KiB that GL guarantees a uniform block;
// uniform blocks are read faster than storage blocks on llvmpipe.
struct Light {
  vec4 position;     // w = 1: point light at xyz; w = 0: directional, xyz towards the light
  vec4 ambient_k0;   // La, k0
  vec4 diffuse_k1;   // Ld, k1
  vec4 specular_k2;  // Ls, k2
};
layout(std140, binding = 0) uniform LightBlock { Light u_lights[NUM_LIGHTS]; };

struct Material {
  vec4 ambient;             // Ma
  vec4 diffuse;             // Md
  vec4 specular_shininess;  // Ms, s
};
layout(std140, binding = 1) uniform MaterialBlock { Material u_materials[NUM_OBJECTS]; };

uniform mat4 u_view_projection;
uniform vec3 u_camera_position;
uniform vec3 u_global_ambient;  // G
