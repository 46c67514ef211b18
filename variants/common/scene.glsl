// The scene as every variant sees it: lights and per-object materials in uniform blocks (std140
// layouts mirrored by harness/gl/gpu_scene.cpp), the camera and the global ambient as uniforms.
// A light is 64 bytes, so that 1024 of them fit the 64 KiB that GL guarantees a uniform block.
struct Light {
  vec4 position;     // w = 1: point light at xyz; w = 0: directional, xyz towards the light
  vec4 ambient_k0;   // La, k0
  vec4 diffuse_k1;   // Ld, k1
  vec4 specular_k2;  // Ls, k2
};
#ifdef LIGHTS_CONSTANT
// Few static lights are compiled in as constants (LIGHTS_CONSTANT holds their initialiser list, added
// by ProgramVariant), so that the compiler folds light and material products; more lights, or lights
// that move, come from the uniform block.
const Light c_lights[NUM_LIGHTS] = Light[NUM_LIGHTS](LIGHTS_CONSTANT);
#define LIGHT(i) c_lights[i]
#else
layout(std140, binding = 0) uniform LightBlock { Light u_lights[NUM_LIGHTS]; };
#define LIGHT(i) u_lights[i]
#endif

struct Material {
  vec4 ambient;             // Ma
  vec4 diffuse;             // Md
  vec4 specular_shininess;  // Ms, s
};
#ifdef MATERIAL_CONSTANT
// A single-object scene gets its material as compile-time constants (ProgramVariant adds the defines),
// which the compiler folds into the lighting: one feature the case does not need, a buffer read.
const Material c_material = Material(vec4(MATERIAL_AMBIENT, MATERIAL_TEXTURED), vec4(MATERIAL_DIFFUSE, 0.0),
                                     vec4(MATERIAL_SPECULAR, MATERIAL_SHININESS));
#define MATERIAL_OF(object) c_material
#else
layout(std140, binding = 1) uniform MaterialBlock { Material u_materials[NUM_OBJECTS]; };
#define MATERIAL_OF(object) u_materials[object]
#endif

#ifdef HAS_ALBEDO
// The albedo multiplies Ma and Md (docs/design.md, Scenes); ambient.w says whether a material uses it.
layout(binding = 1) uniform sampler2D u_albedo;
vec3 albedo_of(Material m, vec2 uv) { return m.ambient.w > 0.5 ? texture(u_albedo, uv).rgb : vec3(1.0); }
#endif

uniform mat4 u_view_projection;
uniform vec3 u_camera_position;
uniform vec3 u_global_ambient;  // G
uniform float u_min_light_distance;  // d_min (docs/design.md, Conventions)
