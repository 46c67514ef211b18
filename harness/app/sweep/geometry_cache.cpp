#include "harness/app/sweep/geometry_cache.h"

#include "scenes/generators.h"

namespace shadebench {

GeometryCache::Entry& GeometryCache::entry(const PlannedCase& c) {
  const auto key = std::make_pair(c.scene, c.requested_triangles);
  auto it = entries_.find(key);
  if (it == entries_.end()) it = entries_.emplace(key, Entry{build_scene(plan_.scenes[c.scene], c.requested_triangles), {}, {}}).first;
  return it->second;
}

const Scene& GeometryCache::scene(const PlannedCase& c) { return entry(c).scene; }

const GpuGeometry& GeometryCache::upload(const PlannedCase& c, DrawPath path) {
  Entry& e = entry(c);
  auto& slot = path == DrawPath::Arrays ? e.arrays : e.elements;
  if (!slot) slot = std::make_unique<GpuGeometry>(e.scene, path, frame_origin(e.scene, plan_.switches.camera_relative));
  return *slot;
}

}  // namespace shadebench
