#include "harness/app/cli/diff_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "harness/app/cli/command_args.h"
#include "harness/app/cli/parse.h"
#include "harness/core/image.h"
#include "harness/core/image_io.h"
#include "harness/core/input_error.h"
#include "harness/core/input_file.h"
#include "harness/core/metrics/image_metrics.h"

namespace shadebench {
namespace {
constexpr uintmax_t kMaxImageFileBytes = uintmax_t{2} << 30;
}  // namespace

std::string diff_usage() {
  return "usage: shadebench diff REFERENCE TEST [--ppd P]\n"
         "  RMSE, PSNR, MAE, max error (linear RGB clamped to [0,1]), SSIM (sRGB luma), LDR FLIP at P pixels\n"
         "  per degree (default 67.02), NaN/Inf counts, and the milliseconds each took.\n";
}

int run_diff(const std::vector<std::string>& args) {
  const DiffArgs p = parse_diff_args(args);
  const std::vector<std::string>& files = p.files;
  const double ppd = p.ppd;
  ImageRgbaF img[2];
  for (int k = 0; k < 2; ++k) {
    if (!input_exists(files[k], "image")) throw InputError(files[k] + ": no such file");
    require_regular_file(files[k], kMaxImageFileBytes, "image");
    try {
      const ImageSpecification spec = read_image_specification(files[k]);  // the header: its size before any pixel
      if (spec.width > static_cast<int>(kMaxSide) || spec.height > static_cast<int>(kMaxSide) ||
          static_cast<size_t>(spec.width) * static_cast<size_t>(spec.height) > kMaxPixels)
        throw InputError(files[k] + ": the image is " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                         ", more than diff compares (" + std::to_string(kMaxSide) + " a side, " + std::to_string(kMaxPixels) + " pixels)");
      img[k] = load_image_rgba(files[k]);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw InputError(e.what());
    }
  }
  if (img[0].width != img[1].width || img[0].height != img[1].height)
    throw InputError("diff: " + files[0] + " is " + std::to_string(img[0].width) + "x" + std::to_string(img[0].height) + " but " +
                     files[1] + " is " + std::to_string(img[1].width) + "x" + std::to_string(img[1].height));
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); };
  NonFiniteCount nf = count_non_finite(img[1]);
  auto t0 = Clock::now();
  BasicError e = basic_error(img[1], img[0]);
  double basic_ms = ms(t0);
  t0 = Clock::now();
  double ssim = ssim_srgb_luma(img[1], img[0]);
  double ssim_ms = ms(t0);
  t0 = Clock::now();
  double flip = flip_ldr(img[0], img[1], ppd);
  double flip_ms = ms(t0);
  std::printf("size:        %dx%d\n", img[0].width, img[0].height);
  std::printf("nan pixels:  %zu\ninf pixels:  %zu\n", nf.nan_pixels, nf.inf_pixels);
  std::printf("rmse:        %.9g\npsnr_db:     %.9g\nmae:         %.9g\n", e.rmse, e.psnr_db, e.mae);
  std::printf("max_abs_err: %.9g at (%d, %d)\n", e.max_abs_err, e.max_x, e.max_y);
  std::printf("ssim:        %.9g\nflip_mean:   %.9g (at %.4g pixels per degree)\n", ssim, flip, ppd);
  std::printf("time_ms:     basic %.2f, ssim %.2f, flip %.2f\n", basic_ms, ssim_ms, flip_ms);
  return 0;
}

}  // namespace shadebench
