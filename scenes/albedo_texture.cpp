// Albedo textures: loaded once (or made, the procedural ones), sampled by the reference exactly as GL
// samples them.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>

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

// Procedural textures, made at load: 256 x 256 texels, one repeat per world unit on a planar face
// (scenes/tessellate.h gives rectangles albedo coordinates in world units).
constexpr int kProceduralSide = 256;

uint32_t texel_hash(uint32_t a, uint32_t b) {  // a fixed mix: the same bricks on every machine
  uint32_t h = a * 0x9e3779b1u ^ (b + 0x7f4a7c15u) * 0x85ebca6bu;
  h ^= h >> 15, h *= 0x2c1b3c6du, h ^= h >> 12;
  return h;
}

// A checker of 2 x 2 squares (0.5 units a side): light and dark stone.
void checker(std::vector<unsigned char>& rgb) {
  for (int j = 0; j < kProceduralSide; ++j)
    for (int i = 0; i < kProceduralSide; ++i) {
      const bool light = ((i * 2 / kProceduralSide) + (j * 2 / kProceduralSide)) % 2 == 0;
      unsigned char* t = &rgb[(static_cast<size_t>(j) * kProceduralSide + i) * 3];
      t[0] = light ? 214 : 84, t[1] = light ? 208 : 80, t[2] = light ? 196 : 74;
    }
}

// Bricks 0.5 x 0.25 units in running bond (every other row shifted by half a brick), each its own red
// within a few levels, in 1/64-unit mortar; rows run along the texture's u.
void bricks(std::vector<unsigned char>& rgb) {
  constexpr int kRow = kProceduralSide / 4, kBrick = kProceduralSide / 2, kMortar = kProceduralSide / 64;
  for (int j = 0; j < kProceduralSide; ++j)
    for (int i = 0; i < kProceduralSide; ++i) {
      const int row = j / kRow, shifted = (i + (row % 2) * kBrick / 2) % kProceduralSide, col = shifted / kBrick;
      const bool mortar = j % kRow < kMortar || shifted % kBrick < kMortar;
      unsigned char* t = &rgb[(static_cast<size_t>(j) * kProceduralSide + i) * 3];
      if (mortar) {
        t[0] = 196, t[1] = 190, t[2] = 178;
      } else {
        const int v = static_cast<int>(texel_hash(static_cast<uint32_t>(row), static_cast<uint32_t>(col)) % 25) - 12;
        t[0] = static_cast<unsigned char>(168 + v), t[1] = static_cast<unsigned char>(82 + v / 2),
        t[2] = static_cast<unsigned char>(60 + v / 2);
      }
    }
}

std::shared_ptr<AlbedoTexture> procedural_texture(const std::string& path) {
  const std::string name = path.substr(std::char_traits<char>::length(kProceduralAlbedoPrefix));
  auto tex = std::make_shared<AlbedoTexture>();
  tex->path = path;
  tex->width = tex->height = kProceduralSide;
  tex->srgb8.assign(static_cast<size_t>(kProceduralSide) * kProceduralSide * 3, 0);
  if (name == "checker")
    checker(tex->srgb8);
  else if (name == "bricks")
    bricks(tex->srgb8);
  else {
    std::string known;
    for (const auto& n : procedural_albedo_names()) known += " " + std::string(kProceduralAlbedoPrefix) + n;
    throw InputError("unknown procedural albedo texture '" + path + "' (known:" + known + ")");
  }
  return tex;
}

void linearise(AlbedoTexture& tex) {
  tex.linear.resize(tex.srgb8.size());
  for (size_t i = 0; i < tex.srgb8.size(); ++i) tex.linear[i] = static_cast<float>(srgb_decode(tex.srgb8[i]));
}
}  // namespace

std::vector<std::string> procedural_albedo_names() { return {"checker", "bricks"}; }

std::shared_ptr<const AlbedoTexture> load_albedo_texture(const std::string& path) {
  if (path.rfind(kProceduralAlbedoPrefix, 0) == 0) {
    auto tex = procedural_texture(path);
    linearise(*tex);
    return tex;
  }
  if (!input_exists(path, "albedo texture")) throw InputError(path + ": no such albedo texture");
  require_regular_file(path, kMaxAlbedoBytes, "albedo texture");
  Image8 img;
  try {
    const ImageSpecification spec = read_image_specification(path);  // the header only: the size is checked before decoding
    if (spec.width > kMaxAlbedoSide || spec.height > kMaxAlbedoSide)
      throw InputError(path + ": the albedo texture is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) + ", more than " +
                       std::to_string(kMaxAlbedoSide) + " a side");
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
  linearise(*tex);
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
