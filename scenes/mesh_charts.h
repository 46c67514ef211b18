#pragma once
// Lightmap charts for a mesh that has none: charts grown from neighbouring triangles whose normals lie
// near the seed's, each flattened by projection onto the seed's plane (so no triangle of a chart flips)
// and refused any triangle whose projection would overlap the chart's (so no chart folds onto itself);
// a triangle that joins no chart is a chart alone. Small charts then merge into neighbours where they
// fit. Each chart is turned to its smallest bounding box.
#include <vector>

#include "scenes/scene.h"

namespace shadebench {

// A triangle joins a chart where its normal is within this cosine of the seed's (about 40 degrees:
// a texel on the chart then spans at most 1.3 times its size on the surface).
constexpr double kChartNormalCosine = 0.75;
// A chart of at most kSmallChartTriangles is merged into a neighbour whose plane takes every one of its
// triangles within this cosine (60 degrees), unflipped and without overlap.
constexpr size_t kSmallChartTriangles = 64;
constexpr double kMergeNormalCosine = 0.5;

// Splits the vertices along chart borders (a vertex on two charts becomes two) and sets the mesh's
// chart_uvs (world units on the chart's plane) and chart_ids, and `charts`' boxes. Positions, normals,
// albedo coordinates and triangle order are kept.
void build_mesh_charts(Mesh& mesh, std::vector<SceneObject::ChartBox>& charts);

}  // namespace shadebench
