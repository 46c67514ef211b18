#include "harness/core/image_io.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>
#include <stdexcept>

#include "harness/core/atomic_file.h"
#include "harness/core/image_io_module.h"

namespace shadebench {
namespace fs = std::filesystem;
namespace {

// The module sits beside the executable (the build folder) or in ../lib/shadebench (an installed prefix).
const ShadebenchImageIo& module() {
  static const ShadebenchImageIo* api = nullptr;
  static std::string failure;
  static std::once_flag once;
  std::call_once(once, [] {
    std::vector<fs::path> candidates;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec)
      for (const fs::path& dir : {exe.parent_path(), exe.parent_path().parent_path() / "lib" / "shadebench"})
        candidates.push_back(dir / "libshadebench_oiio.so");
    for (const auto& c : candidates) {
      void* handle = dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!handle) {
        failure += std::string(failure.empty() ? "" : "; ") + dlerror();
        continue;
      }
      auto entry = reinterpret_cast<const ShadebenchImageIo* (*)()>(dlsym(handle, "shadebench_image_io"));
      if (entry && entry()->version == kShadebenchImageIoVersion) {
        api = entry();
        return;
      }
      failure += "; " + c.string() + ": not this version's image module";
    }
  });
  if (!api) throw std::runtime_error("cannot load the OpenImageIO module libshadebench_oiio.so (" + failure + ")");
  return *api;
}

constexpr size_t kErrorSize = 512;

void write(const std::string& path, int width, int height, int channels, bool is_float, const void* data,
           const std::vector<const char*>& channel_names, const std::vector<ShadebenchImageAttribute>& attributes) {
  const ShadebenchImageIo& io = module();
  write_via_temporary(path, [&](const std::string& tmp) {
    char error[kErrorSize] = "";
    if (io.write(tmp.c_str(), width, height, channels, is_float ? 1 : 0, data, channel_names.empty() ? nullptr : channel_names.data(),
                 attributes.data(), static_cast<int>(attributes.size()), error, sizeof error) != 0)
      throw std::runtime_error(path + ": cannot write image: " + error);
  });
}
}  // namespace

void save_png_srgb(const ImageRgbaF& image, const std::string& path) {
  std::vector<unsigned char> bytes(static_cast<size_t>(image.width) * image.height * 3);
  for (size_t i = 0; i < bytes.size() / 3; ++i)
    for (int c = 0; c < 3; ++c) bytes[i * 3 + c] = static_cast<unsigned char>(std::lround(srgb_encode(image.pixels[i * 4 + c]) * 255.0f));
  write(path, image.width, image.height, 3, false, bytes.data(), {}, {{"oiio:ColorSpace", "sRGB"}});
}

void save_png_rgb8(int width, int height, const std::vector<unsigned char>& rgb, const std::string& description, const std::string& path) {
  write(path, width, height, 3, false, rgb.data(), {}, {{"ImageDescription", description.c_str()}});
}

void save_exr(const ImageRgbaF& image, const std::string& path) {
  write(path, image.width, image.height, 4, true, image.pixels.data(), {}, {{"oiio:ColorSpace", "Linear"}, {"compression", "zip"}});
}

void save_ids_exr(const ImageIds& ids, const std::string& path) {
  std::vector<float> f(ids.ids.begin(), ids.ids.end());  // exact for ids below 2^24
  write(path, ids.width, ids.height, 1, true, f.data(), {"object_id"}, {{"compression", "zip"}});
}

ImageSpecification read_image_specification(const std::string& path) {
  char error[kErrorSize] = "";
  ImageSpecification s;
  if (module().read_spec(path.c_str(), &s.width, &s.height, &s.channels, error, sizeof error) != 0)
    throw std::runtime_error(path + ": cannot read image: " + error);
  if (s.width < 1 || s.height < 1 || s.channels < 1) throw std::runtime_error(path + ": image has no pixels");
  return s;
}

namespace {
template <class T>
std::vector<T> read_all(const std::string& path, const ImageSpecification& s) {
  std::vector<T> raw(static_cast<size_t>(s.width) * s.height * s.channels);
  char error[kErrorSize] = "";
  if (module().read_pixels(path.c_str(), sizeof(T) == 4, raw.data(), raw.size() * sizeof(T), error, sizeof error) != 0)
    throw std::runtime_error(path + ": cannot read image: " + error);
  return raw;
}
}  // namespace

ImageRgbaF load_image_rgba(const std::string& path) {
  const ImageSpecification s = read_image_specification(path);
  const std::vector<float> raw = read_all<float>(path, s);
  ImageRgbaF img;
  img.width = s.width;
  img.height = s.height;
  img.pixels.resize(static_cast<size_t>(s.width) * s.height * 4);
  for (size_t i = 0; i < img.pixels.size() / 4; ++i)
    for (int c = 0; c < 4; ++c) {
      const int src = c < s.channels ? c : (c == 3 ? -1 : 0);
      img.pixels[i * 4 + c] = src < 0 ? 1.0f : raw[i * s.channels + src];
    }
  return img;
}

Image8 load_image_rgb8(const std::string& path) {
  const ImageSpecification s = read_image_specification(path);
  const std::vector<unsigned char> raw = read_all<unsigned char>(path, s);
  Image8 img;
  img.width = s.width;
  img.height = s.height;
  img.rgb.resize(static_cast<size_t>(s.width) * s.height * 3);
  for (size_t i = 0; i < img.rgb.size() / 3; ++i)
    for (int c = 0; c < 3; ++c) img.rgb[i * 3 + c] = raw[i * s.channels + std::min(c, s.channels - 1)];
  return img;
}

}  // namespace shadebench
