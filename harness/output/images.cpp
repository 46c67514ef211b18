#include "harness/output/images.h"

#include <cmath>
#include <stdexcept>

#include <OpenImageIO/imageio.h>

#include "harness/output/atomic_file.h"

namespace shadebench {
namespace {
void write_image(const std::string& path, const OIIO::ImageSpec& spec, OIIO::TypeDesc type, const void* data) {
  write_via_temporary(path, [&](const std::string& tmp) {
    auto out = OIIO::ImageOutput::create(tmp);
    if (!out) throw std::runtime_error(path + ": no image writer for this extension");
    if (!out->open(tmp, spec) || !out->write_image(type, data) || !out->close())
      throw std::runtime_error(path + ": cannot write image: " + out->geterror());
  });
}
}  // namespace

NonFiniteCount count_non_finite(const ImageRgbaF& image) {
  NonFiniteCount c;
  const size_t n = static_cast<size_t>(image.width) * image.height;
  for (size_t i = 0; i < n; ++i) {
    const float* p = &image.pixels[i * 4];
    bool nan = std::isnan(p[0]) || std::isnan(p[1]) || std::isnan(p[2]);
    bool inf = std::isinf(p[0]) || std::isinf(p[1]) || std::isinf(p[2]);
    c.nan_pixels += nan;
    c.inf_pixels += !nan && inf;
  }
  return c;
}

float srgb_encode(float x) {
  if (!(x > 0.0f)) return 0.0f;  // also maps NaN to 0 (already counted by count_non_finite)
  if (x >= 1.0f) return 1.0f;
  return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

void save_png_srgb(const ImageRgbaF& image, const std::string& path) {
  std::vector<unsigned char> bytes(static_cast<size_t>(image.width) * image.height * 3);
  for (size_t i = 0; i < bytes.size() / 3; ++i)
    for (int c = 0; c < 3; ++c)
      bytes[i * 3 + c] = static_cast<unsigned char>(std::lround(srgb_encode(image.pixels[i * 4 + c]) * 255.0f));
  OIIO::ImageSpec spec(image.width, image.height, 3, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  write_image(path, spec, OIIO::TypeDesc::UINT8, bytes.data());
}

void save_exr(const ImageRgbaF& image, const std::string& path) {
  OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::FLOAT);
  spec.attribute("oiio:ColorSpace", "Linear");
  spec.attribute("compression", "zip");
  write_image(path, spec, OIIO::TypeDesc::FLOAT, image.pixels.data());
}

void save_ids_exr(const ImageIds& ids, const std::string& path) {
  std::vector<float> f(ids.ids.begin(), ids.ids.end());  // exact for ids below 2^24
  OIIO::ImageSpec spec(ids.width, ids.height, 1, OIIO::TypeDesc::FLOAT);
  spec.channelnames = {"object_id"};
  spec.attribute("compression", "zip");
  write_image(path, spec, OIIO::TypeDesc::FLOAT, f.data());
}

ImageRgbaF load_exr_rgba(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error(path + ": cannot open image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  ImageRgbaF img;
  img.width = spec.width;
  img.height = spec.height;
  std::vector<float> raw(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, raw.data()))
    throw std::runtime_error(path + ": cannot read image: " + in->geterror());
  img.pixels.resize(static_cast<size_t>(img.width) * img.height * 4);
  for (size_t i = 0; i < img.pixels.size() / 4; ++i)
    for (int c = 0; c < 4; ++c) {
      int src = c < spec.nchannels ? c : (c == 3 ? -1 : 0);
      img.pixels[i * 4 + c] = src < 0 ? 1.0f : raw[i * spec.nchannels + src];
    }
  return img;
}

}  // namespace shadebench
