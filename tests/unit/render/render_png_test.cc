// PNG encoding in memory: deterministic, and the level matters. Decoding files, atomic writes,
// the write queue and unwritable folders: tests/e2e/render_png_test.cc.
#include "render/png_io.h"

#include <unistd.h>

#include <filesystem>
#include <regex>

#include "record/atomic_file.h"
#include "render/png_queue.h"
#include "render_fixture.h"

namespace xstiff {
namespace {

using RenderPngTest = RenderTest;

TEST_F(RenderPngTest, EncodingIsDeterministicAndLevelMatters) {
  RenderView view(model_, Swing(0.5), PendulumView());
  const Image image = renderer_->Render(view, 0.4);
  EXPECT_EQ(EncodePng(image, PngOptions::Frames()), EncodePng(image, PngOptions::Frames()));
  EXPECT_LT(EncodePng(image, PngOptions::Figures()).size(),
            EncodePng(image, PngOptions::Frames()).size());
}

}  // namespace
}  // namespace xstiff
