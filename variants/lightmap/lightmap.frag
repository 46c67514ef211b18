#version 450 core
// Lightmap: one bilinear lookup of the baked light (ambient + attenuated diffuse, shadowed where the
// scene has shadows), times the albedo texture where the scene has one. A plain lightmap holds no
// specular; lightmap-spec adds per-pixel Blinn-Phong specular from the same lights, unshadowed.
#include "../common/scene.glsl"
#ifdef LIGHTMAP_SPECULAR
#include "../common/lighting.glsl"
#endif
#include "../common/output.glsl"
#include "../common/object_frag.glsl"
layout(binding = 0) uniform sampler2DArray u_lightmap;
in vec3 v_lightmap;
flat in float v_lightmap_scale;  // each page is stored scaled so that its peak is 2^15 (half floats' range)
#ifdef HAS_ALBEDO
in vec2 v_uv;
#endif
#ifdef LIGHTMAP_SPECULAR
in vec3 v_position;
in vec3 v_normal;
#endif
void main() {
  vec3 light = texture(u_lightmap, vec3(v_lightmap.xy, floor(v_lightmap.z + 0.5))).rgb * v_lightmap_scale;
  Material m = MATERIAL_OF(OBJECT_INDEX);
#ifdef HAS_ALBEDO
  light *= albedo_of(m, v_uv);
#endif
#ifdef LIGHTMAP_SPECULAR
  vec3 e = eye_vector(v_position, vec3(0.0, 0.0, 1.0));
  vec3 n = normalize(v_normal);
#ifdef GUARD_VANISHING_NORMALS
  // Trap, as pixel.frag: a (near) zero interpolated normal gives way to the face normal towards the eye.
  vec3 f = normalize(cross(dFdx(v_position), dFdy(v_position)));
  if (dot(v_normal, v_normal) < 1e-6) n = dot(f, e) < 0.0 ? -f : f;
#endif
  light += shade_specular(v_position, n, e, m);
#endif
  WRITE_OUTPUTS(light, OBJECT_INDEX);
}
