#pragma once
// Offscreen framebuffers: the timed target in the requested colour format, and the scored target in
// RGBA32F with an integer object-id attachment, read back as floats and ids (top row first).
#include <cstdint>
#include <string>
#include <vector>

#include <glad/gl.h>

#include "harness/core/gl_choices.h"
#include "harness/core/image.h"

namespace shadebench {

class RenderTarget {
 public:
  RenderTarget(int width, int height, ColorFormat format, bool with_object_ids);
  ~RenderTarget();
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  void bind() const;  // binds, sets the viewport and draw buffers
  // Clears colour to `rgba`, depth to 1 and (when present) ids to 0.
  void clear(const float rgba[4]) const;
  ImageRgbaF read_color() const;
  ImageIds read_ids() const;
  int width() const { return width_; }
  int height() const { return height_; }
  ColorFormat format() const { return format_; }

 private:
  int width_, height_;
  ColorFormat format_;
  bool with_ids_;
  GLuint fbo_ = 0, color_ = 0, ids_ = 0, depth_ = 0;
};

}  // namespace shadebench
