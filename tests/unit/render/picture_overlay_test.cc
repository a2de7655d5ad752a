// The faded overlay of a picture series (render/picture_overlay.h): the scene behind is kept,
// the last instant is drawn as it is, earlier ones fainter in time order, and the bytes repeat.
#include "render/picture_overlay.h"

#include <gtest/gtest.h>

#include "render/picture_series.h"

namespace xstiff {
namespace {

// A grey w x h scene with a red 10 x 10 square at (x, 10).
Image SquareAt(int w, int h, int x) {
  Image image(w, h);
  for (size_t i = 0; i < image.rgb.size(); ++i) image.rgb[i] = 100;
  for (int y = 10; y < 20; ++y) {
    for (int xx = x; xx < x + 10; ++xx) {
      std::uint8_t* p = &image.rgb[3 * (static_cast<size_t>(y) * w + xx)];
      p[0] = 220, p[1] = 20, p[2] = 20;
    }
  }
  return image;
}

TEST(PictureOverlay, LaterInstantsAreMoreOpaqueOverTheSceneBehind) {
  const std::vector<Image> shots = {SquareAt(80, 40, 5), SquareAt(80, 40, 25), SquareAt(80, 40, 45), SquareAt(80, 40, 65)};
  const Image overlay = ComposeOverlay(shots, OverlayLabel(0, 1));
  ASSERT_EQ(overlay.width, 80);
  ASSERT_EQ(overlay.height, 40 + 2 * SeriesLabelPx(40));
  using Rgb3 = std::array<std::uint8_t, 3>;
  EXPECT_EQ(overlay.At(0, 0), (Rgb3{100, 100, 100}));   // the scene, where no instant is
  EXPECT_EQ(overlay.At(70, 15), (Rgb3{220, 20, 20}));   // the last instant, as drawn
  // the earlier instants between the scene and the square's red, redder the later they are
  int previous = 100;
  for (int x : {10, 30, 50, 70}) {
    const Rgb3 p = overlay.At(x, 15);
    EXPECT_GT(p[0], previous) << x;
    EXPECT_LT(p[1], 100) << x;
    previous = p[0];
  }
  EXPECT_EQ(overlay.At(10, 15)[0], (100 * (256 - kOverlayFirstOpacity) + 220 * kOverlayFirstOpacity + 128) / 256);
  // its label in the band under it
  int dark = 0;
  for (int y = 40; y < overlay.height; ++y) {
    for (int x = 0; x < 80; ++x) dark += overlay.At(x, y)[0] < 128;
  }
  EXPECT_GT(dark, 20);
  EXPECT_TRUE(overlay == ComposeOverlay(shots, OverlayLabel(0, 1)));  // deterministic
  EXPECT_EQ(OverlayLabel(-0.0, 1), "t = 0.00 to 1.00 s, earlier fainter");
}

}  // namespace
}  // namespace xstiff
