// The lecture's lighting terms (docs/shading-models.md), shared by the variants so that they differ only in
// where (vertex or fragment) and what they evaluate. Each guard names its trap; docs/design.md,
// Conventions, states the rules, and the reference applies them too.

#ifdef HAS_LIGHT_RANGES
// A ranged light's window (1 - (d/R)^4)^2 within R, 0 beyond (docs/design.md, Light culling); an
// unranged one has 1 / R^2 = 0, so 1.
float range_window(float d2, float inv_range2) {
  float x2 = d2 * inv_range2;
  float w = clamp(1.0 - x2 * x2, 0.0, 1.0);
  return w * w;
}
#define RANGE_WINDOW(d2, inv_range2) range_window(d2, inv_range2)
#else
#define RANGE_WINDOW(d2, inv_range2) 1.0  // no light has a range: nothing to compile
#endif

// A point light's attenuation at distance d (d2 = d^2): 1 / (k0 + k1 d + k2 d^2) times its range window.
float distance_attenuation(Light light, float d, float d2) {
  return RANGE_WINDOW(d2, light.position.w) / (light.ambient_k0.w + light.diffuse_k1.w * d + light.specular_k2.w * d2);
}

// Unit vector towards light `light` from `p` (surface normal `n`), and the attenuation
// att = 1 / (k0 + k1 d + k2 d^2) (1 for directional lights, as fixed-function OpenGL does). d^2 comes
// straight from the dot product and d from one inverse square root.
vec3 light_vector(Light light, vec3 p, vec3 n, out float att) {
#ifdef HAS_DIRECTIONAL_LIGHTS
  if (light.position.w < 0.0) {
    att = 1.0;
    return normalize(light.position.xyz);  // never zero: the loader refuses a zero direction
  }
#endif
  vec3 to_light = light.position.xyz - p;
  float d2 = dot(to_light, to_light);
#ifdef GUARD_MIN_LIGHT_DISTANCE
  // Trap: a light on the surface (d = 0) with k0 = 0 makes att infinite and L = 0/0; d is at least
  // d_min, and within d_min the light shines along the normal.
  float min_d2 = u_min_light_distance * u_min_light_distance;
  float clamped_d2 = max(d2, min_d2);
  float inv_d = inversesqrt(clamped_d2);
  att = distance_attenuation(light, clamped_d2 * inv_d, clamped_d2);
  return d2 < min_d2 ? n : to_light * inv_d;
#else
  // Compiled where no light comes within d_min of a surface (scenes/trap_checks.h): the same values.
  float inv_d = inversesqrt(d2);
  att = distance_attenuation(light, d2 * inv_d, d2);
  return to_light * inv_d;
#endif
}

#ifdef INTERPOLATED_DISTANCE
// An approximation (pixel-interpolated-distance, variants/registry/registry.cpp): d is the vertices' distances interpolated
// (INTERPOLATED_LIGHT_DISTANCE(i), declared by the fragment stage), the attenuation is per fragment from
// it, and L stays exact.
vec3 light_vector_at_distance(Light light, float d, vec3 p, vec3 n, out float att) {
#ifdef HAS_DIRECTIONAL_LIGHTS
  if (light.position.w < 0.0) {
    att = 1.0;
    return normalize(light.position.xyz);
  }
#endif
  vec3 to_light = light.position.xyz - p;
  float d2 = dot(to_light, to_light);
#ifdef GUARD_MIN_LIGHT_DISTANCE
  d = max(d, u_min_light_distance);
  if (d2 < u_min_light_distance * u_min_light_distance) to_light = n;
#endif
  att = distance_attenuation(light, d, d * d);
  return normalize(to_light);
}
#define LIGHT_VECTOR(i, p, n, att) light_vector_at_distance(LIGHT(i), INTERPOLATED_LIGHT_DISTANCE(i), p, n, att)
#else
#define LIGHT_VECTOR(i, p, n, att) light_vector(LIGHT(i), p, n, att)
#endif

// Unit vector towards the eye; trap: a vertex at the eye (only behind the near plane) would give 0/0.
// INFINITE_VIEWER (an approximation, docs/design.md): E is the view axis everywhere, (0, 0, 1) in eye
// space, as the fixed-function half vector assumes.
vec3 eye_vector(vec3 p, vec3 n) {
#ifdef INFINITE_VIEWER
  return u_view_back;
#else
  vec3 v = u_camera_position - p;
  float len2 = dot(v, v);
  return len2 > 0.0 ? v * inversesqrt(len2) : n;
#endif
}

