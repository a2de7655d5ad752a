// The scene panels' layout, and a frame sequence refused before rendering. The run's pictures,
// sequences and video written to disk: tests/e2e/render_figures_test.cc; the principal plane:
// tests/unit/metrics/principal_plane_test.cc.
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "render/frame_sequence.h"
#include "render/phase_panels.h"
#include "render/mjv_figure.h"
#include "render/png_io.h"
#include "render_fixture.h"
#include "render/video.h"

namespace xstiff {
namespace {

using RenderFiguresTest = RenderTest;

TEST_F(RenderFiguresTest, SequenceIntoUnwritableFolderFailsBeforeRendering) {
  RenderView view(model_, Swing(0.2), PendulumView());
  SequenceOptions options;
  options.folder = "/proc/xstiff_frames";
  EXPECT_THROW(RenderFrames(*renderer_, view, options), std::runtime_error);
}

}  // namespace
}  // namespace xstiff

namespace xstiff {
namespace {

TEST(RenderLayoutViewTest, ScenePanelsTileTheViewportWithoutOverlapOrGaps) {
  for (const mjrRect viewport : {mjrRect{0, 0, 1280, 720}, mjrRect{640, 0, 640, 720},
                                 mjrRect{0, 0, 333, 201}}) {
    for (int n = 0; n <= 7; ++n) {
      const ViewLayout layout = LayoutView(viewport, n);
      ASSERT_EQ(static_cast<int>(layout.panels.size()), n);
      std::vector<mjrRect> all = layout.panels;
      all.push_back(layout.scene);
      // every pixel of the viewport in exactly one rectangle
      std::vector<int> cover(viewport.width * viewport.height, 0);
      for (const mjrRect& r : all) {
        for (int y = r.bottom; y < r.bottom + r.height; ++y) {
          for (int x = r.left; x < r.left + r.width; ++x) {
            ASSERT_TRUE(x >= viewport.left && x < viewport.left + viewport.width && y >= 0 &&
                        y < viewport.height) << "n=" << n;
            ++cover[(y - viewport.bottom) * viewport.width + (x - viewport.left)];
          }
        }
      }
      EXPECT_EQ(std::count(cover.begin(), cover.end(), 1), static_cast<long>(cover.size()))
          << "viewport " << viewport.width << "x" << viewport.height << ", n=" << n;
    }
  }
}

}  // namespace
}  // namespace xstiff
