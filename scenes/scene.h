#pragma once
// CPU-side scene data: meshes, materials, lights, camera, and the exact analytic surfaces the
// reference renderer needs. Scenes know no GL; variants turn this into GL resources.
#include <cstdint>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

namespace shadebench {

struct Material {
  glm::vec3 ambient{0.2f};   // Ma
  glm::vec3 diffuse{0.8f};   // Md
  glm::vec3 specular{0.0f};  // Ms
  float shininess = 0.0f;    // s in [0, 1e4]; 0 means pow(x, 0) = 1 for x >= 0
  // Optional albedo texture, multiplying Ma and Md (docs/design.md, Scenes): a file, or a texture made
  // at load ("procedural:checker", "procedural:bricks").
  std::string albedo_path;
};

// An albedo texture as stored (8-bit sRGB, RGB, row 0 first). GL and the reference both decode sRGB,
// then filter bilinearly with texel centres at (i + 0.5) / width, repeat wrap, no mipmaps.
struct AlbedoTexture {
  std::string path;
  int width = 0, height = 0;
  std::vector<unsigned char> srgb8;  // width * height * 3
  std::vector<float> linear;         // the same, sRGB-decoded exactly (what GL is given: drivers'
                                     // own sRGB decoding is approximate)
  glm::dvec3 sample_linear(double u, double v) const;
};
// A file, or a procedural texture by name (kProceduralAlbedoPrefix + one of procedural_albedo_names()).
// Throws InputError naming the file.
std::shared_ptr<const AlbedoTexture> load_albedo_texture(const std::string& path);
constexpr const char* kProceduralAlbedoPrefix = "procedural:";
std::vector<std::string> procedural_albedo_names();

struct Light {
  enum class Type { Point, Directional };
  Type type = Type::Point;
  glm::dvec3 position{0.0};                 // point: world position (double: scenes may sit far from the origin);
                                            // directional: direction towards the light
  glm::vec3 attenuation{1.0f, 0.0f, 0.0f};  // k0, k1, k2 (point lights only)
  // Point lights: the range R beyond which the light is dropped, smoothly, as engines bound a light
  // (att times the window (1 - (d/R)^4)^2 within R, 0 beyond; docs/design.md, Light culling); 0: none.
  double range = 0.0;
  glm::vec3 ambient{0.0f};   // La
  glm::vec3 diffuse{1.0f};   // Ld
  glm::vec3 specular{1.0f};  // Ls
};

struct Camera {  // positions in double: the eye is subtracted in double before the GPU sees a position
  glm::dvec3 position{0.0, 0.0, 5.0};
  glm::dvec3 target{0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  float fov_y_degrees = 45.0f;
  double near_plane = 0.1;  // double: a resolved scene file writes back exactly what it read
  double far_plane = 100.0;
};

// Exact surfaces handed to the reference renderer alongside the tessellation.
struct AnalyticSphere {
  glm::dvec3 center;
  double radius;
};
struct AnalyticRectangle {  // a finite plane piece: center + s*axis_u + t*axis_v, |s|,|t| <= half sizes
  glm::dvec3 center, normal, axis_u, axis_v;
  double half_u, half_v;
  // Its albedo coordinate: the chart coordinate ((s / half_u + 1) / 2, likewise t) times this, as the
  // tessellation's (1 for a texture stretched over the face; 2 half sizes for one repeat a world unit).
  glm::dvec2 albedo_scale{1.0, 1.0};
};
struct NoAnalyticSurface {};
using AnalyticSurface = std::variant<NoAnalyticSurface, AnalyticSphere, AnalyticRectangle>;

// Indexed triangle mesh of one object. `chart_uv` is the object's own lightmap chart in [0,1]^2.
struct Mesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;    // unit length
  std::vector<glm::vec2> uvs;        // albedo texture coordinates
  std::vector<glm::vec2> chart_uvs;  // lightmap chart coordinates (empty: no chart)
  std::vector<uint32_t> chart_ids;   // which of the object's charts each vertex lies in (empty: chart 0)
  std::vector<uint32_t> indices;     // 3 per triangle
  size_t triangle_count() const { return indices.size() / 3; }
};

// How a chart coordinate maps back onto the exact surface (used by lightmap bakers).
enum class ChartKind { None, LatitudeLongitude, Planar };

struct SceneObject {
  std::string name;
  glm::dvec3 origin{0.0};  // the mesh's positions are float offsets from this point (world = origin + p)
  Mesh mesh;
  Material material;
  AnalyticSurface surface;
  ChartKind chart = ChartKind::None;
  // For LatitudeLongitude charts: chart u wraps around (periodic), v runs pole to pole.
  // A mesh's own charts (scenes/mesh_charts.h), where `chart` is None: each chart's box in chart
  // coordinates, which are world units on the chart's plane.
  struct ChartBox {
    glm::dvec2 min{0.0}, max{0.0};
  };
  std::vector<ChartBox> mesh_charts;
};

// A scene's geometry, materials and camera. Its lights are a case's own (layout_lights), kept apart so
// that one tessellation serves every light count.
struct Scene {
  std::string name;       // scene name (built-in name or file stem)
  std::string generator;  // one of generator_names() (scenes/generators.cpp)
  std::vector<SceneObject> objects;
  glm::vec3 global_ambient{0.0f};  // G
  // The scene's albedo textures, one per distinct albedo_path, all of one size (GL's texture array).
  std::vector<std::shared_ptr<const AlbedoTexture>> albedo;
  // The layer of a material's albedo texture, -1 without one.
  int albedo_layer(const Material& m) const;
  Camera camera;
  bool cull_back_faces = true;
  // Whether lights cast shadows (the scene file's "shadows"): the reference and the lightmap baker then
  // cast one shadow ray per light and point; the dynamic variants have none (docs/design.md, Shadows).
  bool shadows = false;
  // d_min of docs/design.md, Conventions: attenuation and L use max(d, d_min), a fixed fraction of the
  // scene's bounding radius (set by build_scene), so that a light on a surface stays finite.
  double min_light_distance = 0.0;
  size_t triangle_count() const;
  size_t vertex_count() const;
};

}  // namespace shadebench
