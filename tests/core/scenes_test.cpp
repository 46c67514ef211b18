// Scene generators: triangle budgets, exact normals, winding, charts, deterministic light layouts.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "harness/core/input_error.h"
#include "scenes/generators.h"
#include "scenes/obj_loader.h"
#include "scenes/scene_spec.h"
#include "scenes/tessellate.h"
#include "tests/support/scenes.h"

namespace shadebench {
namespace {

TEST(SpheresScene, LandsWithinTenPercentOfEveryTargetFrom100To5Million) {
  for (double t = 100; t <= 5e6 * 1.0001; t *= 1.07) {
    size_t target = static_cast<size_t>(t);
    size_t got = choose_spheres_tessellation(target).total_triangles;
    EXPECT_LE(std::abs(static_cast<double>(got) - t) / t, 0.10) << "target " << target << " got " << got;
  }
  EXPECT_LE(std::abs(static_cast<double>(choose_spheres_tessellation(5000000).total_triangles) - 5e6) / 5e6, 0.10);
}

// The generator's exact count for targets from `lo` to `hi` (times `step`) lands within 10% of each.
void expect_within_ten_percent(const SceneSpec& spec, const Generator& gen, double lo, double hi, double step) {
  for (double t = lo; t <= hi * 1.0001; t *= step) {
    const size_t got = gen.exact_triangles(spec, static_cast<size_t>(t));
    EXPECT_LE(std::abs(static_cast<double>(got) - t) / t, 0.10) << "target " << t << " got " << got;
  }
}

// The field: 16 x 16 spheres and as many tiles (512 objects), within 10% of every target from 1e4 to
// 5e6 (what docs/scenes.md promises), each tile under its sphere.
TEST(FieldScene, LandsWithinTenPercentFrom1e4To5e6WithOneTilePerSphere) {
  const SceneSpec spec = load_scene_spec("field");
  const Generator* gen = find_generator("field");
  expect_within_ten_percent(spec, *gen, 1e4, 5e6, 1.5);
  const Scene s = build_scene(spec, 20000);
  ASSERT_EQ(s.objects.size(), 512u);
  EXPECT_EQ(s.triangle_count(), gen->exact_triangles(spec, 20000));
  const auto* tile = std::get_if<AnalyticRectangle>(&s.objects[0].surface);
  const auto* sphere = std::get_if<AnalyticSphere>(&s.objects[1].surface);
  ASSERT_TRUE(tile && sphere);
  EXPECT_EQ(tile->center.x, sphere->center.x);
  EXPECT_EQ(sphere->center.y, 1.0);
  EXPECT_EQ(sphere->center.x, -22.5);  // 16 cells 3 apart, centred
  // Its lights: over the ground at street height, ranged, colours as given (no 1/N).
  const auto lights = scene_lights(spec, 1024, s);
  ASSERT_EQ(lights.size(), 1024u);
  for (const Light& l : lights) {
    EXPECT_GE(l.position.y, 2.3);
    EXPECT_LE(l.position.y, 3.0);
    EXPECT_GE(l.range, 2.5);
    EXPECT_LE(l.range, 3.5);
    EXPECT_GE(l.diffuse.x, 0.45f * 0.8f - 1e-6f);
  }
  EXPECT_EQ(scene_lights(spec, 16, s)[7].position, lights[7].position);  // light i stays put
}

// The room: 6 inward faces, 2 boxes of 5 faces (outward) and 2 spheres, one object each; every planar
// face's triangles face the way its exact rectangle does; within 10% of targets from 1e3 to 1e6.
TEST(RoomScene, FacesPointTheirWayAndTheCountLandsWithinTenPercent) {
  const SceneSpec spec = load_scene_spec("room");
  const Generator* gen = find_generator("room");
  expect_within_ten_percent(spec, *gen, 1e3, 1e6, 1.6);
  const Scene s = build_scene(spec, 50000);
  ASSERT_EQ(s.objects.size(), 18u);
  EXPECT_EQ(s.triangle_count(), gen->exact_triangles(spec, 50000));
  const glm::dvec3 inside(0.0, 1.5, 0.0);
  for (const SceneObject& o : s.objects) {
    const auto* r = std::get_if<AnalyticRectangle>(&o.surface);
    if (!r) continue;
    const bool room = o.name == "floor" || o.name == "ceiling" || o.name.rfind("wall", 0) == 0;
    // The room's faces look at its middle; a box's faces look away from the box.
    if (room) {
      EXPECT_GT(glm::dot(r->normal, inside - r->center), 0.0) << o.name;
    }
    // The floor is a checker, the walls bricks in level rows (v up), the ceiling and the boxes plain.
    const bool wall = o.name.rfind("wall", 0) == 0;
    EXPECT_EQ(o.material.albedo_path, o.name == "floor" ? "procedural:checker" : wall ? "procedural:bricks" : "") << o.name;
    if (wall) {
      EXPECT_EQ(r->axis_v, glm::dvec3(0, 1, 0)) << o.name;
    }
    // The reference's albedo coordinate at a vertex (its chart coordinate times albedo_scale) is the mesh's.
    for (size_t v = 0; v < o.mesh.uvs.size(); ++v) {
      EXPECT_NEAR(o.mesh.uvs[v].x, o.mesh.chart_uvs[v].x * r->albedo_scale.x, 1e-5) << o.name;
      EXPECT_NEAR(o.mesh.uvs[v].y, o.mesh.chart_uvs[v].y * r->albedo_scale.y, 1e-5) << o.name;
    }
    const Mesh& m = o.mesh;
    for (size_t k = 0; k < m.indices.size(); k += 3) {
      const glm::dvec3 a(m.positions[m.indices[k]]), b(m.positions[m.indices[k + 1]]), c(m.positions[m.indices[k + 2]]);
      ASSERT_GT(glm::dot(glm::cross(b - a, c - a), r->normal), 0.0) << o.name << " triangle " << k / 3;
      // Every vertex lies on the exact rectangle, inside its extent.
      const glm::dvec3 p = o.origin + a - r->center;
      EXPECT_NEAR(glm::dot(p, r->normal), 0.0, 1e-6) << o.name;
      EXPECT_LE(std::abs(glm::dot(p, r->axis_u)), r->half_u + 1e-6) << o.name;
    }
  }
  const auto lights = scene_lights(spec, 64, s);
  for (const Light& l : lights) {
    EXPECT_EQ(l.position.y, 2.5);
    EXPECT_LE(std::max(std::abs(l.position.x), std::abs(l.position.z)), 3.2 + 1e-12);
  }
}

// The procedural albedo textures, texel by texel as drawn by hand: the checker's 2 x 2 squares of 128
// texels (light at texel (0, 0), dark at (128, 0) and (0, 128), light at (128, 128)); the bricks'
// mortar along row 0 and column 0, a brick's red at (10, 10), the second row shifted by half a brick
// (mortar at column 64 of rows 64 to 127, brick at column 0 there).
TEST(ProceduralAlbedo, CheckerAndBricksAsDrawn) {
  const auto checker = load_albedo_texture("procedural:checker");
  ASSERT_EQ(checker->width, 256);
  ASSERT_EQ(checker->height, 256);
  auto texel = [](const AlbedoTexture& t, int i, int j) {
    const unsigned char* p = &t.srgb8[(static_cast<size_t>(j) * t.width + i) * 3];
    return glm::ivec3(p[0], p[1], p[2]);
  };
  EXPECT_EQ(texel(*checker, 0, 0), glm::ivec3(214, 208, 196));
  EXPECT_EQ(texel(*checker, 127, 127), glm::ivec3(214, 208, 196));
  EXPECT_EQ(texel(*checker, 128, 0), glm::ivec3(84, 80, 74));
  EXPECT_EQ(texel(*checker, 0, 128), glm::ivec3(84, 80, 74));
  EXPECT_EQ(texel(*checker, 128, 128), glm::ivec3(214, 208, 196));
  const auto bricks = load_albedo_texture("procedural:bricks");
  const glm::ivec3 mortar(196, 190, 178);
  EXPECT_EQ(texel(*bricks, 100, 0), mortar);
  EXPECT_EQ(texel(*bricks, 0, 30), mortar);
  EXPECT_EQ(texel(*bricks, 128, 30), mortar);
  EXPECT_EQ(texel(*bricks, 64, 100), mortar);  // row 1 shifted by 64 texels
  EXPECT_NE(texel(*bricks, 0, 100), mortar);
  const glm::ivec3 red = texel(*bricks, 10, 10);
  EXPECT_NEAR(red.x, 168, 12);
  EXPECT_NEAR(red.y, 82, 6);
  EXPECT_NEAR(red.z, 60, 6);
  EXPECT_FLOAT_EQ(checker->linear[0], static_cast<float>(std::pow((214 / 255.0 + 0.055) / 1.055, 2.4)));
}

TEST(SpheresScene, BuiltMeshMatchesThePinnedLayoutAndTheCount) {
  SceneSpec spec = load_scene_spec("spheres");
  for (size_t target : {100ul, 1000ul, 40000ul, 160000ul}) {
    Scene s = build_scene(spec, target);
    ASSERT_EQ(s.objects.size(), 10u);  // ground + 3x3 spheres
    EXPECT_EQ(s.triangle_count(), spec.generator == "spheres" ? choose_spheres_tessellation(target).total_triangles : 0);
    EXPECT_LE(std::abs(static_cast<double>(s.triangle_count()) - target) / target, 0.10);
    // Ground: 12 x 12 at y = 0; spheres: unit, centres 3 apart at y = 1.
    glm::vec3 lo = s.objects[0].mesh.positions[0], hi = lo;
    for (auto p : s.objects[0].mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    Bounds g{glm::dvec3(lo), glm::dvec3(hi)};
    EXPECT_FLOAT_EQ(g.lo.x, -6.0f);
    EXPECT_FLOAT_EQ(g.hi.z, 6.0f);
    const auto& c = std::get<AnalyticSphere>(s.objects[1].surface);
    EXPECT_EQ(c.center, glm::dvec3(-3, 1, -3));
    EXPECT_EQ(std::get<AnalyticSphere>(s.objects[9].surface).center, glm::dvec3(3, 1, 3));
    // At large budgets the ground takes about 10%.
    if (target >= 40000) {
      double ground = static_cast<double>(s.objects[0].mesh.triangle_count()) / s.triangle_count();
      EXPECT_NEAR(ground, 0.10, 0.02);
    }
  }
}

TEST(SpheresScene, NormalsAreUnitAndTrianglesFaceOutwards) {
  Scene s = build_scene(load_scene_spec("spheres"), 20000);
  for (const auto& o : s.objects) {
    const Mesh& m = o.mesh;
    for (const auto& n : m.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-6f);
    for (const auto& uv : m.chart_uvs) {
      ASSERT_GE(uv.x, 0.0f);
      ASSERT_LE(uv.x, 1.0f);
      ASSERT_GE(uv.y, 0.0f);
      ASSERT_LE(uv.y, 1.0f);
    }
    for (size_t t = 0; t < m.indices.size(); t += 3) {
      glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
      glm::vec3 face = glm::cross(b - a, c - a);
      glm::vec3 n = m.normals[m.indices[t]] + m.normals[m.indices[t + 1]] + m.normals[m.indices[t + 2]];
      ASSERT_GT(glm::dot(face, n), 0.0f) << o.name << " triangle " << t / 3 << " winds clockwise";
    }
  }
}

TEST(SphereTessellation, VerticesLieOnTheExactSphere) {
  Mesh m = tessellate_sphere(glm::vec3(1, 2, 3), 2.0f, 16);
  EXPECT_EQ(m.triangle_count(), 4u * 16 * 15);
  for (size_t i = 0; i < m.positions.size(); ++i) ASSERT_NEAR(glm::length(m.positions[i] - glm::vec3(1, 2, 3)), 2.0f, 1e-5f);
}

TEST(LightLayout, DeterministicForASeedAndStableAcrossCounts) {
  SceneSpec spec = load_scene_spec("spheres");
  Scene s = build_scene(spec, 1000);
  auto a = layout_lights(spec.light_rig, 64, s), b = layout_lights(spec.light_rig, 64, s);
  auto eight = layout_lights(spec.light_rig, 8, s);
  ASSERT_EQ(a.size(), 64u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].position, b[i].position);
    EXPECT_EQ(a[i].diffuse, b[i].diffuse);
  }
  for (size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(eight[i].position, a[i].position);                    // light i does not move with N
    EXPECT_NEAR(eight[i].diffuse.x, a[i].diffuse.x * 8.0f, 1e-6f);  // colours scale by 1/N
  }
  LightRig other = spec.light_rig;
  other.seed = 2;
  EXPECT_NE(layout_lights(other, 1, s)[0].position, a[0].position);
}

TEST(LightLayout, LightsSitAboveTheGroundOnTheCamerasSide) {
  SceneSpec spec = load_scene_spec("spheres");
  Scene s = build_scene(spec, 1000);
  for (const auto& l : layout_lights(spec.light_rig, 1024, s)) {
    EXPECT_GT(l.position.y, 1.0f);  // above the spheres' centres
    EXPECT_GT(glm::dot(l.position - glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1)), -6.0);
    EXPECT_GT(l.attenuation.x + l.attenuation.y + l.attenuation.z, 0.0f);
  }
}

