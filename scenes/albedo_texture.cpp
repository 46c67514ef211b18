// Albedo textures: loaded once, sampled by the reference exactly as GL samples them.
#include <cmath>
#include <filesystem>

#include "harness/core/image_io.h"
#include "harness/core/input_error.h"
#include "harness/core/input_file.h"
#include "scenes/scene.h"

namespace shadebench {
namespace {
constexpr int kMaxAlbedoSide = 4096;  // 4096^2 texels: 200 MiB decoded and linearised for the reference
constexpr uintmax_t kMaxAlbedoBytes = uintmax_t{256} << 20;

double srgb_decode(unsigned char c) {  // IEC 61966-2-1
  double x = c / 255.0;
  return x <= 0.04045 ? x / 12.92 : std::pow((x + 0.055) / 1.055, 2.4);
}
}  // namespace

std::shared_ptr<const AlbedoTexture> load_albedo_texture(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path + ": no such albedo texture");
  require_regular_file(path, kMaxAlbedoBytes, "albedo texture");
  Image8 img;
  try {
    const ImageSpecification spec = read_image_specification(path);  // the header only: the size is checked before decoding
    if (spec.width > kMaxAlbedoSide || spec.height > kMaxAlbedoSide)
      throw InputError(path + ": the albedo texture is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                       ", more than " + std::to_string(kMaxAlbedoSide) + " a side");
    img = load_image_rgb8(path);
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const InputError*>(&e)) throw;
    throw InputError(std::string(e.what()) + " (the albedo texture)");
  }
  auto tex = std::make_shared<AlbedoTexture>();
  tex->path = path;
  tex->width = img.width;
  tex->height = img.height;
  tex->srgb8 = std::move(img.rgb);
  tex->linear.resize(tex->srgb8.size());
  for (size_t i = 0; i < tex->srgb8.size(); ++i) tex->linear[i] = static_cast<float>(srgb_decode(tex->srgb8[i]));
  return tex;
}

glm::dvec3 AlbedoTexture::sample_linear(double u, double v) const {
  // GL_LINEAR with GL_REPEAT: texel centres at (i + 0.5) / width; sRGB decoded before filtering.
  double x = u * width - 0.5, y = v * height - 0.5;
  double fx = std::floor(x), fy = std::floor(y);
  double ax = x - fx, ay = y - fy;
  auto wrap = [](long i, int n) { return static_cast<int>(((i % n) + n) % n); };
  auto texel = [&](long i, long j) {
    const unsigned char* t = &srgb8[(static_cast<size_t>(wrap(j, height)) * width + wrap(i, width)) * 3];
    return glm::dvec3(srgb_decode(t[0]), srgb_decode(t[1]), srgb_decode(t[2]));
  };
  long i = static_cast<long>(fx), j = static_cast<long>(fy);
  return (1 - ay) * ((1 - ax) * texel(i, j) + ax * texel(i + 1, j)) + ay * ((1 - ax) * texel(i, j + 1) + ax * texel(i + 1, j + 1));
}

}  // namespace shadebench
