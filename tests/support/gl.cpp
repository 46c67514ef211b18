#include "tests/test_support.h"

#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "harness/gl/gpu_scene.h"
#include "variants/variant.h"

namespace shadebench::test {
namespace fs = std::filesystem;

GlContext& egl() {
  static std::unique_ptr<GlContext> context = create_context(Backend::Egl);
  context->make_current();
  return *context;
}

Scene quad_scene(glm::vec3 light_position, float shininess) {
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
  s.lights = quad_lights(light_position);
  return s;
}

std::vector<Light> quad_lights(glm::vec3 light_position) {
  Light l;
  l.type = Light::Type::Point;
  l.position = light_position;
  l.attenuation = glm::vec3(1.0f, 0.5f, 0.25f);
  l.ambient = glm::vec3(0.3f);
  l.diffuse = glm::vec3(0.9f);
  l.specular = glm::vec3(0.6f);
  return {l};
}

ImageRgbaF render_variant(const std::string& name, const Scene& scene, const std::vector<Light>& lights, int size) {
  egl();
  const VariantInfo* info = find_variant(name);
  if (!info) throw std::runtime_error("no variant " + name);
  GpuGeometry geometry(scene, DrawPath::Arrays);
  GpuLights gpu_lights(lights);
  SceneGpu gpu{scene, lights, geometry, gpu_lights, view_projection(scene.camera, size, size)};
  auto variant = info->make();
  PrepareStats stats;
  variant->prepare(gpu, stats);
  RenderTarget target(size, size, ColorFormat::Rgba32f, true);
  const float black[4] = {0, 0, 0, 1};
  target.bind();
  target.clear(black);
  variant->draw(Pass::Scored, 0);
  glFinish();
  if (glGetError() != GL_NO_ERROR) throw std::runtime_error("GL error rendering " + name);
  return target.read_color();
}

CommandResult run_shadebench(const std::string& args, const std::string& env) {
  static int counter = 0;
  std::string base = temp_dir("cmd" + std::to_string(counter++));
  std::string out = base + "/out.txt", err = base + "/err.txt";
  std::string cmd = env + " " + SHADEBENCH_BINARY + " " + args + " >" + out + " 2>" + err;
  int status = std::system(cmd.c_str());
  CommandResult r;
  r.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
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

const CaseComparison& case_in(const Comparison& c, const std::string& id) {
  for (const auto& k : c.cases)
    if (k.case_id == id) return k;
  throw std::runtime_error("no case " + id);
}

}  // namespace shadebench::test
