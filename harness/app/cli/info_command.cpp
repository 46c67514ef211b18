#include "harness/app/cli/info_command.h"

#include <iostream>

#include "harness/core/cpu_affinity.h"
#include "harness/core/input_error.h"
#include "harness/gl/context.h"
#include "harness/gl/frame_clock.h"
#include "harness/gl/gl_info.h"

namespace shadebench {

std::string info_usage() { return "usage: shadebench info [--backend egl|osmesa|glfw]\n"; }

int run_info(const std::vector<std::string>& args) {
  Backend backend = Backend::Egl;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--backend") {
      if (i + 1 >= args.size()) throw InputError("--backend: missing value");
      backend = parse_backend(args[++i]);
    } else {
      throw InputError("info: unknown option '" + args[i] + "'");
    }
  }
  auto context = create_context(backend);
  GlInfo info = query_gl_info();
  ClockKind clock = resolve_clock(ClockMode::Auto, info.software_rasteriser);
  std::cout << "backend:                 " << to_string(backend) << " (GL " << context->major_version() << "." << context->minor_version()
            << " core)\n"
            << "vendor:                  " << info.vendor << "\n"
            << "renderer:                " << info.renderer << "\n"
            << "version:                 " << info.version << "\n"
            << "GLSL version:            " << info.glsl_version << "\n"
            << "max texture size:        " << info.max_texture_size << "\n"
            << "max renderbuffer size:   " << info.max_renderbuffer_size << "\n"
            << "max array texture layers:"
            << " " << info.max_array_texture_layers << "\n"
            << "max SSBO block size:     " << info.max_ssbo_block_bytes << " bytes\n"
            << "max UBO block size:      " << info.max_ubo_block_bytes << " bytes\n"
            << "timer query bits:        " << info.timer_query_bits << "\n"
            << "software rasteriser:     " << (info.software_rasteriser ? "yes" : "no") << "\n"
            << "CPUs this process may use: " << format_cpu_list(allowed_cpus()) << " (" << worker_count()
            << (worker_count() == 1 ? " worker thread" : " worker threads") << " for the reference, bakes and metrics)\n"
            << "frame clock (--clock auto): " << to_string(clock)
            << (clock == ClockKind::Wall ? " (wall clock around glFinish: timer queries on a software rasteriser do "
                                           "not cover rasterisation)\n"
                                         : " (GL_TIME_ELAPSED timer queries)\n");
  return 0;
}

}  // namespace shadebench
