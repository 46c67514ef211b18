#pragma once
// The Phong exponent that matches a Blinn-Phong highlight (docs/design.md, Approximations): the rule of
// thumb says Phong needs about a quarter of Blinn-Phong's exponent; this measures it once per shininess
// value on one fixed scene, and every `*-phong-matched` case uses the result.
//
// The fixed scene: a sphere seen by a distant viewer along E, lit by one distant light at 0, 30 and 60
// degrees from E. Its image, pixel by pixel, samples the sphere's normals N with the density of their
// projected area (N.E) d(omega); the error is the squared difference of the two specular factors,
// max(N.H, 0)^s and max(R.E, 0)^p with R = reflect(-L, N), over the normals that face both the viewer and
// the light (where both models add specular), summed over the three lights.
namespace shadebench {

// The integral over normals N with N.E > 0 and N.L > 0 of (max(N.H,0)^s - max(R.E,0)^p)^2 (N.E) d(omega),
// for L at `light_angle` radians from E, by the midpoint rule on a grid centred on H (fine enough for
// any s up to 1e4: it spans the lobes, not the hemisphere, when they are narrow).
double lobe_difference(double blinn_exponent, double phong_exponent, double light_angle);

struct PhongMatch {
  double shininess = 0;       // Blinn-Phong's s
  double exponent = 0;        // the Phong exponent p that minimises the summed lobe_difference
  double error_same = 0;      // relative L2 difference at p = s (the lecture's Phong at the same exponent)
  double error_matched = 0;   // relative L2 difference at the matched p
  int evaluations = 0;        // how many exponents the search tried
  bool at_range_end = false;  // the best scanned exponent was s/16 or s: the true match may lie beyond
};
// Memoised per s (thread-safe). s = 0 gives p = 0 (both factors are 1). The search: 33 exponents spaced
// evenly in log p over [s/16, s], then a golden-section search between the best one's neighbours to a
// relative width of 1e-6. Throws std::invalid_argument outside [0, 1e4].
PhongMatch match_phong_exponent(double shininess);

}  // namespace shadebench
