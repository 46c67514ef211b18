#include "harness/core/image_io.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <mutex>
#include <optional>
#include <stdexcept>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <png.h>

#include "harness/core/atomic_file.h"
#include "harness/core/image_io_module.h"

namespace shadebench {
namespace fs = std::filesystem;
namespace {

// Reading goes through OpenImageIO (any format), loaded on first use: the module sits beside the
// executable (the build folder) or in ../lib/shadebench (an installed prefix).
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

// libpng reports errors through longjmp: the message is kept here and thrown once back in C++.
struct PngSink {
  std::string bytes;
  char error[kErrorSize] = "";
};
void png_write_bytes(png_structp png, png_bytep data, png_size_t n) {
  static_cast<PngSink*>(png_get_io_ptr(png))->bytes.append(reinterpret_cast<const char*>(data), n);
}
void png_flush_bytes(png_structp) {}
void png_fail(png_structp png, png_const_charp message) {
  PngSink* sink = static_cast<PngSink*>(png_get_error_ptr(png));
  std::snprintf(sink->error, sizeof sink->error, "%s", message);
  png_longjmp(png, 1);
}
void png_warn(png_structp, png_const_charp) {}

// 8-bit RGB, row 0 first: an sRGB chunk where the values are sRGB-encoded, a Description text otherwise.
std::string encode_png(int width, int height, const unsigned char* rgb, bool srgb, const std::string& description) {
  PngSink sink;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, png_fail, png_warn);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw std::bad_alloc();
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(std::string("cannot encode PNG: ") + sink.error);
  }
  png_set_write_fn(png, &sink, png_write_bytes, png_flush_bytes);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (srgb) png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
  png_text text{};
  text.compression = PNG_TEXT_COMPRESSION_NONE;
  text.key = const_cast<char*>("Description");
  text.text = const_cast<char*>(description.c_str());
  if (!description.empty()) png_set_text(png, info, &text, 1);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) png_write_row(png, rgb + static_cast<size_t>(y) * width * 3);
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  return std::move(sink.bytes);
}

// OpenEXR writes through a stream: into memory, so that the file is written (and its failure reported)
// as every other file is.
class MemoryStream : public Imf::OStream {
 public:
  MemoryStream() : Imf::OStream("memory") {}
  void write(const char c[], int n) override {
    if (position_ + static_cast<uint64_t>(n) > bytes.size()) bytes.resize(position_ + static_cast<uint64_t>(n));
    std::memcpy(bytes.data() + position_, c, static_cast<size_t>(n));
    position_ += static_cast<uint64_t>(n);
  }
  uint64_t tellp() override { return position_; }
  void seekp(uint64_t position) override { position_ = position; }
  std::string bytes;

 private:
  uint64_t position_ = 0;
};

// 32-bit float channels, interleaved in `data`, ZIP-compressed as OpenImageIO's EXR writer does.
std::string encode_exr(int width, int height, const float* data, const std::vector<const char*>& channels) {
  Imf::Header header(width, height);
  header.compression() = Imf::ZIP_COMPRESSION;
  Imf::FrameBuffer frame;
  const size_t pixel = sizeof(float) * channels.size(), row = pixel * static_cast<size_t>(width);
  for (size_t c = 0; c < channels.size(); ++c) {
    header.channels().insert(channels[c], Imf::Channel(Imf::FLOAT));
    frame.insert(channels[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(data + c)), pixel, row));
  }
  MemoryStream stream;
  {
    Imf::OutputFile file(stream, header);
    file.setFrameBuffer(frame);
    file.writePixels(height);
  }
  return std::move(stream.bytes);
}

void write_encoded(const std::string& path, const std::function<std::string()>& encode) {
  std::string bytes;
  try {
    bytes = encode();
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": cannot write image: " + e.what());
  }
  write_file_atomic(path, bytes);
}
}  // namespace

void save_png_srgb(const ImageRgbaF& image, const std::string& path) {
  std::vector<unsigned char> bytes(static_cast<size_t>(image.width) * image.height * 3);
  for (size_t i = 0; i < bytes.size() / 3; ++i)
    for (int c = 0; c < 3; ++c) bytes[i * 3 + c] = static_cast<unsigned char>(std::lround(srgb_encode(image.pixels[i * 4 + c]) * 255.0f));
  write_encoded(path, [&] { return encode_png(image.width, image.height, bytes.data(), true, ""); });
}

