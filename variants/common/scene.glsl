// The scene as every variant sees it: lights, per-object materials and the case's camera in uniform
// blocks (std140 layouts mirrored by harness/gl/gpu_scene.cpp and variants/common/program_variant.cpp).
// A light is 64 bytes, so that 1024 of them fit the 64 KiB that GL guarantees a uniform block.
struct Light {
  vec4 position;     // w >= 0: point light at xyz, w = 1 / R^2 (0: no range); w = -1: directional, xyz towards it
  vec4 ambient_k0;   // La, k0
  vec4 diffuse_k1;   // Ld, k1
  vec4 specular_k2;  // Ls, k2
};
#ifdef LIGHTS_CONSTANT
// --specialize constant: the lights' values are compiled in (LIGHTS_CONSTANT holds their initialiser
// list, added by ProgramVariant), so that the compiler folds them; `uniform` reads the block below.
const Light c_lights[NUM_LIGHTS] = Light[NUM_LIGHTS](LIGHTS_CONSTANT);
#define LIGHT(i) c_lights[i]
#elif NUM_LIGHTS > 0
layout(std140, binding = 0) uniform LightBlock { Light u_lights[NUM_LIGHTS]; };
#define LIGHT(i) u_lights[i]
#else
#define LIGHT(i) Light(vec4(0.0), vec4(0.0, 0.0, 0.0, 1.0), vec4(0.0), vec4(0.0))  // no light reaches: never read
#endif

struct Material {
  vec4 ambient;             // Ma, and the layer + 1 of the albedo that multiplies it (w; 0: none)
  vec4 diffuse;             // Md
  vec4 specular_shininess;  // Ms, s
};
#ifdef MATERIALS_CONSTANT
// --specialize constant: every object's material compiled in, like the lights.
const Material c_materials[NUM_OBJECTS] = Material[NUM_OBJECTS](MATERIALS_CONSTANT);
#define MATERIAL_OF(object) c_materials[object]
#else
layout(std140, binding = 1) uniform MaterialBlock { Material u_materials[NUM_OBJECTS]; };
#define MATERIAL_OF(object) u_materials[object]
#endif

#ifdef HAS_ALBEDO
// The albedo multiplies Ma and Md (docs/design.md, Scenes); ambient.w says which layer a material uses.
layout(binding = 1) uniform sampler2DArray u_albedo;
vec3 albedo_of(Material m, vec2 uv) { return m.ambient.w > 0.5 ? texture(u_albedo, vec3(uv, m.ambient.w - 1.0)).rgb : vec3(1.0); }
#endif

// The case's camera and constants, in a block of its own so that cases can share one program.
layout(std140, binding = 2) uniform FrameBlock {
  mat4 u_view_projection;
  vec3 u_camera_position;
  float u_min_light_distance;  // d_min (docs/design.md, Conventions)
  vec3 u_global_ambient;       // G
  vec3 u_view_back;            // unit, towards the camera along its axis: E of an infinite viewer
};
