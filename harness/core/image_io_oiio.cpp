// The OpenImageIO module behind harness/core/image_io.h (loaded with dlopen on first use).
#include <OpenImageIO/imageio.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "harness/core/image_io_module.h"

namespace {
int fail(char* error, size_t size, const std::string& why) {
  std::snprintf(error, size, "%s", why.c_str());
  return 1;
}

int read_spec(const char* path, int* width, int* height, int* channels, char* error, size_t error_size) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return fail(error, error_size, OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  *width = spec.width;
  *height = spec.height;
  *channels = spec.nchannels;
  return 0;
}

int read_pixels(const char* path, int is_float, void* data, size_t bytes, char* error, size_t error_size) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return fail(error, error_size, OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  const size_t need = static_cast<size_t>(spec.width) * spec.height * spec.nchannels * (is_float ? 4 : 1);
  if (need != bytes) return fail(error, error_size, "the image changed size while it was read");
  const OIIO::TypeDesc type = is_float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8;
  if (!in->read_image(0, 0, 0, spec.nchannels, type, data)) return fail(error, error_size, in->geterror());
  return 0;
}

const ShadebenchImageIo kApi = {kShadebenchImageIoVersion, read_spec, read_pixels};
}  // namespace

extern "C" const ShadebenchImageIo* shadebench_image_io() { return &kApi; }
