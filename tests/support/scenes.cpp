#include "tests/support/scenes.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace shadebench::test {
namespace fs = std::filesystem;

Scene quad_scene(float shininess) {
  Scene s;
  s.name = "quad";
  s.generator = "test";
  SceneObject q;
  q.name = "quad";
  q.mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  q.mesh.normals.assign(4, glm::vec3(0, 0, 1));
  q.mesh.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  q.mesh.chart_uvs = q.mesh.uvs;
  q.mesh.indices = {0, 1, 2, 0, 2, 3};
  q.material.ambient = glm::vec3(0.2f);
  q.material.diffuse = glm::vec3(0.6f);
  q.material.specular = glm::vec3(0.5f);
  q.material.shininess = shininess;
  q.surface = AnalyticRectangle{glm::dvec3(0), glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), 1.0, 1.0};
  q.chart = ChartKind::Planar;
  s.objects.push_back(q);
  s.global_ambient = glm::vec3(0.1f);
  s.camera.position = glm::vec3(0, 0, 5);
  s.camera.target = glm::vec3(0);
  s.camera.up = glm::vec3(0, 1, 0);
  s.camera.fov_y_degrees = 45.0f;
  s.camera.near_plane = 1.0f;
  s.camera.far_plane = 10.0f;
  s.cull_back_faces = true;
  return s;
}

std::vector<Light> quad_lights(glm::vec3 position) {
  Light l;
  l.type = Light::Type::Point;
  l.position = position;
  l.attenuation = glm::vec3(1.0f, 0.5f, 0.25f);
  l.ambient = glm::vec3(0.3f);
  l.diffuse = glm::vec3(0.9f);
  l.specular = glm::vec3(0.6f);
  return {l};
}

std::string temp_dir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("shadebench-tests-" + std::to_string(getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace shadebench::test
