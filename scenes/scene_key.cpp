#include "scenes/scene_key.h"

namespace shadebench {
namespace {
void add_light(ContentHash& h, const Light& l, const SceneKeyParts& parts) {
  h.add(l.type).add(l.position).add(l.attenuation).add(l.range).add(l.ambient).add(l.diffuse);
  if (parts.specular) h.add(l.specular);
}

void add_material(ContentHash& h, const Material& m, const SceneKeyParts& parts) {
  h.add(m.ambient).add(m.diffuse);
  if (parts.specular) h.add(m.specular).add(m.shininess);
  if (parts.albedo) h.add(m.albedo_path);
}

void add_surface(ContentHash& h, const AnalyticSurface& surface, const SceneKeyParts& parts) {
  h.add(surface.index());
  if (const auto* s = std::get_if<AnalyticSphere>(&surface)) h.add(s->center).add(s->radius);
  if (const auto* r = std::get_if<AnalyticRectangle>(&surface)) {
    h.add(r->center).add(r->normal).add(r->axis_u).add(r->axis_v).add(r->half_u).add(r->half_v);
    if (parts.albedo) h.add(r->albedo_scale);
  }
}

void add_mesh(ContentHash& h, const Scene& scene, const SceneObject& o, const SceneKeyParts& parts) {
  const bool mesh_is_surface = std::holds_alternative<NoAnalyticSurface>(o.surface) || parts.meshes;
  if (parts.charts || mesh_is_surface) h.add_array(o.mesh.indices);
  if (parts.charts) {
    h.add_array(o.mesh.chart_uvs).add_array(o.mesh.chart_ids).add(o.chart);
    for (const auto& c : o.mesh_charts) h.add(c.min).add(c.max);
  }
  if (!mesh_is_surface) return;
  h.add_array(o.mesh.positions).add_array(o.mesh.normals);
  if (parts.albedo && scene.albedo_layer(o.material) >= 0) h.add_array(o.mesh.uvs);
}
}  // namespace

void add_scene(ContentHash& h, const Scene& scene, const std::vector<Light>& lights, const SceneKeyParts& parts) {
  h.add(scene.global_ambient).add(scene.min_light_distance).add(scene.cull_back_faces).add(scene.shadows);
  h.add(scene.camera.position);
  if (parts.view) h.add(scene.camera.target).add(scene.camera.up).add(scene.camera.fov_y_degrees);
  if (parts.albedo)
    for (const auto& a : scene.albedo) h.add(a->width).add(a->height).add_array(a->srgb8);
  h.add(lights.size());
  for (const Light& l : lights) add_light(h, l, parts);
  h.add(scene.objects.size());
  for (const SceneObject& o : scene.objects) {
    h.add(o.origin);
    add_material(h, o.material, parts);
    add_surface(h, o.surface, parts);
    add_mesh(h, scene, o, parts);
  }
}

}  // namespace shadebench
