// Picture series (render/picture_series.h, Figs. 7, 11, 13): the strip's layout as a pure
// composition of images, and the snapshots of a swinging double pendulum drawn headless: each
// instant shows the links, the instants differ, and the bytes repeat, on any thread.
#include "render/picture_series.h"

#include <gtest/gtest.h>

#include <thread>

#include "render/gl_context.h"

#include "render_fixture.h"

namespace xstiff {
namespace {

// A w x h image of one colour.
Image Flat(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  Image image(w, h);
  for (size_t i = 0; i < image.rgb.size(); i += 3) {
    image.rgb[i] = r;
    image.rgb[i + 1] = g;
    image.rgb[i + 2] = b;
  }
  return image;
}

TEST(PictureSeries, InstantsAreEvenlySpacedWithBothEnds) {
  EXPECT_EQ(SeriesTimes(0, 1, 5), (std::vector<double>{0, 0.25, 0.5, 0.75, 1}));
  EXPECT_EQ(SeriesTimes(2, 3, 1), (std::vector<double>{2}));
  EXPECT_EQ(SeriesLabel(0.4), "t = 0.40 s");
  EXPECT_EQ(SeriesLabel(-0.0), "t = 0.00 s");
  EXPECT_TRUE(IsPictureSeriesFigure(7) && IsPictureSeriesFigure(11) && IsPictureSeriesFigure(13));
  EXPECT_FALSE(IsPictureSeriesFigure(8) || IsPictureSeriesFigure(10) || IsPictureSeriesFigure(12));
}

TEST(PictureSeries, TheStripPutsTheShotsSideBySideEachLabelledUnderneath) {
  const std::vector<Image> shots = {Flat(60, 40, 200, 0, 0), Flat(60, 40, 0, 200, 0), Flat(60, 40, 0, 0, 200)};
  const Image strip = ComposeStrip(shots, {"t = 0.00 s", "t = 0.50 s", "t = 1.00 s"});
  const int band = 2 * SeriesLabelPx(40);
  ASSERT_EQ(strip.width, 3 * 60 + 2 * kSeriesGap);
  ASSERT_EQ(strip.height, 40 + band);
  for (int k = 0; k < 3; ++k) {
    const int x0 = k * (60 + kSeriesGap);
    // the shot, copied whole
    EXPECT_EQ(strip.At(x0, 0), shots[k].At(0, 0));
    EXPECT_EQ(strip.At(x0 + 59, 39), shots[k].At(59, 39));
    // its label: dark text in the band under it, nowhere else in the band's margins
    int dark = 0;
    for (int y = 40; y < strip.height; ++y) {
      for (int x = x0; x < x0 + 60; ++x) dark += strip.At(x, y)[0] < 128;
    }
    EXPECT_GT(dark, 20) << "label " << k;
    if (k < 2) {
      EXPECT_EQ(strip.At(x0 + 60, 10), (std::array<std::uint8_t, 3>{255, 255, 255}));  // the gap
    }
  }
}

using PictureSeriesRender = RenderTest;

TEST_F(PictureSeriesRender, EachInstantShowsTheRobotAndTheBytesRepeat) {
  const StateTrajectory swing = Swing(1.0);
  const std::vector<double> times = SeriesTimes(0, 1, kSeriesInstants);
  const Image strip = PictureSeries(model_, swing, PendulumView(), times);
  ASSERT_EQ(strip.width, kSeriesInstants * kSeriesShotWidth + (kSeriesInstants - 1) * kSeriesGap);
  ASSERT_EQ(strip.height, kSeriesShotHeight + 2 * SeriesLabelPx(kSeriesShotHeight));
  std::vector<int> link_pixels;
  for (int k = 0; k < kSeriesInstants; ++k) {
    const mjrRect shot{k * (kSeriesShotWidth + kSeriesGap), strip.height - kSeriesShotHeight, kSeriesShotWidth, kSeriesShotHeight};
    // the links' own colours in the snapshot: the robot is in the picture at that instant
    const int links = CountIn(strip, shot, [](auto c) { return SameHue(c, kLink1Rgb) || SameHue(c, kLink2Rgb); });
    EXPECT_GT(links, 300) << "instant " << k;
    link_pixels.push_back(links);
  }
  // the instants are not one picture six times: the pendulum moved between them
  EXPECT_NE(link_pixels.front(), link_pixels[kSeriesInstants / 2]);
  // same trajectory, same bytes
  EXPECT_TRUE(strip == PictureSeries(model_, swing, PendulumView(), times));
}

// A batch draws the series on its pool's threads, each with its own GL context: the bytes do
// not depend on which thread drew them.
TEST_F(PictureSeriesRender, AnotherThreadDrawsTheSameBytes) {
  const StateTrajectory swing = Swing(0.5);
  const std::vector<double> times = SeriesTimes(0, 0.5, 3);
  const Image here = PictureSeries(model_, swing, PendulumView(), times);
  Image there;
  std::thread worker([&] {
    there = PictureSeries(model_, swing, PendulumView(), times);
    GlContext::ReleaseThread();  // the worker's context goes with it (gl_context.h on lifetimes)
  });
  worker.join();
  EXPECT_TRUE(here == there);
}

}  // namespace
}  // namespace xstiff
