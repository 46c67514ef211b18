#pragma once
// The one interface between the harness and a shading variant. A variant owns its shaders and GL
// objects; the harness owns the scene's buffers (SceneGpu), the render targets and the clock.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "harness/gl/gpu_scene.h"
#include "variants/catalog.h"

namespace shadebench {

struct PrepareStats {
  double compile_ms = 0.0;          // compile + link of the timed program
  double upload_ms = 0.0;           // the variant's own uploads (textures); the harness adds the scene's
  double bake_ms = -1.0;            // < 0: not applicable; on a bake-cache hit, what loading it took
  double atlas_utilization = -1.0;  // < 0: no atlas; covered texels over the atlas's texels
  size_t lightmap_texels = 0;       // the atlas's texels (all pages)
  std::string bake_cache;           // hit or miss ("" where nothing is baked, or no cache)
  size_t texture_bytes = 0;
  size_t geometry_bytes = 0;                     // the variant's own extra vertex data
  std::string guards;                            // the trap guards compiled in (docs/design.md, Conventions), ';'-separated
  size_t programs = 0, programs_from_cache = 0;  // the programs the case uses, and how many the cache had
  std::vector<uint32_t> lights_per_object;       // lights each object's program evaluates (0: reads none)
  std::string draw_note;                         // what culling left: objects drawn, lights per object, programs
  std::string bake_note;                         // what a bake did: texels and shadow rays, and their rates
  std::string variant_note;                      // what the variant chose for the scene (the matched Phong exponents)
};

enum class Pass {
  Timed,   // into the timed target (--color-format), colour only
  Scored,  // into the RGBA32F target, also writing object ids (location 1)
};

class Variant {
 public:
  virtual ~Variant() = default;
  // Empty when the variant can draw `scene` under `lights` lights; else why not (the case becomes a
  // `skipped` row). Called with the case's GL context current.
  virtual std::string unsupported_reason(const Scene&, size_t /*lights*/) const { return {}; }
  // Builds programs and resources. Throws std::runtime_error (the case becomes a `failed` row).
  virtual void prepare(const SceneGpu& scene, PrepareStats& stats) = 0;
  // Issues this frame's draws; the harness has bound and cleared the target. The hot path: no
  // allocation, no GL queries, no state the frame does not need. Never Pass::Timed for a scene whose
  // timed_pass is false.
  virtual void draw(Pass pass, int frame_index) = 0;
};

// Builds the variant a catalogue row describes (variants/registry/make_variant.cpp).
std::unique_ptr<Variant> make_variant(const VariantInfo& info);

}  // namespace shadebench
