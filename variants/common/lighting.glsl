// The lecture's lighting terms (docs/shading-models.md), shared by the variants so that they differ only in
// where (vertex or fragment) and what they evaluate.

// Unit vector towards light `light` from `p`, and the attenuation att = 1 / (k0 + k1 d + k2 d^2)
// (1 for directional lights, as fixed-function OpenGL does). d^2 comes straight from the dot product
// and d from one inverse square root: the same model with one sqrt and one division fewer.
vec3 light_vector(Light light, vec3 p, out float att) {
#ifdef HAS_DIRECTIONAL_LIGHTS
  if (light.position.w == 0.0) {
    att = 1.0;
    return normalize(light.position.xyz);
  }
#endif
  vec3 to_light = light.position.xyz - p;
  float d2 = dot(to_light, to_light);
  float inv_d = inversesqrt(d2);
  att = 1.0 / (light.ambient_k0.w + light.diffuse_k1.w * (d2 * inv_d) + light.specular_k2.w * d2);
  return to_light * inv_d;
}

// max(N.H, 0)^s with s = 0 meaning 1 (docs/design.md, Conventions: GLSL leaves pow(0, 0) undefined).
float specular_power(float n_dot_h, float shininess) {
  return shininess == 0.0 ? 1.0 : pow(max(n_dot_h, 0.0), shininess);
}

// G Ma + sum att (La Ma + Ld Md max(N.L, 0)): ambient plus Lambert, no specular.
vec3 shade_lambert(vec3 p, vec3 n, Material m) {
  vec3 c = u_global_ambient * m.ambient.rgb;
  for (int i = 0; i < NUM_LIGHTS; ++i) {
    float att;
    vec3 l = light_vector(LIGHT(i), p, att);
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
    vec3 l = light_vector(LIGHT(i), p, att);
    float n_dot_l = dot(n, l);
    ambient_diffuse += att * (LIGHT(i).ambient_k0.rgb * m.ambient.rgb);
    if (n_dot_l > 0.0) {
      vec3 h = normalize(l + e);
      ambient_diffuse += att * (LIGHT(i).diffuse_k1.rgb * m.diffuse.rgb * n_dot_l);
      specular += att * (LIGHT(i).specular_k2.rgb * m.specular_shininess.rgb * specular_power(dot(n, h), m.specular_shininess.w));
    }
  }
}

vec3 shade_blinn_phong(vec3 p, vec3 n, vec3 e, Material m) {
  vec3 ambient_diffuse, specular;
  shade_blinn_phong_terms(p, n, e, m, ambient_diffuse, specular);
  return ambient_diffuse + specular;
}
