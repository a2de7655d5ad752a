// The resolved scenario (scenario.yaml, saved beside every run) loads again and resolves to
// the same text: load → ResolvedScenarioYaml → load → ResolvedScenarioYaml is a fixed point,
// for what the shipped files do not use (written to a file first), and a saved scenario runs
// again through the CLI to the same outputs. Every shipped variant: tests/unit/scenario/.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>

#include "common/errors.h"
#include "output/provenance.h"
#include "output/variant_outputs.h"
#include "scenario/scenario.h"
#include "resolved_scenario.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

using test::ExpectFixedPoint;
using test::LoadResolved;
using test::SavedPath;

// What the shipped files leave out: the matrix law, gravity_aware, q_ref and a joint subset, a
// free camera and the compare layout, pushes at a body, guided lines, event-triggered holds,
// the optimal-control bounds and choices, every render key.
TEST(ResolvedScenario, EveryLawAndSectionTheShippedFilesLeaveOutLoadsBackToTheSameText) {
  const fs::path dir = test::TempDir("roundtrip");
  const std::string pendulum = "model: " + test::SourcePath("models/double_pendulum.xml") + "\n";
  const std::string panda = "model: " + test::SourcePath("models/panda.xml") +
                            "\nintegrator: Euler\ninitial: {q: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}\n";
  const std::vector<std::string> files = {
      pendulum + "description: every free-run key\nduration: 2\ntimestep: 0.002\nintegrator: implicit\n"
                 "gravity: false\ndamping: [0.1, 0.2]\ninitial: {q: {joint2: 0.3}, qd: [0.5, 0]}\n"
                 "record: {rate: 250}\nmetrics: {omega_nominal: 3, skip: 0.5}\ndivergence: {energy_growth: 0}\n"
                 "expect: {fit_min: {min: 0.1}, freq_spread: {max: 2}}\n"
                 "render: {fps: 25, width: 320, height: 240, camera: {lookat: [0, 0, 0.5], distance: 3, azimuth: 45,\n"
                 "         elevation: -20}, shadows: false, phase_panels: false, layout: compare}\n"
                 "stiffness: {law: matrix, K: [[60, 5], [5, 20]]}\n"
                 "variants:\n  a: {}\n  b: {stiffness: {law: diagonal, k: {joint1: 30, joint2: 40}, q_ref: [0.1, 0.2]}}\n"
                 "  c: {stiffness: {law: scaled_inertia, lambda: 20, gravity_aware: true, allow_indefinite: true}}\n"
                 "  d: {stiffness: {law: scaled_inertia, lambda: 20, joints: [joint2], q_ref: {joint2: 0.4}}}\n"
                 "  e: {stiffness: {law: none}}\n",
      pendulum + "initial: {q: [0.2, -0.1]}\nstiffness: {law: scaled_inertia, lambda: 30}\n"
                 "optimal_control: {T: 0.5, N: 20, objective: direction, direction: [1, 0, 1], hessian: lbfgs,\n"
                 "                  guess: rest, multistart: 2, seed: 7, q_min: [-1, -2], q_max: {joint2: 2},\n"
                 "                  link_velocity_max: [5, 6], tol: 1.0e-6, max_iter: 50,\n"
                 "                  linear_solver: mumps, scaling: bounds}\n",
      panda + "duration: 3\nstiffness: {law: diagonal, k: [10, 20, 30], joints: [joint1, joint2, joint4]}\n"
              "robot: {control_rate: 500, filter_cutoff: 50, damping_ratio: 0.8, abort_on_limit: false}\n"
              "virtual: {tau_ext_filter: 20, tau_ext_noise: 0.1, seed: 3, free_from: 1.5}\n"
              "interactions:\n"
              "  - push: {body: link7, direction: [0, 0.6, 0.8], peak: 5, start: 0.1, duration: 0.3, profile: constant}\n"
              "  - guide: {site: ee, path: line, offset: [0.02, 0, -0.01], draw: 0.3, hold: 0.2, start: 0.5, ramp: 0.1}\n"
              "  - guide: {path: ellipse, centre: [0.3, 0, 0.5], semi_axes: [0.02, 0.01], plane: xy, period: 1,\n"
              "            cycles: 1, start: 1.2}\n"
              "  - hold: {joint: joint2, trigger: {event: zero_crossing, after: 1}, duration: 0.2}\n"
              "  - hold: {joint: joint4, trigger: 2.5, duration: 0.2}\n",
      panda + "duration: 2\nvirtual:\nstiffness: {law: scaled_inertia, lambda: 10, mode: configuration}\n",
  };
  size_t runs = 0;
  for (size_t i = 0; i < files.size(); ++i) {
    const fs::path path = dir / ("s" + std::to_string(i) + ".yaml");
    test::WriteText(path, files[i]);
    for (const Scenario& s : LoadScenarioFile(path.string()).variants) {
      ExpectFixedPoint(s);
      ++runs;
    }
  }
  EXPECT_EQ(runs, 8u);
}

// The saved file of a run, run again, writes the same scenario.yaml, CSV and metrics (the
// provenance names its own file, the saved one, so metrics.json is compared without it).
TEST(ResolvedScenario, ASavedScenarioRunsAgainToTheSameOutputs) {
  const fs::path dir = test::TempDir("rerun");
  test::WriteText(dir / "osc.yaml", "model: " + test::SourcePath("models/double_pendulum.xml") +
                                        "\nduration: 1\ngravity: false\ninitial: {qd: [1, 0]}\n"
                                        "variants:\n  c: {stiffness: {law: scaled_inertia, lambda: 9, mode: configuration}}\n"
                                        "  u: {stiffness: {law: diagonal, k: 9}}\n");
  ASSERT_EQ(test::RunCli("run " + (dir / "osc.yaml").string() + " --out " + (dir / "first").string()).exit_code, 0);
  const fs::path saved = dir / "first" / "osc" / "u" / "scenario.yaml";
  const test::CliResult again = test::RunCli("run " + saved.string() + " --out " + (dir / "again").string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  const fs::path rerun = dir / "again" / "osc" / "u";
  EXPECT_EQ(test::ReadText(rerun / "scenario.yaml"), test::ReadText(saved));
  EXPECT_EQ(test::ReadText(rerun / "timeseries.csv"), test::ReadText(dir / "first" / "osc" / "u" / "timeseries.csv"));
  const std::string first = test::ReadText(dir / "first" / "osc" / "u" / "metrics.json");
  const std::string second = test::ReadText(rerun / "metrics.json");
  EXPECT_EQ(second.substr(0, second.find("\"provenance\"")), first.substr(0, first.find("\"provenance\"")));
  std::smatch a, b;
  const std::regex resolved_hash("\"resolved_hash\": \"[0-9a-f]{16}\"");
  ASSERT_TRUE(std::regex_search(first, a, resolved_hash) && std::regex_search(second, b, resolved_hash));
  EXPECT_EQ(a.str(), b.str());
  EXPECT_FALSE(fs::exists(dir / "again" / "osc" / "c"));  // one run: the saved file's
}

}  // namespace
}  // namespace xstiff
