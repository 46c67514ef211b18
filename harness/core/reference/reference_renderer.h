#pragma once
// The independent reference: a CPU ray caster in double precision of the exact per-pixel model of
// docs/shading-models.md section 5 with the lecture's faults removed (every light, exact H = normalize(L + E)
// and distance per point, specular only where N.L > 0), on the exact analytic surfaces that generators
// hand over, or on the mesh itself (Embree) with interpolated vertex normals. It shares no code with
// the GLSL. Pixel (i, j) is sampled at (i + 0.5, j + 0.5), row 0 at the top (docs/design.md, Conventions).
#include <cstdint>
#include <string>
#include <vector>

#include "harness/core/image.h"
#include "harness/core/reference/scene_caster.h"
#include "harness/core/reference/shading_model.h"
#include "scenes/scene.h"

namespace shadebench {

struct ReferenceImage {
  ImageRgbaF color;  // linear RGB, alpha 1; background black
  ImageIds ids;      // object index + 1 at the pixel centre, 0 = background
};

// Which model the reference evaluates. The default is the truth every variant is scored against; the
// others are a variant's own model in double, for the stress suite (docs/robustness.md).
struct ReferenceOptions {
  LightingTerms terms = LightingTerms::BlinnPhong;
  bool per_vertex = false;     // evaluate at the hit triangle's corners and interpolate (needs mesh_surfaces)
  bool mesh_surfaces = false;  // intersect the tessellation even where an analytic surface exists
};

// `spp` N gives N x N stratified samples per pixel (sub-cell centres). Runs on all cores.
ReferenceImage render_reference(const Scene& scene, const std::vector<Light>& lights, int width, int height, int spp,
                                const ReferenceOptions& options = {});

// The lit colour at a surface point (world coordinates): shared by the ray caster and its closed-form
// tests. `albedo` multiplies Ma and Md (the albedo texture's value at the point; 1 without one).
glm::dvec3 shade_exact(const glm::dvec3& p, const glm::dvec3& n, const glm::dvec3& eye, const Material& m, const glm::dvec3& global_ambient,
                       const std::vector<Light>& lights, const glm::dvec3& albedo = glm::dvec3(1.0), double min_light_distance = 0.0);

// The reference's colour at a hit (lights in the frame of `eye`), under `options`' model; `lit`, where
// given, the lights that reach the hit (shadow_rays).
glm::dvec3 reference_color(const Scene& scene, const SurfaceHit& hit, const glm::dvec3& eye, const std::vector<FrameLight<double>>& lights,
                           const ReferenceOptions& options, const unsigned char* lit = nullptr);

// Content hash of everything the reference depends on (surfaces or mesh, materials, lights, camera,
// size, spp, options, and the renderer's version), for the on-disk cache.
uint64_t reference_key(const Scene& scene, const std::vector<Light>& lights, int width, int height, int spp,
                       const ReferenceOptions& options = {});

}  // namespace shadebench
