// A render that finds nothing to see says why (render/visibility.h), and a run whose pictures
// failed is not "ok": its metrics.json says status "error" with the failure as its reason.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <regex>

#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

// The double pendulum with its links' geoms given `attributes` (e.g. a hidden group).
std::string Pendulum(const std::string& attributes) {
  std::string xml = test::ReadText(test::SourcePath("models/double_pendulum.xml"));
  for (const char* link : {"<geom name=\"link1\"", "<geom name=\"link2\""}) {
    const size_t at = xml.find(link);
    xml.insert(at + std::string(link).size(), " " + attributes);
  }
  return xml;
}

std::string Scenario(const fs::path& model, const std::string& camera = "") {
  return "model: " + model.string() + R"(
duration: 0.2
gravity: false
initial: {q: [0, 0], qd: [3, -2]}
render: {width: 320, height: 180, fps: 10, shadows: false)" +
         camera + R"(}
variants:
  coupled:
    stiffness: {law: scaled_inertia, lambda: 50}
)";
}

nlohmann::json Metrics(const fs::path& out) {
  return nlohmann::json::parse(test::ReadText(out / "one" / "coupled" / "metrics.json"));
}

struct Rendered {
  test::CliResult cli;
  fs::path out;
};

Rendered RunWithFrames(const std::string& name, const std::string& model_xml, const std::string& camera = "") {
  const fs::path dir = test::TempDir("render_visibility_" + name);
  test::WriteText(dir / "model.xml", model_xml);
  test::WriteText(dir / "one.yaml", Scenario(dir / "model.xml", camera));
  return {test::RunCli("run " + (dir / "one.yaml").string() + " --render --out " + (dir / "out").string()), dir / "out"};
}

void ExpectErrorStatus(const Rendered& r, const std::string& reason) {
  EXPECT_NE(r.cli.exit_code, 0) << r.cli.output;
  ASSERT_TRUE(fs::exists(r.out / "one" / "coupled" / "metrics.json")) << r.cli.output;
  const nlohmann::json j = Metrics(r.out);
  EXPECT_EQ(j.value("status", ""), "error") << j.dump(2);
  EXPECT_FALSE(j.value("passed", true));
  EXPECT_NE(j.value("reason", "").find(reason), std::string::npos) << j.dump(2);
}

TEST(RenderVisibility, GeomsInAHiddenGroupAreNamedNotTheGlContext) {
  const Rendered r = RunWithFrames("hidden", Pendulum("group=\"3\""));
  EXPECT_NE(r.cli.output.find("no geom of the model's bodies is in a visible group: they are in group 3"),
            std::string::npos)
      << r.cli.output;
  EXPECT_EQ(r.cli.output.find("XSTIFF_GL"), std::string::npos) << r.cli.output;
  ExpectErrorStatus(r, "no geom of the model's bodies is in a visible group");
}

TEST(RenderVisibility, TransparentGeomsAreNamed) {
  std::string xml = Pendulum("");
  for (const char* rgba : {"rgba=\"0.85 0.45 0.1 1\"", "rgba=\"0.1 0.45 0.85 1\""}) {
    xml.replace(xml.find(rgba), std::string(rgba).size(), "rgba=\"0.5 0.5 0.5 0\"");
  }
  const Rendered r = RunWithFrames("transparent", xml);
  EXPECT_NE(r.cli.output.find("transparent (rgba alpha 0"), std::string::npos) << r.cli.output;
  EXPECT_EQ(r.cli.output.find("XSTIFF_GL"), std::string::npos) << r.cli.output;
  ExpectErrorStatus(r, "transparent");
}

// The pendulum's world has no floor: a camera looking away from it sees one flat colour, and
// that is the camera's doing, not the GL context's.
TEST(RenderVisibility, ACameraThatSeesNothingIsNamed) {
  const Rendered r = RunWithFrames("away", Pendulum(""),
                                   ",\n         camera: {lookat: [0, -50, 0], distance: 1, azimuth: -90, elevation: 0}");
  EXPECT_NE(r.cli.output.find("the camera sees nothing"), std::string::npos) << r.cli.output;
  EXPECT_EQ(r.cli.output.find("XSTIFF_GL"), std::string::npos) << r.cli.output;
  ExpectErrorStatus(r, "the camera sees nothing");
}

// The real GL failure keeps its own message, and also makes the run "error".
TEST(RenderVisibility, ABrokenGlBackendStillNamesXstiffGlAndTheRunIsAnError) {
  // with frames: a run's own three pictures need no GL (figures/run_pictures.h)
  setenv("XSTIFF_GL", "vulkan", 1);
  const Rendered r = RunWithFrames("gl", Pendulum(""));
  unsetenv("XSTIFF_GL");
  EXPECT_NE(r.cli.output.find("XSTIFF_GL"), std::string::npos) << r.cli.output;
  ExpectErrorStatus(r, "XSTIFF_GL");
}

// The compare layout draws after both runs: a failure there is both runs' failure.
TEST(RenderVisibility, AFailedCompareLayoutMakesBothRunsErrors) {
  const fs::path dir = test::TempDir("render_visibility_compare");
  test::WriteText(dir / "model.xml", Pendulum("group=\"3\""));
  test::WriteText(dir / "one.yaml", "model: " + (dir / "model.xml").string() + R"(
duration: 0.2
gravity: false
initial: {q: [0, 0], qd: [3, -2]}
render: {width: 320, height: 180, fps: 10, shadows: false, layout: compare}
variants:
  coupled:
    stiffness: {law: scaled_inertia, lambda: 50}
  uncoupled:
    stiffness: {law: diagonal, k: 50}
)");
  const test::CliResult r =
      test::RunCli("run " + (dir / "one.yaml").string() + " --render --out " + (dir / "out").string());
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("left view: no geom of the model's bodies is in a visible group"), std::string::npos)
      << r.output;
  for (const char* variant : {"coupled", "uncoupled"}) {
    const nlohmann::json j = nlohmann::json::parse(test::ReadText(dir / "out" / "one" / variant / "metrics.json"));
    EXPECT_EQ(j.value("status", ""), "error") << variant;
    EXPECT_NE(j.value("reason", "").find("compare frames: "), std::string::npos) << j.dump(2);
  }
}

TEST(RenderVisibility, AVisibleModelRendersAndStaysOk) {
  const Rendered r = RunWithFrames("visible", Pendulum(""));
  ASSERT_EQ(r.cli.exit_code, 0) << r.cli.output;
  EXPECT_TRUE(fs::exists(r.out / "one" / "coupled" / "frames" / "frame_00000.png"));
  EXPECT_EQ(Metrics(r.out).value("status", ""), "ok");
}

}  // namespace
}  // namespace xstiff
