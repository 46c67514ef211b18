#include "harness/core/parallel.h"
#include "harness/core/reference/shading_model.h"

#include "variants/lightmap/lightmap_baker.h"

namespace shadebench {
namespace {
constexpr double kPi = 3.14159265358979323846;

struct SurfacePoint {
  glm::dvec3 p, n;
};

class ChartBaker : public LightmapBaker {
 public:
  explicit ChartBaker(int texels) : texels_(texels) {}

  std::string unsupported_reason(const Scene& scene) const override {
    for (const auto& o : scene.objects) {
      bool ok = (o.chart == ChartKind::LatitudeLongitude && std::holds_alternative<AnalyticSphere>(o.surface)) ||
                (o.chart == ChartKind::Planar && std::holds_alternative<AnalyticRectangle>(o.surface));
      if (!ok) return "object '" + o.name + "' has no lightmap chart (the chart baker needs analytic spheres or planes)";
    }
    return {};
  }

  BakedLightmap bake(const Scene& scene, const std::vector<Light>& lights) const override {
    BakedLightmap out;
    out.texels_u = out.texels_v = texels_;
    out.layers = static_cast<int>(scene.objects.size());
    out.rgba.assign(static_cast<size_t>(out.layers) * texels_ * texels_ * 4, 0.0f);
    const double w = texels_;
    for (const auto& o : scene.objects) {
      // Texel centres sit on the chart's edges (v = 0 and 1 are texel centres, so the poles and the
      // ground's rim are sampled exactly); a latitude-longitude chart wraps in u with GL_REPEAT.
      double su = o.chart == ChartKind::LatitudeLongitude ? 1.0 : (w - 1.0) / w;
      double ou = o.chart == ChartKind::LatitudeLongitude ? 0.0 : 0.5 / w;
      out.chart_transform.push_back(glm::vec4(su, (w - 1.0) / w, ou, 0.5 / w));
    }
    // Per object, the lights that reach its surface: a ranged light gives exactly 0 beyond its range,
    // so leaving it out changes nothing (a field of many ranged lights bakes in its lights' time, not N's).
    std::vector<std::vector<FrameLight<double>>> frames;
    for (const auto& o : scene.objects) {
      glm::dvec3 centre(0.0);
      double radius = 0.0;
      if (const auto* sphere = std::get_if<AnalyticSphere>(&o.surface)) centre = sphere->center, radius = sphere->radius;
      else if (const auto* r = std::get_if<AnalyticRectangle>(&o.surface)) centre = r->center, radius = std::hypot(r->half_u, r->half_v);
      std::vector<Light> reach;
      for (const Light& l : lights)
        if (!(l.type == Light::Type::Point && l.range > 0.0 && glm::length(l.position - centre) - radius >= l.range)) reach.push_back(l);
      frames.push_back(frame_lights<double>(reach, scene.camera.position));
    }
    parallel_rows(out.layers * texels_, [&](int row) {
      bake_row(scene, frames[static_cast<size_t>(row) / static_cast<size_t>(texels_)], static_cast<size_t>(row), out);
    });
    return out;
  }

 private:
  SurfacePoint point_on(const SceneObject& o, int i, int j) const {
    const double w = texels_;
    if (const auto* s = std::get_if<AnalyticSphere>(&o.surface)) {
      double u = (i + 0.5) / w, v = j / (w - 1.0);  // as tessellate_sphere: u longitude, v pole to pole
      double theta = kPi * v, phi = 2.0 * kPi * u;
      glm::dvec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      return {s->center + s->radius * n, n};
    }
    const auto& r = std::get<AnalyticRectangle>(o.surface);
    double u = i / (w - 1.0), v = j / (w - 1.0);
    return {r.center + (2.0 * u - 1.0) * r.half_u * r.axis_u + (2.0 * v - 1.0) * r.half_v * r.axis_v, r.normal};
  }

  void bake_row(const Scene& scene, const std::vector<FrameLight<double>>& lights, size_t row, BakedLightmap& out) const {
    const int layer = static_cast<int>(row / texels_), j = static_cast<int>(row % texels_);
    const SceneObject& o = scene.objects[layer];
    const glm::dvec3 g(scene.global_ambient), eye = scene.camera.position;
    for (int i = 0; i < texels_; ++i) {
      SurfacePoint sp = point_on(o, i, j);
      // The reference's model and trap rules, without specular; the eye only sets the frame.
      const glm::dvec3 p = sp.p - eye;
      const glm::dvec3 c = shade_model<double>(p, sp.n, glm::normalize(-p), o.material, g, lights, scene.min_light_distance,
                                               LightingTerms::Lambert);
      float* texel = &out.rgba[((static_cast<size_t>(layer) * texels_ + j) * texels_ + i) * 4];
      texel[0] = static_cast<float>(c.x);
      texel[1] = static_cast<float>(c.y);
      texel[2] = static_cast<float>(c.z);
      texel[3] = 1.0f;
    }
  }

  int texels_;
};
}  // namespace

std::unique_ptr<LightmapBaker> make_chart_baker(int texels_per_side) { return std::make_unique<ChartBaker>(texels_per_side); }

}  // namespace shadebench