// max(N.H, 0)^s. Traps: GLSL leaves pow(x, y) undefined for x < 0 and for x = 0 with y <= 0, and N.H
// can round past 1: the base is clamped to [0, 1] and s = 0 gives 1 (pow(0, 0) = 1); pow(0, s > 0) = 0
// is defined.
float specular_power(float n_dot_h, float shininess) {
  return shininess == 0.0 ? 1.0 : pow(clamp(n_dot_h, 0.0, 1.0), shininess);
}

// Blinn-Phong's specular factor. Trap: L = -E makes H = normalize(0); there is no half vector, so no
// specular where |L + E|^2 < 1e-10. SPECULAR_PHONG (an approximation): the lecture's Phong, R.E with
// R = reflect(-L, N), at the material's exponent (which the matched variants replace).
float blinn_phong_factor(vec3 n, vec3 l, vec3 e, float shininess) {
#ifdef SPECULAR_PHONG
  return specular_power(dot(reflect(-l, n), e), shininess);
#else
  vec3 sum = l + e;
  float len2 = dot(sum, sum);
  return len2 < 1e-10 ? 0.0 : specular_power(dot(n, sum * inversesqrt(len2)), shininess);
#endif
}

// UNGATED_SPECULAR (an approximation): specular where N.L <= 0 too, as the lecture's pixel shader adds it.
#ifdef UNGATED_SPECULAR
#define SPECULAR_GATE(n_dot_l) true
#else
#define SPECULAR_GATE(n_dot_l) ((n_dot_l) > 0.0)
#endif

// G Ma + sum att (La Ma + Ld Md max(N.L, 0)): ambient plus Lambert, no specular.
vec3 shade_lambert(vec3 p, vec3 n, Material m) {
  vec3 c = u_global_ambient * m.ambient.rgb;
  for (int i = 0; i < NUM_LIGHTS; ++i) {
    float att;
    vec3 l = LIGHT_VECTOR(i, p, n, att);
    c += att * (LIGHT(i).ambient_k0.rgb * m.ambient.rgb + LIGHT(i).diffuse_k1.rgb * m.diffuse.rgb * max(dot(n, l), 0.0));
  }
  return c;
}

// The full model: Lambert plus Blinn-Phong specular with the exact local viewer e (unit, towards the
// camera) and H = normalize(L + E), specular only where N.L > 0 (docs/shading-models.md, section 4).
// The ambient + diffuse part (which an albedo multiplies) and the specular part come back apart.
void shade_blinn_phong_terms(vec3 p, vec3 n, vec3 e, Material m, out vec3 ambient_diffuse, out vec3 specular) {
  ambient_diffuse = u_global_ambient * m.ambient.rgb;
  specular = vec3(0.0);
  for (int i = 0; i < NUM_LIGHTS; ++i) {
    float att;
    vec3 l = LIGHT_VECTOR(i, p, n, att);
    float n_dot_l = dot(n, l);
    ambient_diffuse += att * (LIGHT(i).ambient_k0.rgb * m.ambient.rgb);
    if (n_dot_l > 0.0) ambient_diffuse += att * (LIGHT(i).diffuse_k1.rgb * m.diffuse.rgb * n_dot_l);
    if (SPECULAR_GATE(n_dot_l))
      specular += att * (LIGHT(i).specular_k2.rgb * m.specular_shininess.rgb * blinn_phong_factor(n, l, e, m.specular_shininess.w));
  }
}

vec3 shade_blinn_phong(vec3 p, vec3 n, vec3 e, Material m) {
  vec3 ambient_diffuse, specular;
  shade_blinn_phong_terms(p, n, e, m, ambient_diffuse, specular);
  return ambient_diffuse + specular;
}

// The specular part alone, sum att Ls Ms (N.H)^s where N.L > 0: what lightmap-spec adds to its bake.
vec3 shade_specular(vec3 p, vec3 n, vec3 e, Material m) {
  vec3 specular = vec3(0.0);
  for (int i = 0; i < NUM_LIGHTS; ++i) {
    float att;
    vec3 l = LIGHT_VECTOR(i, p, n, att);
    if (dot(n, l) > 0.0)
      specular += att * (LIGHT(i).specular_k2.rgb * m.specular_shininess.rgb * blinn_phong_factor(n, l, e, m.specular_shininess.w));
  }
  return specular;
}
