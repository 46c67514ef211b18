#pragma once
// Image files: PNG for eyes (sRGB-encoded, clamped), EXR for numbers (linear floats), object ids as a
// one-channel EXR, written and read through libpng and OpenEXR; any other format (and a 16-bit PNG)
// read through OpenImageIO, loaded on the first such read (image_io_module.h). Every writer goes through
// a temporary file that is renamed into place.
#include <string>
#include <vector>

#include "harness/core/image.h"

namespace shadebench {

// Each throws std::runtime_error naming the file.
void save_png_srgb(const ImageRgbaF& image, const std::string& path);
// 8-bit RGB as given (a picture already encoded for display, e.g. a heatmap), with a description.
void save_png_rgb8(int width, int height, const std::vector<unsigned char>& rgb, const std::string& description, const std::string& path);
void save_exr(const ImageRgbaF& image, const std::string& path);
void save_ids_exr(const ImageIds& ids, const std::string& path);

struct ImageSpecification {
  int width = 0, height = 0, channels = 0;
};
ImageSpecification read_image_specification(const std::string& path);
// The pixels as stored, converted to float (8-bit formats to [0, 1], not decoded); missing channels:
// G, B = R, alpha = 1.
ImageRgbaF load_image_rgba(const std::string& path);

struct Image8 {  // 8-bit RGB as stored
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;
};
Image8 load_image_rgb8(const std::string& path);

}  // namespace shadebench