void save_png_rgb8(int width, int height, const std::vector<unsigned char>& rgb, const std::string& description, const std::string& path) {
  write_encoded(path, [&] { return encode_png(width, height, rgb.data(), false, description); });
}

void save_exr(const ImageRgbaF& image, const std::string& path) {
  write_encoded(path, [&] { return encode_exr(image.width, image.height, image.pixels.data(), {"R", "G", "B", "A"}); });
}

void save_ids_exr(const ImageIds& ids, const std::string& path) {
  const std::vector<float> f(ids.ids.begin(), ids.ids.end());  // exact for ids below 2^24
  write_encoded(path, [&] { return encode_exr(ids.width, ids.height, f.data(), {"object_id"}); });
}

namespace {
// Any format OpenImageIO reads, through its module.
ImageSpecification read_image_specification_oiio(const std::string& path) {
  char error[kErrorSize] = "";
  ImageSpecification s;
  if (module().read_spec(path.c_str(), &s.width, &s.height, &s.channels, error, sizeof error) != 0)
    throw std::runtime_error(path + ": cannot read image: " + error);
  if (s.width < 1 || s.height < 1 || s.channels < 1) throw std::runtime_error(path + ": image has no pixels");
  return s;
}

template <class T>
std::vector<T> read_all(const std::string& path, const ImageSpecification& s) {
  std::vector<T> raw(static_cast<size_t>(s.width) * s.height * s.channels);
  char error[kErrorSize] = "";
  if (module().read_pixels(path.c_str(), sizeof(T) == 4, raw.data(), raw.size() * sizeof(T), error, sizeof error) != 0)
    throw std::runtime_error(path + ": cannot read image: " + error);
  return raw;
}

ImageRgbaF load_image_rgba_oiio(const std::string& path) {
  const ImageSpecification s = read_image_specification_oiio(path);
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

Image8 load_image_rgb8_oiio(const std::string& path) {
  const ImageSpecification s = read_image_specification_oiio(path);
  const std::vector<unsigned char> raw = read_all<unsigned char>(path, s);
  Image8 img;
  img.width = s.width;
  img.height = s.height;
  img.rgb.resize(static_cast<size_t>(s.width) * s.height * 3);
  for (size_t i = 0; i < img.rgb.size() / 3; ++i)
    for (int c = 0; c < 3; ++c) img.rgb[i * 3 + c] = raw[i * s.channels + std::min(c, s.channels - 1)];
  return img;
}

}  // namespace

namespace {
// The formats a run writes are read here too, through libpng (8-bit files) and OpenEXR; anything else
// (and a 16-bit PNG) through OpenImageIO. Values as stored: no gamma or colour conversion.
enum class Codec { Png, Exr, Other };
Codec codec_of(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".png" ? Codec::Png : ext == ".exr" ? Codec::Exr : Codec::Other;
}

// An 8-bit PNG expanded to RGB or RGBA (palette, low bit depths, gray, tRNS), or nothing for a
// 16-bit one. `header_only`: the size, no pixels.
struct PngPixels {
  int width = 0, height = 0, channels = 0;
  std::vector<unsigned char> bytes;
};
std::optional<PngPixels> read_png(const std::string& path, bool header_only) {
  FILE* file = std::fopen(path.c_str(), "rb");
  if (!file) throw std::runtime_error(path + ": cannot read image: " + std::strerror(errno));
  PngSink sink;  // its error message
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &sink, png_fail, png_warn);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  PngPixels out;
  std::vector<png_bytep> rows;
  bool sixteen = false;
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    std::fclose(file);
    throw std::runtime_error(path + ": cannot read image: " + (info ? sink.error : "out of memory"));
  }
  png_init_io(png, file);
  png_read_info(png, info);
  out.width = static_cast<int>(png_get_image_width(png, info));
  out.height = static_cast<int>(png_get_image_height(png, info));
  sixteen = png_get_bit_depth(png, info) == 16;
  if (!header_only && !sixteen) {
    png_set_expand(png);
    png_set_gray_to_rgb(png);
    png_read_update_info(png, info);
    out.channels = png_get_channels(png, info);
    out.bytes.resize(static_cast<size_t>(out.width) * out.height * out.channels);
    rows.resize(static_cast<size_t>(out.height));
    for (int y = 0; y < out.height; ++y)
      rows[static_cast<size_t>(y)] = out.bytes.data() + static_cast<size_t>(y) * out.width * out.channels;
    png_read_image(png, rows.data());
  }
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(file);
  if (sixteen) return std::nullopt;
  if (header_only) out.channels = 3;
  return out;
}

