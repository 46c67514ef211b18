#include "harness/gl/render_target.h"

#include <algorithm>
#include <stdexcept>

#include "harness/core/input_error.h"

namespace shadebench {

namespace {
GLenum internal_format(ColorFormat f) {
  switch (f) {
    case ColorFormat::Rgba8: return GL_RGBA8;
    case ColorFormat::Rgba16f: return GL_RGBA16F;
    case ColorFormat::Rgba32f: return GL_RGBA32F;
  }
  return GL_RGBA8;
}
}  // namespace

RenderTarget::RenderTarget(int width, int height, ColorFormat format, bool with_object_ids)
    : width_(width), height_(height), format_(format), with_ids_(with_object_ids) {
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glGenRenderbuffers(1, &color_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorage(GL_RENDERBUFFER, internal_format(format), width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  if (with_ids_) {
    glGenRenderbuffers(1, &ids_);
    glBindRenderbuffer(GL_RENDERBUFFER, ids_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_R32I, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER, ids_);
  }
  // 32-bit depth, as glmark2's off-screen target (its --debug log: DepthFormat GL_DEPTH_COMPONENT32).
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  GLenum err = glGetError();
  if (status != GL_FRAMEBUFFER_COMPLETE || err != GL_NO_ERROR)
    throw std::runtime_error("cannot create a " + std::to_string(width) + "x" + std::to_string(height) + " " + to_string(format) +
                             " framebuffer (status 0x" + std::to_string(status) + ", GL error " + std::to_string(err) + ")");
}

RenderTarget::~RenderTarget() {
  glDeleteFramebuffers(1, &fbo_);
  glDeleteRenderbuffers(1, &color_);
  if (ids_) glDeleteRenderbuffers(1, &ids_);
  glDeleteRenderbuffers(1, &depth_);
}

void RenderTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glViewport(0, 0, width_, height_);
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(with_ids_ ? 2 : 1, buffers);
}

void RenderTarget::clear(const float rgba[4]) const {
  // One glClear for colour and depth: drivers (llvmpipe among them) fold a whole-target clear into
  // the frame's tile initialisation.
  glClearColor(rgba[0], rgba[1], rgba[2], rgba[3]);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (with_ids_) {
    const GLint zero[4] = {0, 0, 0, 0};
    glClearBufferiv(GL_COLOR, 1, zero);
  }
}

ImageRgbaF RenderTarget::read_color() const {
  ImageRgbaF img;
  img.width = width_;
  img.height = height_;
  std::vector<float> raw(static_cast<size_t>(width_) * height_ * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, raw.data());
  // GL's origin is the bottom-left: flip once here so that row 0 is the top row (docs/design.md, Conventions).
  img.pixels.resize(raw.size());
  const size_t row = static_cast<size_t>(width_) * 4;
  for (int y = 0; y < height_; ++y)
    std::copy_n(raw.begin() + static_cast<long>((height_ - 1 - y) * row), row, img.pixels.begin() + static_cast<long>(y * row));
  return img;
}

ImageIds RenderTarget::read_ids() const {
  ImageIds img;
  img.width = width_;
  img.height = height_;
  img.ids.assign(static_cast<size_t>(width_) * height_, 0);
  if (!with_ids_) return img;
  std::vector<int32_t> raw(img.ids.size());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RED_INTEGER, GL_INT, raw.data());
  for (int y = 0; y < height_; ++y)
    std::copy_n(raw.begin() + static_cast<long>((height_ - 1 - y) * width_), width_, img.ids.begin() + static_cast<long>(y * width_));
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  return img;
}

}  // namespace shadebench
