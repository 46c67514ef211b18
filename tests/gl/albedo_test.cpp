// Albedo textures: sRGB-decoded, bilinear, repeat, multiplying Ma and Md in every variant and in the
// reference.
#include <gtest/gtest.h>

#include "harness/core/image_io.h"
#include "harness/core/metrics/image_metrics.h"
#include "harness/core/reference/reference_renderer.h"
#include "scenes/scene_spec.h"
#include "tests/support/gl.h"

namespace shadebench {
namespace {

std::string write_png(const std::string& path, int w, int h, const std::vector<unsigned char>& rgb) {
  save_png_rgb8(w, h, rgb, "test texture", path);
  return path;
}

Scene textured_quad(const std::string& png) {
  Scene s = test::quad_scene(16);
  s.objects[0].material.albedo_path = png;
  s.albedo = {load_albedo_texture(png)};
  return s;
}

// A uniform texture of sRGB 128: decoded a = ((128/255 + 0.055) / 1.055)^2.4 = 0.2158605 (by hand /
// an independent script). At the quad's centre (tests/gl/variants_test.cpp's derivation), with Ma and Md
// scaled by a and the specular not:
//   pixel:    0.02 a + (0.06 a + 0.54 a) / 3 + 0.3 / 3 = 0.22 a + 0.1              = 0.1474893
//   simple:   a * 0.1544812 (the untextured corner colour, no specular)             = 0.0333464
//   vertex:   a * 0.1544812 + (0.1700470 - 0.1544812) (its specular, not textured)  = 0.0489121
//   lightmap: a * 0.22                                                               = 0.0474893
TEST(Albedo, UniformTextureScalesAmbientAndDiffuseOnly) {
  std::string png = write_png(test::temp_dir("albedo") + "/grey.png", 4, 4, std::vector<unsigned char>(48, 128));
  Scene s = textured_quad(png);
  const struct {
    const char* variant;
    double expected, tolerance;
  } cases[] = {{"pixel", 0.14748931002505783, 2e-6},
               {"simple", 0.03334638872522904, 2e-6},
               {"vertex", 0.04891216687429056, 2e-6},
               {"lightmap", 0.04748931002505784, 1.5e-4}};  // RGBA16F storage (variants_test.cpp)
  for (const auto& c : cases) {
    ImageRgbaF img = test::render_variant(c.variant, s, test::quad_lights({0, 0, 2}), 65);
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(img.pixels[(32 * 65 + 32) * 4 + ch], c.expected, c.tolerance) << c.variant;
  }
  ReferenceImage ref = render_reference(s, test::quad_lights({0, 0, 2}), 65, 65, 1);
  EXPECT_NEAR(ref.color.pixels[(32 * 65 + 32) * 4], 0.14748931002505783, 1e-7);
}

TEST(Albedo, GlAndTheReferenceSampleTheSameTexels) {
  // An 8x8 colour checker with a gradient: orientation, wrap and filtering must agree.
  std::vector<unsigned char> rgb;
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      bool odd = (x + y) % 2;
      rgb.insert(rgb.end(), {static_cast<unsigned char>(odd ? 230 : 40 + 20 * x), static_cast<unsigned char>(30 * y),
                             static_cast<unsigned char>(odd ? 60 : 200)});
    }
  std::string png = write_png(test::temp_dir("checker") + "/checker.png", 8, 8, rgb);
  Scene s = textured_quad(png);
  ImageRgbaF gl = test::render_variant("pixel", s, test::quad_lights({0, 0, 2}), 129);
  ReferenceImage ref = render_reference(s, test::quad_lights({0, 0, 2}), 129, 129, 1);
  ImageIds gl_ids = ref.ids;  // same coverage: compare over the reference's interior
  ErrorMetrics e = compare_images(gl, gl_ids, ref.color, ref.ids);
  EXPECT_GT(e.interior_psnr_db, 40.0) << "GL and the reference disagree on the texture";
  // A flipped texture would be far off: the reference against its own mirror image.
  ReferenceImage mirrored = ref;
  for (int y = 0; y < 129; ++y)
    for (int x = 0; x < 129; ++x)
      for (int c = 0; c < 4; ++c) mirrored.color.pixels[(y * 129 + x) * 4 + c] = ref.color.pixels[((128 - y) * 129 + x) * 4 + c];
  EXPECT_LT(compare_images(mirrored.color, ref.ids, ref.color, ref.ids).interior_psnr_db, 30.0);
}

}  // namespace
}  // namespace shadebench
