#include "harness/core/reference/mesh_caster.h"

#include <embree3/rtcore.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace shadebench {

struct MeshCaster::Impl {
  RTCDevice device = nullptr;
  RTCScene rtc_scene = nullptr;
  struct Geometry {
    const SceneObject* object;
    int object_index;
    bool cull;
  };
  std::vector<Geometry> geometries;  // by Embree geometry id
  glm::dvec3 frame_origin{0.0};
};

namespace {
// Rejects back-facing hits (counter-clockwise triangles are front faces, as in GL).
void cull_back_faces(const RTCFilterFunctionNArguments* args) {
  const auto* g = static_cast<const MeshCaster::Impl::Geometry*>(args->geometryUserPtr);
  if (!g->cull) return;
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] == 0) continue;
    const Mesh& m = g->object->mesh;  // the frame's shift does not change a face's orientation
    unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    glm::dvec3 a = m.positions[m.indices[3 * prim]], b = m.positions[m.indices[3 * prim + 1]], c = m.positions[m.indices[3 * prim + 2]];
    glm::dvec3 face = glm::cross(b - a, c - a);
    glm::dvec3 d(RTCRayN_dir_x(args->ray, args->N, i), RTCRayN_dir_y(args->ray, args->N, i), RTCRayN_dir_z(args->ray, args->N, i));
    if (glm::dot(face, d) >= 0.0) args->valid[i] = 0;
  }
}
}  // namespace

MeshCaster::MeshCaster(const Scene& scene, const glm::dvec3& frame_origin, bool all_objects) : impl_(new Impl) {
  impl_->frame_origin = frame_origin;
  impl_->device = rtcNewDevice(nullptr);
  if (!impl_->device) {
    delete impl_;
    throw std::runtime_error("Embree: cannot create a device");
  }
  impl_->rtc_scene = rtcNewScene(impl_->device);
  rtcSetSceneBuildQuality(impl_->rtc_scene, RTC_BUILD_QUALITY_HIGH);
  impl_->geometries.reserve(scene.objects.size());
  for (size_t o = 0; o < scene.objects.size(); ++o) {
    const SceneObject& obj = scene.objects[o];
    if (!all_objects && !std::holds_alternative<NoAnalyticSurface>(obj.surface)) continue;
    const Mesh& m = obj.mesh;
    const glm::dvec3 shift = obj.origin - frame_origin;
    RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), m.positions.size()));
    for (size_t i = 0; i < m.positions.size(); ++i) {
      const glm::vec3 p(shift + glm::dvec3(m.positions[i]));
      v[3 * i] = p.x, v[3 * i + 1] = p.y, v[3 * i + 2] = p.z;
    }
    auto* idx = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), m.triangle_count()));
    std::copy(m.indices.begin(), m.indices.end(), idx);
    impl_->geometries.push_back({&obj, static_cast<int>(o), scene.cull_back_faces});
    rtcSetGeometryUserData(geom, &impl_->geometries.back());
    rtcSetGeometryIntersectFilterFunction(geom, cull_back_faces);
    rtcCommitGeometry(geom);
    unsigned id = rtcAttachGeometry(impl_->rtc_scene, geom);
    rtcReleaseGeometry(geom);
    if (id != impl_->geometries.size() - 1) throw std::logic_error("Embree geometry ids out of order");
  }
  rtcCommitScene(impl_->rtc_scene);
}

MeshCaster::~MeshCaster() {
  rtcReleaseScene(impl_->rtc_scene);
  rtcReleaseDevice(impl_->device);
  delete impl_;
}

MeshHit MeshCaster::cast(const glm::dvec3& world_origin, const glm::dvec3& d, double t_max) const {
  const glm::dvec3 o = world_origin - impl_->frame_origin;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray.org_x = static_cast<float>(o.x), rh.ray.org_y = static_cast<float>(o.y), rh.ray.org_z = static_cast<float>(o.z);
  rh.ray.dir_x = static_cast<float>(d.x), rh.ray.dir_y = static_cast<float>(d.y), rh.ray.dir_z = static_cast<float>(d.z);
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = std::isinf(t_max) ? std::numeric_limits<float>::infinity() : static_cast<float>(t_max);
  rh.ray.mask = 0xffffffffu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  // Embree aborts on a ray with a non-finite origin or direction (its ray.valid() assertion): fail the case instead.
  const bool finite = std::isfinite(rh.ray.org_x) && std::isfinite(rh.ray.org_y) && std::isfinite(rh.ray.org_z) &&
                      std::isfinite(rh.ray.dir_x) && std::isfinite(rh.ray.dir_y) && std::isfinite(rh.ray.dir_z) && !std::isnan(rh.ray.tfar);
  if (!finite || !(rh.ray.tfar >= rh.ray.tnear))
    throw std::runtime_error("reference: a ray with a non-finite origin or direction (a degenerate camera or scene)");
  rtcIntersect1(impl_->rtc_scene, &context, &rh);
  MeshHit hit;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
  const auto& g = impl_->geometries[rh.hit.geomID];
  const Mesh& m = g.object->mesh;
  const unsigned* tri = &m.indices[3 * rh.hit.primID];
  // Embree's barycentrics: p = (1 - u - v) v0 + u v1 + v v2.
  double u = rh.hit.u, v = rh.hit.v, w = 1.0 - u - v;
  const glm::dvec3 shift = g.object->origin - impl_->frame_origin;
  glm::dvec3 p0 = glm::dvec3(m.positions[tri[0]]) + shift, p1 = glm::dvec3(m.positions[tri[1]]) + shift,
             p2 = glm::dvec3(m.positions[tri[2]]) + shift;
  hit.object = g.object_index;
  hit.triangle = static_cast<int>(rh.hit.primID);
  hit.barycentric = glm::dvec3(w, u, v);
  const glm::dvec3 p_frame = w * p0 + u * p1 + v * p2;
  hit.p = p_frame + impl_->frame_origin;
  hit.t = glm::dot(p_frame - o, d);
  const glm::dvec3 n = w * glm::dvec3(m.normals[tri[0]]) + u * glm::dvec3(m.normals[tri[1]]) + v * glm::dvec3(m.normals[tri[2]]);
  if (glm::length(n) >= kMinInterpolatedNormalLength) {
    hit.n = glm::normalize(n);
  } else {  // trap: opposing normals interpolate to nothing; the face normal, towards the viewer
    glm::dvec3 f = glm::normalize(glm::cross(p1 - p0, p2 - p0));
    hit.n = glm::dot(f, d) > 0.0 ? -f : f;
  }
  if (!m.uvs.empty()) hit.uv = w * glm::dvec2(m.uvs[tri[0]]) + u * glm::dvec2(m.uvs[tri[1]]) + v * glm::dvec2(m.uvs[tri[2]]);
  return hit;
}

}  // namespace shadebench
