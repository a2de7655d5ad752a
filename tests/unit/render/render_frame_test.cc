// One frame of the double pendulum: content, where the end-effector is drawn, the phase
// panels, the compare layout and determinism.
#include "render/frame_renderer.h"

#include <cstdio>
#include <set>

#include "render/camera.h"
#include "render/png_io.h"
#include "render_fixture.h"

namespace xstiff {
namespace {

using RenderFrameTest = RenderTest;

// Colour found at the projected `ee` site of `view` drawn into `viewport`.
std::array<std::uint8_t, 3> PixelAtSite(const Image& image, const RenderView& view,
                                        const mjrRect& viewport, PixelPoint* where = nullptr) {
  const mjrRect scene = FrameRenderer::Layout(view, viewport).scene;
  const int ee = mj_name2id(view.Model(), mjOBJ_SITE, "ee");
  const PixelPoint p = ProjectToPixel(view.Scene(), scene, image.height, view.Data()->site_xpos + 3 * ee);
  if (where) *where = p;
  EXPECT_TRUE(p.visible);
  if (!p.visible) return {0, 0, 0};
  return image.At(static_cast<int>(p.x), static_cast<int>(p.y));
}

bool LinkOrSite(const std::array<std::uint8_t, 3>& c) {
  return SameHue(c, kSiteRgb) || SameHue(c, kLink1Rgb) || SameHue(c, kLink2Rgb);
}

TEST_F(RenderFrameTest, FrameIsNotUniform) {
  RenderView view(model_, StillAt(0.5, -0.7), PendulumView());
  const Image image = renderer_->Render(view, 0);
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  std::set<int> colours;
  for (size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
    colours.insert(image.rgb[i] << 16 | image.rgb[i + 1] << 8 | image.rgb[i + 2]);
  }
  EXPECT_GT(colours.size(), 50u);
}

TEST_F(RenderFrameTest, FrameWiderThanModelOffscreenBufferIsComplete) {
  // the model keeps MuJoCo's default 640x480 offscreen size; in the compare layout the right
  // pendulum is drawn by GL (panels are painted on the CPU) around x = 720, which a buffer
  // cropped at 640 would lose
  ASSERT_LT(model_->vis.global.offwidth, kWidth);
  ViewOptions options = PendulumView();
  options.phase_panels = false;
  RenderView left(model_, StillAt(0.5, -0.7), options);
  RenderView right(model_, StillAt(0.5, -0.7), options);
  const Image image = renderer_->RenderCompare(left, right, 0);
  const mjrRect beyond{640, 0, kWidth - 640, kHeight};
  EXPECT_GT(CountIn(image, beyond, [](auto c) { return LinkOrSite(c); }), 200);
}

TEST_F(RenderFrameTest, ProjectedEndEffectorHasLinkOrSiteColour) {
  for (const auto& q : {std::array<double, 2>{0.5, -0.7}, {-1.0, 0.4}, {1.2, 0.8}}) {
    RenderView view(model_, StillAt(q[0], q[1]), PendulumView());
    const Image image = renderer_->Render(view, 0);
    PixelPoint p;
    const auto c = PixelAtSite(image, view, renderer_->Full(), &p);
    EXPECT_TRUE(LinkOrSite(c)) << "q=(" << q[0] << "," << q[1] << ") pixel (" << p.x << "," << p.y
                               << ") rgb " << int(c[0]) << " " << int(c[1]) << " " << int(c[2]);
    // the check can fail: 0.25 m beside the site, in the pendulum's plane, is background
    const int ee = mj_name2id(model_, mjOBJ_SITE, "ee");
    double beside[3];
    mju_copy3(beside, view.Data()->site_xpos + 3 * ee);
    beside[0] += beside[0] > 0 ? -0.25 : 0.25;
    beside[2] += 0.15;
    const PixelPoint b = ProjectToPixel(view.Scene(), FrameRenderer::Layout(view, renderer_->Full()).scene,
                                        image.height, beside);
    ASSERT_TRUE(b.visible);
    EXPECT_FALSE(LinkOrSite(image.At(static_cast<int>(b.x), static_cast<int>(b.y))));
  }
}

// A push of 10 N along +x at the site `ee`, drawn at 2 cm per N: a 0.2 m arrow whose head
// ends at the site (not halfway, not beyond), with its scale in the caption.
TEST_F(RenderFrameTest, ForceArrowEndsAtThePointItActsOn) {
  ViewOptions options = PendulumView();
  options.phase_panels = false;
  options.trace_site.clear();
  options.force = {10, 0, 0};  // one sample
  options.force_site = "ee";
  options.force_scale = 0.02;
  RenderView view(model_, StillAt(0.0, 0.0), options);
  const Image image = renderer_->Render(view, 0);
  const mjrRect scene = FrameRenderer::Layout(view, renderer_->Full()).scene;
  const double* p = view.Data()->site_xpos + 3 * mj_name2id(model_, mjOBJ_SITE, "ee");
  auto colour_at = [&](double along) {  // along the arrow, 0 at the tail, 1 at the site
    const double at[3] = {p[0] - 0.2 * (1 - along), p[1], p[2]};
    const PixelPoint px = ProjectToPixel(view.Scene(), scene, image.height, at);
    EXPECT_TRUE(px.visible);
    return image.At(static_cast<int>(px.x), static_cast<int>(px.y));
  };
  // (the last 10 % run inside the lower link's capsule)
  for (double along : {0.1, 0.5, 0.8}) {
    EXPECT_TRUE(SameHue(colour_at(along), options.force_rgba)) << "no arrow at " << along << " of its length";
  }
  EXPECT_FALSE(SameHue(colour_at(1.25), options.force_rgba)) << "the arrow runs past the point it acts on";
  const std::vector<std::string>& caption = renderer_->Overlay().captions.at(0).lines;
  EXPECT_EQ(caption.back(), "force 10.0 N, arrow 2 cm per N");
}

TEST_F(RenderFrameTest, ForceScaleDefaultsToA125StepThatFitsTheModel) {
  ViewOptions options = PendulumView();
  options.force = {0, 0, 0, 40, 0, 0};  // the peak decides
  options.force_site = "ee";
  RenderView view(model_, StillAt(0.0, 0.0, 2), options);
  const double raw = 0.3 * model_->stat.extent / 40;
  EXPECT_LE(view.ForceScale(), raw);
  EXPECT_GT(view.ForceScale(), raw / 2.5);  // the next 1-2-5 step below is at most 2.5x smaller
  const double mantissa = view.ForceScale() / std::pow(10.0, std::floor(std::log10(view.ForceScale())));
  EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9) << mantissa;
  options.force = {0, 0, 0, 0, 0, 0};
  EXPECT_EQ(RenderView(model_, StillAt(0.0, 0.0, 2), options).ForceScale(), 0) << "no force, no arrow";
}

TEST_F(RenderFrameTest, PhasePanelsContainTheirCurveColours) {
  RenderView view(model_, Swing(1.0), PendulumView());
  const Image image = renderer_->Render(view, 0.8);
  const ViewLayout layout = FrameRenderer::Layout(view, renderer_->Full());
  ASSERT_EQ(layout.panels.size(), 2u);
  for (int j = 0; j < 2; ++j) {
    const int own = CountIn(image, layout.panels[j], [&](auto c) { return SameColour(c, kPalette[j]); });
    const int other = CountIn(image, layout.panels[j], [&](auto c) { return SameColour(c, kPalette[1 - j]); });
    EXPECT_GT(own, 200) << "joint " << j;
    EXPECT_EQ(other, 0) << "joint " << j << " panel shows the other joint's colour";
    const int marker = CountIn(image, layout.panels[j], [&](auto c) { return SameColour(c, kMarkerRgb); });
    EXPECT_GT(marker, 10) << "joint " << j << " current point not marked";
  }
}

TEST_F(RenderFrameTest, OrbitGrowsWithTime) {
  RenderView view(model_, Swing(1.0), PendulumView());
  const mjrRect panel = FrameRenderer::Layout(view, renderer_->Full()).panels[0];
  auto curve = [&](double t) {
    const Image image = renderer_->Render(view, t);
    return CountIn(image, panel, [&](auto c) { return SameColour(c, kPalette[0]); });
  };
  EXPECT_LT(curve(0.1), curve(0.4));
}

TEST_F(RenderFrameTest, CompareLayoutPutsEachVariantInItsHalf) {
  // mirror-image poses, so each end-effector lands where the other view shows background
  ViewOptions options = PendulumView();
  RenderView left(model_, StillAt(1.0, 0.3), options);
  RenderView right(model_, StillAt(-1.0, -0.3), options);
  const Image image = renderer_->RenderCompare(left, right, 0);
  const mjrRect a = renderer_->LeftHalf(), b = renderer_->RightHalf();
  ASSERT_EQ(a.left + a.width, b.left);

  PixelPoint pl, pr;
  EXPECT_TRUE(LinkOrSite(PixelAtSite(image, left, a, &pl)));
  EXPECT_TRUE(LinkOrSite(PixelAtSite(image, right, b, &pr)));
  EXPECT_LT(pl.x, a.left + a.width);
  EXPECT_GE(pr.x, b.left);

  // the left variant's end-effector position seen in the right half is empty, and vice versa
  const int ee = mj_name2id(model_, mjOBJ_SITE, "ee");
  const PixelPoint lr = ProjectToPixel(left.Scene(), FrameRenderer::Layout(left, b).scene,
                                       image.height, left.Data()->site_xpos + 3 * ee);
  const PixelPoint rl = ProjectToPixel(right.Scene(), FrameRenderer::Layout(right, a).scene,
                                       image.height, right.Data()->site_xpos + 3 * ee);
  ASSERT_TRUE(lr.visible && rl.visible);
  EXPECT_FALSE(LinkOrSite(image.At(static_cast<int>(lr.x), static_cast<int>(lr.y))));
  EXPECT_FALSE(LinkOrSite(image.At(static_cast<int>(rl.x), static_cast<int>(rl.y))));
}

TEST_F(RenderFrameTest, OddWidthFrameIsNotSheared) {
  // 333 * 3 bytes per row is not a multiple of 4: with GL's default row padding of 4 the
  // read-back would shear (mjr_makeContext sets GL_PACK_ALIGNMENT 1; this guards that)
  RenderSettings settings;
  settings.width = 333;
  settings.height = 201;
  FrameRenderer odd(model_, settings);
  RenderView left(model_, StillAt(0, 0), PendulumView());
  RenderView right(model_, StillAt(0, 0), PendulumView());
  const Image image = odd.RenderCompare(left, right, 0);
  const int x = odd.RightHalf().left;  // the divider is 2 px wide, light grey, full height
  for (int y : {0, image.height / 2, image.height - 1}) {
    const auto c = image.At(x, y);
    EXPECT_TRUE(SameColour(c, std::array<float, 3>{0.85f, 0.85f, 0.85f}.data(), 3))
        << "row " << y << ": " << int(c[0]) << " " << int(c[1]) << " " << int(c[2]);
  }
}

TEST_F(RenderFrameTest, TwoRendersAreByteIdentical) {
  const StateTrajectory traj = Swing(1.0);
  RenderView first(model_, traj, PendulumView());
  const std::vector<std::uint8_t> a = EncodePng(renderer_->Render(first, 0.7), PngOptions::Frames());
  RenderView second(model_, traj, PendulumView());
  const std::vector<std::uint8_t> b = EncodePng(renderer_->Render(second, 0.7), PngOptions::Frames());
  EXPECT_EQ(a, b);
}

TEST_F(RenderFrameTest, PreviousFrameLeavesNoTrace) {
  // one panel leaves part of the panel column undrawn; whatever the buffer held before
  // (two panels, or the compare layout) must not show through
  ViewOptions one_panel = PendulumView();
  one_panel.phase_joints = {"joint1"};
  const StateTrajectory traj = Swing(1.0);
  RenderView view(model_, traj, one_panel);
  RenderView two_panels(model_, traj, PendulumView());
  renderer_->Render(two_panels, 0.5);
  const Image after_single = renderer_->Render(view, 0.7);
  renderer_->RenderCompare(two_panels, two_panels, 0.2);
  const Image after_compare = renderer_->Render(view, 0.7);
  EXPECT_TRUE(after_single == after_compare);
}

TEST_F(RenderFrameTest, UnknownSiteCameraOrJointIsAClearError) {
  ViewOptions options = PendulumView();
  options.trace_site = "hand";
  EXPECT_THROW(RenderView(model_, StillAt(0, 0), options), InputError);
  options = PendulumView();
  options.camera = ModelCamera{"overhead"};
  EXPECT_THROW(RenderView(model_, StillAt(0, 0), options), InputError);
  options = PendulumView();
  options.phase_joints = {"joint3"};
  EXPECT_THROW(RenderView(model_, StillAt(0, 0), options), InputError);
  StateTrajectory wrong = StillAt(0, 0);
  wrong.nq = 3;
  EXPECT_THROW(RenderView(model_, wrong, PendulumView()), InputError);
}

}  // namespace
}  // namespace xstiff
