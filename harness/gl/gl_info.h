#pragma once
// What the current GL context is, and the limits the harness checks requests against.
#include <string>

namespace shadebench {

struct GlInfo {
  std::string vendor, renderer, version, glsl_version;
  int max_texture_size = 0, max_renderbuffer_size = 0, max_viewport_dims[2] = {0, 0};
  long long max_ssbo_block_bytes = 0, max_ubo_block_bytes = 0;
  int max_array_texture_layers = 0;
  int timer_query_bits = 0;
  bool software_rasteriser = false;  // llvmpipe, softpipe, swrast, lavapipe...
  int max_framebuffer_size() const;  // the largest width/height a render target may have
};

GlInfo query_gl_info();  // from the current context

// The pending GL errors as "0x0505,0x0502" (and clears them); empty when there are none.
std::string gl_errors();

}  // namespace shadebench