TEST(MeshScene, BunnyHasUnitSmoothNormalsAndIsFramed) {
  Scene s = build_scene(load_scene_spec("bunny"), 0);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.triangle_count(), 69666u);  // /usr/share/glmark2/models/bunny.obj
  for (const auto& n : s.objects[0].mesh.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f);
  Bounds b = scene_bounds(s);
  EXPECT_LT(glm::length(s.camera.target - b.center()), 1e-4f);
}

TEST(MeshScene, SubdivisionQuadruplesPerLevelAndKeepsUnitNormals) {
  SceneSpec spec = load_scene_spec("bunny");
  const Generator* g = find_generator("mesh");
  EXPECT_EQ(g->exact_triangles(spec, 0), 69666u);
  EXPECT_EQ(g->exact_triangles(spec, 1000000), 69666u * 16);  // log4(1e6 / 69666) = 1.9: level 2
  Scene s = build_scene(spec, 300000);
  EXPECT_EQ(s.triangle_count(), 69666u * 4);
  for (const auto& n : s.objects[0].mesh.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f);
}

TEST(ObjLoader, ReadsQuadsNegativeIndicesAndComputesNormals) {
  std::string dir = test::temp_dir("obj");
  std::ofstream(dir + "/q.obj") << "# a quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf -4 -3 -2 -1\n";
  Mesh m = load_obj(dir + "/q.obj");
  EXPECT_EQ(m.triangle_count(), 2u);
  for (const auto& n : m.normals) EXPECT_NEAR(glm::distance(n, glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
}

TEST(ObjLoader, MalformedFileNamesTheLine) {
  std::string dir = test::temp_dir("objbad");
  std::ofstream(dir + "/bad.obj") << "v 0 0 0\nv 1 0 0\nf 1 2 7\n";
  try {
    load_obj(dir + "/bad.obj");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.obj:3"), std::string::npos) << e.what();
  }
}

TEST(SceneFile, TrianglesAndLightCountAreTheScenesOwnDefaults) {
  const SceneSpec given = parse_scene_spec(R"({"generator": "spheres", "triangles": 5000, "lights": {"count": 3}})", "s.json", ".");
  ASSERT_TRUE(given.triangles && given.lights);
  EXPECT_EQ(*given.triangles, 5000u);
  EXPECT_EQ(*given.lights, 3u);
  const SceneSpec absent = parse_scene_spec(R"({"generator": "spheres"})", "s.json", ".");
  EXPECT_FALSE(absent.triangles || absent.lights);
  EXPECT_FALSE(load_scene_spec("spheres").triangles);  // the built-in scenes leave them to the presets
}

}  // namespace
}  // namespace shadebench
