// Pictures, checked by reading their pixels back with Cairo: the
// background, a face's patch tint, curve colours and corner markers must
// be where the geometry puts them.
#include "client/render.h"

#include <cairo.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "core/detect.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/analytic_fixtures.h"

namespace ridgeline {
namespace {

struct Pixels {
  cairo_surface_t* surface = nullptr;
  explicit Pixels(const std::string& png) : state(&png, &at) {
    surface = cairo_image_surface_create_from_png_stream(
        [](void* closure, unsigned char* data, unsigned int length) {
          auto* state =
              static_cast<std::pair<const std::string*, size_t*>*>(closure);
          if (*state->second + length > state->first->size())
            return CAIRO_STATUS_READ_ERROR;
          std::copy_n(state->first->data() + *state->second, length, data);
          *state->second += length;
          return CAIRO_STATUS_SUCCESS;
        },
        &state);
  }
  size_t at = 0;
  std::pair<const std::string*, size_t*> state;
  ~Pixels() { cairo_surface_destroy(surface); }
  int width() const { return cairo_image_surface_get_width(surface); }
  int height() const { return cairo_image_surface_get_height(surface); }
  uint32_t At(int x, int y) const {
    const unsigned char* row = cairo_image_surface_get_data(surface) +
                               y * cairo_image_surface_get_stride(surface);
    return reinterpret_cast<const uint32_t*>(row)[x] & 0xffffff;
  }
};

TEST(RenderTest, TopViewOfACubeShowsItsTopPatchCurvesAndCorners) {
  const Fixture cube = Cube(4);
  absl::StatusOr<DetectionResult> result = DetectFeatures(cube.mesh, {});
  ASSERT_TRUE(result.ok()) << result.status();
  RenderOptions options;
  options.views = {RenderView::kTop};
  options.panel_pixels = 200;
  absl::StatusOr<std::string> png = RenderPng(cube.mesh, *result, options);
  ASSERT_TRUE(png.ok()) << png.status();
  ASSERT_EQ(png->substr(1, 3), "PNG");
  Pixels image(*png);
  ASSERT_EQ(cairo_surface_status(image.surface), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(image.width(), 200);
  EXPECT_GT(image.height(), 200);        // The legend.
  EXPECT_EQ(image.At(2, 2), 0xffffffu);  // Background.
  // The top face fills the middle: a tint, neither white nor grey.
  const uint32_t middle = image.At(100, 100);
  const int r = middle >> 16, g = (middle >> 8) & 0xff, b = middle & 0xff;
  EXPECT_NE(middle, 0xffffffu);
  EXPECT_GT(std::max({r, g, b}) - std::min({r, g, b}), 8);
  // The square's outline holds the curves' colours: several distinct ones
  // along its top side (4 curves meet the top face, one colour each).
  std::set<uint32_t> outline;
  int drawn_rows = 0;
  for (int y = 0; y < 200; ++y) {
    if (image.At(100, y) != 0xffffffu) {
      outline.insert(image.At(100, y));
      ++drawn_rows;
    }
  }
  // The panel fits the bounding sphere (radius sqrt(3)) in 94% of 200 px:
  // the side of 2 is 2 * 0.47 * 200 / sqrt(3) = 108.5 px.
  EXPECT_NEAR(drawn_rows, 108.5, 5);
  EXPECT_GE(outline.size(), 3u);  // Tint, shade and the curves' colours.
  // Corner markers are junction red: look near the square's corner.
  bool red = false;
  for (int y = 0; y < 200 && !red; ++y) {
    for (int x = 0; x < 200 && !red; ++x) {
      const uint32_t c = image.At(x, y);
      red = (c >> 16) > 180 && ((c >> 8) & 0xff) < 60 && (c & 0xff) < 60;
    }
  }
  EXPECT_TRUE(red);
}

TEST(RenderTest, WritesSvgAndRefusesOtherExtensions) {
  const Fixture cube = Cube(2);
  absl::StatusOr<DetectionResult> result = DetectFeatures(cube.mesh, {});
  ASSERT_TRUE(result.ok());
  const std::string dir = testing::TempDir();
  ASSERT_TRUE(RenderToFile(cube.mesh, *result, {}, dir + "/cube.svg").ok());
  std::ifstream in(dir + "/cube.svg");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_THAT(text.str(), ::testing::HasSubstr("<svg"));
  EXPECT_EQ(RenderToFile(cube.mesh, *result, {}, dir + "/cube.bmp").code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(ParseRenderViews("iso,sideways").status().code(),
            absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(ParseRenderViews("top,iso")->size(), 2u);
}

}  // namespace
}  // namespace ridgeline
