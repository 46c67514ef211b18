#pragma once
// The C interface between harness/core/image_io.cpp and the OpenImageIO module it loads on first use
// (image_io_oiio.cpp, built as libshadebench_oiio.so beside the executable). Why a module: linking
// OpenImageIO makes every process pay for its dependencies' start-up (docs/machine.md), and most
// processes (tests, compare, later processes of a run) never touch an image file.
#include <cstddef>

extern "C" {

struct ShadebenchImageAttribute {
  const char* name;
  const char* value;
};

struct ShadebenchImageIo {
  int version;  // kShadebenchImageIoVersion
  // Writes width x height x channels values of `is_float` ? float : uint8 to `path` (format by its
  // extension). 0 on success, else the reason in `error`.
  int (*write)(const char* path, int width, int height, int channels, int is_float, const void* data, const char* const* channel_names,
               const ShadebenchImageAttribute* attributes, int attribute_count, char* error, size_t error_size);
  // The first subimage's size and channel count.
  int (*read_spec)(const char* path, int* width, int* height, int* channels, char* error, size_t error_size);
  // Its pixels as float (or uint8) into `data` of `bytes` bytes.
  int (*read_pixels)(const char* path, int is_float, void* data, size_t bytes, char* error, size_t error_size);
};

const ShadebenchImageIo* shadebench_image_io();  // the module's entry point
}

constexpr int kShadebenchImageIoVersion = 1;
