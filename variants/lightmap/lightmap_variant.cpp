// The lightmap variant: bakes once per case (bake_ms), uploads an RGBA16F texture array with one layer
// per object (texture_bytes), and draws with a single lookup per fragment.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "harness/core/blob_cache.h"
#include "variants/common/program_variant.h"
#include "variants/lightmap/bake_cache.h"
#include "variants/lightmap/lightmap_baker.h"

namespace shadebench {
namespace {
constexpr int kTexelsPerSide = 256;  // per object chart; the later atlas issue makes this a choice
constexpr GLuint kChartBinding = 2;

class LightmapVariant : public ProgramVariant {
 public:
  LightmapVariant()
      : ProgramVariant("variants/lightmap/lightmap.vert", "variants/lightmap/lightmap.frag",
                       kUsePosition | kUseChartUv | kUseObject),
        baker_(make_chart_baker(kTexelsPerSide)) {}
  ~LightmapVariant() override {
    if (texture_) glDeleteTextures(1, &texture_);
    if (charts_) glDeleteBuffers(1, &charts_);
  }
  std::string unsupported_reason(const Scene& scene) const override { return baker_->unsupported_reason(scene); }

 protected:
  bool reads_lights() const override { return false; }  // the bake read them
  void prepare_extra(const SceneGpu& scene, PrepareStats& stats) override {
    auto t0 = std::chrono::steady_clock::now();
    BakedLightmap map = bake_or_load(scene, stats);
    auto t1 = std::chrono::steady_clock::now();
    stats.bake_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();

    // Trap: RGBA16F overflows past 65504 and flushes below 6e-8, so a scene lit at 1e6 or 1e-6 would
    // bake to Inf or 0. Each layer is stored divided by its largest value and multiplied back when read.
    const size_t layer_floats = static_cast<size_t>(map.texels_u) * map.texels_v * 4;
    std::vector<glm::vec4> charts;
    for (int layer = 0; layer < map.layers; ++layer) {
      float* texels = map.rgba.data() + layer * layer_floats;
      float peak = 0.0f;
      for (size_t i = 0; i < layer_floats; ++i)
        if (i % 4 != 3) peak = std::max(peak, texels[i]);
      const float scale = peak > 0.0f && std::isfinite(peak) ? peak : 1.0f;
      for (size_t i = 0; i < layer_floats; ++i)
        if (i % 4 != 3) texels[i] /= scale;
      charts.push_back(map.chart_transform[static_cast<size_t>(layer)]);
      charts.push_back(glm::vec4(scale, 0.0f, 0.0f, 0.0f));
    }
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D_ARRAY, texture_);
    glTexStorage3D(GL_TEXTURE_2D_ARRAY, 1, GL_RGBA16F, map.texels_u, map.texels_v, map.layers);
    glTexSubImage3D(GL_TEXTURE_2D_ARRAY, 0, 0, 0, 0, map.texels_u, map.texels_v, map.layers, GL_RGBA, GL_FLOAT, map.rgba.data());
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_REPEAT);  // latitude-longitude charts wrap in u
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glGenBuffers(1, &charts_);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, charts_);
    glBufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(charts.size() * sizeof(glm::vec4)), charts.data(),
                 GL_STATIC_DRAW);
    glFinish();
    stats.upload_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
    stats.texture_bytes = static_cast<size_t>(map.texels_u) * map.texels_v * map.layers * 8;  // RGBA16F
  }
  void bind_extra() const override {
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D_ARRAY, texture_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kChartBinding, charts_);
  }

 private:
  // From the run's bake cache when it holds this bake, else baked and stored there.
  BakedLightmap bake_or_load(const SceneGpu& scene, PrepareStats& stats) const {
    if (!scene.bakes) return baker_->bake(scene.scene, scene.light_list);
    const uint64_t key = bake_key(scene.scene, scene.light_list, kTexelsPerSide);
    if (auto bytes = scene.bakes->load(key, "sblm"))
      if (auto map = deserialize_lightmap(*bytes)) {
        stats.bake_cache = "hit";
        return std::move(*map);
      }
    stats.bake_cache = "miss";
    BakedLightmap map = baker_->bake(scene.scene, scene.light_list);
    try {
      scene.bakes->store(key, "sblm", serialize_lightmap(map));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "shadebench: warning: %s (the bake is not cached on disk)\n", e.what());
    }
    return map;
  }

  std::unique_ptr<LightmapBaker> baker_;
  GLuint texture_ = 0, charts_ = 0;
};
}  // namespace

std::unique_ptr<Variant> make_lightmap_variant() { return std::make_unique<LightmapVariant>(); }

}  // namespace shadebench
