#pragma once
// Whether a scene can reach a trap of docs/design.md, Conventions, so that the GPU compiles a guard
// only where it can matter (--guards auto): each check is conservative (true when unsure).
#include <vector>

#include "scenes/scene.h"

namespace shadebench {

// Some triangle's interpolated normal comes within `min_length` of zero length somewhere on it: the
// distance from the origin to the triangle its three vertex normals span.
bool normals_can_vanish(const Scene& scene, double min_length);
// Some point light comes within `distance` of an object's bounding box.
bool lights_can_reach_surfaces(const Scene& scene, const std::vector<Light>& lights, double distance);

}  // namespace shadebench
