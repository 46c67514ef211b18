#pragma once
// The C interface between harness/core/image_io.cpp and the OpenImageIO module it loads to read an
// image of a format other than PNG and EXR (image_io_oiio.cpp, built as libshadebench_oiio.so). Why a
// module: OpenImageIO's 260 libraries take 0.3 to 0.4 s to load (docs/machine.md), and what a run reads
// and writes (its PNGs and EXRs) goes through libpng and OpenEXR, which load in milliseconds.
#include <cstddef>

extern "C" {

struct ShadebenchImageIo {
  int version;  // kShadebenchImageIoVersion
  // The first subimage's size and channel count; 0 on success, else the reason in `error`.
  int (*read_spec)(const char* path, int* width, int* height, int* channels, char* error, size_t error_size);
  // Its pixels as float (or uint8) into `data` of `bytes` bytes.
  int (*read_pixels)(const char* path, int is_float, void* data, size_t bytes, char* error, size_t error_size);
};

const ShadebenchImageIo* shadebench_image_io();  // the module's entry point
}

constexpr int kShadebenchImageIoVersion = 2;