// An EXR's R, G, B (and A, else 1), or its first channel as gray.
ImageRgbaF read_exr(const std::string& path, bool header_only) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    ImageRgbaF img;
    img.width = window.max.x - window.min.x + 1, img.height = window.max.y - window.min.y + 1;
    if (header_only || img.width < 1 || img.height < 1) return img;
    img.pixels.assign(static_cast<size_t>(img.width) * img.height * 4, 1.0f);
    const Imf::ChannelList& channels = file.header().channels();
    const bool rgb = channels.findChannel("R") && channels.findChannel("G") && channels.findChannel("B");
    if (!rgb && channels.begin() == channels.end()) throw std::runtime_error("no channels");
    const size_t pixel = 4 * sizeof(float), row = pixel * static_cast<size_t>(img.width);
    char* origin = reinterpret_cast<char*>(img.pixels.data()) - window.min.x * static_cast<std::ptrdiff_t>(pixel) -
                   window.min.y * static_cast<std::ptrdiff_t>(row);
    Imf::FrameBuffer frame;
    const char* names[4] = {"R", "G", "B", "A"};
    for (int c = 0; c < 4; ++c)
      if (rgb ? channels.findChannel(names[c]) != nullptr : c == 0)
        frame.insert(rgb ? names[c] : channels.begin().name(), Imf::Slice(Imf::FLOAT, origin + c * sizeof(float), pixel, row));
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    if (!rgb)
      for (size_t i = 0; i < img.pixels.size(); i += 4) img.pixels[i + 1] = img.pixels[i + 2] = img.pixels[i];
    return img;
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": cannot read image: " + e.what());
  }
}
}  // namespace

ImageSpecification read_image_specification(const std::string& path) {
  if (codec_of(path) == Codec::Exr) {
    const ImageRgbaF header = read_exr(path, true);
    if (header.width < 1 || header.height < 1) throw std::runtime_error(path + ": image has no pixels");
    return ImageSpecification{header.width, header.height, 4};
  }
  if (codec_of(path) == Codec::Png)
    if (const auto png = read_png(path, true)) return ImageSpecification{png->width, png->height, png->channels};
  return read_image_specification_oiio(path);
}

ImageRgbaF load_image_rgba(const std::string& path) {
  if (codec_of(path) == Codec::Exr) return read_exr(path, false);
  if (codec_of(path) == Codec::Png)
    if (const auto png = read_png(path, false)) {
      ImageRgbaF img;
      img.width = png->width, img.height = png->height;
      img.pixels.resize(static_cast<size_t>(img.width) * img.height * 4);
      for (size_t i = 0; i < img.pixels.size() / 4; ++i)
        for (int c = 0; c < 4; ++c) img.pixels[i * 4 + c] = c < png->channels ? png->bytes[i * png->channels + c] / 255.0f : 1.0f;
      return img;
    }
  return load_image_rgba_oiio(path);
}

Image8 load_image_rgb8(const std::string& path) {
  if (codec_of(path) == Codec::Png)
    if (auto png = read_png(path, false)) {
      Image8 img;
      img.width = png->width, img.height = png->height;
      img.rgb.resize(static_cast<size_t>(img.width) * img.height * 3);
      for (size_t i = 0; i < img.rgb.size() / 3; ++i)
        for (int c = 0; c < 3; ++c) img.rgb[i * 3 + c] = png->bytes[i * png->channels + c];
      return img;
    }
  return load_image_rgb8_oiio(path);
}

}  // namespace shadebench
