// The lightmap variants: bake the scene's atlas once per (geometry, lights, density, shadows) through the
// run's bake cache (bake_ms), upload it as an RGBA16F (or RGBA32F) texture array with one layer per
// page (texture_bytes), and draw with one bilinear lookup per fragment; lightmap-spec adds per-pixel
// specular from the lights.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "harness/core/blob_cache.h"
#include "variants/common/program_variant.h"
#include "variants/lightmap/bake_cache.h"
#include "variants/lightmap/lightmap_baker.h"
#include "variants/lightmap/lightmap_variant.h"

namespace shadebench {
namespace {
class LightmapVariant : public ProgramVariant {
 public:
  explicit LightmapVariant(bool specular)
      : ProgramVariant(ProgramSpec{"variants/lightmap/lightmap.vert", "variants/lightmap/lightmap.frag",
                                   kUsePosition | kUseObject | (specular ? kUseNormal : 0u)}),
        specular_(specular) {}
  ~LightmapVariant() override {
    if (texture_) glDeleteTextures(1, &texture_);
    if (coordinates_) glDeleteBuffers(1, &coordinates_);
  }
  std::string unsupported_reason(const Scene& scene, size_t) const override { return make_atlas_baker(1.0)->unsupported_reason(scene); }

 protected:
  bool reads_lights() const override { return specular_; }  // the plain lightmap's bake read them
  void add_defines(const SceneGpu&, ShaderDefines& defines) const override {
    if (specular_) defines.push_back({"LIGHTMAP_SPECULAR", "1"});
  }
  void prepare_extra(const SceneGpu& scene, PrepareStats& stats) override {
    auto t0 = std::chrono::steady_clock::now();
    double store_ms = 0.0;
    const std::shared_ptr<const Blob> packed = bake_or_load(scene, stats, store_ms);
    const LightmapView map = *view_lightmap(*packed);  // packed here or checked by the load
    auto t1 = std::chrono::steady_clock::now();
    // The bake (or, on a hit, the load), not the copy into the cache that a miss then writes.
    stats.bake_ms = std::chrono::duration<double, std::milli>(t1 - t0).count() - store_ms;
    stats.atlas_utilization = map.utilization();
    if (map.density < scene.choices.lightmap_density) {
      char note[160];
      std::snprintf(note, sizeof note, "density lowered from %g to %.4g texels per unit (4 pages of 4096^2 hold no more)",
                    scene.choices.lightmap_density, map.density);
      stats.bake_note += std::string(stats.bake_note.empty() ? "" : "; ") + note;
    }
    stats.lightmap_texels = static_cast<size_t>(map.width) * map.height * map.pages;

    const GLenum format = scene.switches.lightmap_float32 ? GL_RGBA32F : GL_RGBA16F;
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D_ARRAY, texture_);
    glTexStorage3D(GL_TEXTURE_2D_ARRAY, 1, format, map.width, map.height, map.pages);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, 0, map.width, map.height, map.pages, GL_RGB, GL_FLOAT, map.rgb);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);  // the rings keep charts apart
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

    // Each vertex's (s, t, page, the page's scale), in the geometry's own vertex order (arrays: per
    // triangle corner).
    const Scene& s = scene.scene;
    size_t vertices = 0;
    for (const SceneObject& o : s.objects) vertices += o.mesh.positions.size();
    if (vertices != map.coordinate_count) throw std::runtime_error("the lightmap's vertex coordinates do not match the scene's vertices");
    std::vector<glm::vec4> coords;
    size_t base = 0;
    for (const SceneObject& o : s.objects) {
      auto add = [&](uint32_t v) {
        const glm::vec3 c = map.coordinates[base + v];
        coords.emplace_back(c, map.scales[static_cast<size_t>(c.z)]);
      };
      if (scene.geometry.path() == DrawPath::Arrays)
        for (uint32_t i : o.mesh.indices) add(i);
      else
        for (uint32_t v = 0; v < o.mesh.positions.size(); ++v) add(v);
      base += o.mesh.positions.size();
    }
    glGenBuffers(1, &coordinates_);
    glBindBuffer(GL_ARRAY_BUFFER, coordinates_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(coords.size() * sizeof(glm::vec4)), coords.data(), GL_STATIC_DRAW);
    glBindVertexArray(vao());
    glEnableVertexAttribArray(kChartUv);
    glVertexAttribPointer(kChartUv, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
    glBindVertexArray(0);
    glFinish();
    stats.upload_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
    stats.texture_bytes = stats.lightmap_texels * (scene.switches.lightmap_float32 ? 16 : 8);
    stats.geometry_bytes += coords.size() * sizeof(glm::vec4);
  }
  void bind_extra() const override {
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D_ARRAY, texture_);
  }

 private:
  // From the run's bake cache when it holds this bake, else baked, packed and stored there.
  std::shared_ptr<const Blob> bake_or_load(const SceneGpu& scene, PrepareStats& stats, double& store_ms) const {
    const auto baker = make_atlas_baker(scene.choices.lightmap_density);
    auto bake = [&] {
      const auto t0 = std::chrono::steady_clock::now();
      const BakedLightmap map = baker->bake(scene.scene, scene.light_list);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      char note[200];
      const int n = std::snprintf(note, sizeof note, "baked %zu texels in %.0f ms (%.3g M texels/s)", map.covered_texels, s * 1e3,
                                  map.covered_texels / s / 1e6);
      if (map.shadow_rays && n > 0 && static_cast<size_t>(n) < sizeof note)
        std::snprintf(note + n, sizeof note - static_cast<size_t>(n), ", %zu shadow rays (%.3g M rays/s)", map.shadow_rays,
                      map.shadow_rays / s / 1e6);
      stats.bake_note = note;
      return pack_lightmap(map);
    };
    if (!scene.bakes) return bake();
    const uint64_t key = bake_key(scene.scene, scene.light_list, scene.choices.lightmap_density);
    if (auto bytes = scene.bakes->load(key, "sblm"))
      if (view_lightmap(*bytes)) {
        stats.bake_cache = "hit";
        return bytes;
      }
    stats.bake_cache = "miss";
    auto packed = bake();
    const auto t0 = std::chrono::steady_clock::now();
    try {
      scene.bakes->store(key, "sblm", packed);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "shadebench: warning: %s (the bake is not cached on disk)\n", e.what());
    }
    store_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    char note[64];
    std::snprintf(note, sizeof note, "; cached in %.0f ms", store_ms);
    stats.bake_note += note;
    return packed;
  }

  bool specular_;
  GLuint texture_ = 0, coordinates_ = 0;
};
}  // namespace

std::unique_ptr<Variant> make_lightmap_variant() { return std::make_unique<LightmapVariant>(false); }
std::unique_ptr<Variant> make_lightmap_spec_variant() { return std::make_unique<LightmapVariant>(true); }

}  // namespace shadebench
