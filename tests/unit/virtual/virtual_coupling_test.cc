// The virtual cross-coupling on the Panda (paper §3, Eq. 6-7) on the shipped push and hold
// scenarios, and the ellipse fit. Scenarios written for a test (harmonic motion at √λ, limit
// reports, the scenario keys, hold triggers, noise): tests/e2e/virtual_coupling_test.cc.
#include <gtest/gtest.h>

#include <regex>

#include "common/errors.h"
#include "metrics/ellipse_fit.h"
#include "metrics/single_frequency.h"
#include "output/variant_outputs.h"
#include "scenario/scenario.h"
#include "scenario_runs.h"
#include "test_support.h"

namespace xstiff {
namespace {

using test::Metric;
using test::RunOnly;

TEST(VirtualCoupling, PushGivesAStraighterPathCoupledThanUncoupled) {
  const std::string file = test::SourcePath("scenarios/fig03_04_push.yaml");
  const VariantOutcome coupled = RunOnly(file, "coupled");
  const VariantOutcome uncoupled = RunOnly(file, "uncoupled");
  EXPECT_TRUE(coupled.passed());
  EXPECT_TRUE(uncoupled.passed());
  EXPECT_LT(Metric(coupled, "ee_straightness"), 0.1 * Metric(uncoupled, "ee_straightness"));
  EXPECT_GT(Metric(coupled, "ee_align_mobility"), 0.99);
  EXPECT_GT(Metric(coupled, "ee_align_mobility"), Metric(uncoupled, "ee_align_mobility"));
}

TEST(VirtualCoupling, HoldMovesTheEnergyToTheDistalJointWhenCoupled) {
  const VariantOutcome o = RunOnly(test::SourcePath("scenarios/fig07_08_energy_transfer.yaml"), "coupled");
  EXPECT_TRUE(o.passed());
  EXPECT_LT(Metric(o, "distal_share_before"), 0.2);
  EXPECT_GT(Metric(o, "distal_share_after"), 0.8);
  bool grabbed = false;
  for (const std::string& w : o.run.warnings) grabbed = grabbed || w.find("hold joint2 grabs") != std::string::npos;
  EXPECT_TRUE(grabbed) << "the hold's event is logged";
}

TEST(EllipseFit, RecoversATiltedEllipseAndRejectsALine) {
  const int n = 400;
  Eigen::MatrixXd path(n, 3), line(n, 3);
  const Eigen::Vector3d u = Eigen::Vector3d(1, 1, 0).normalized(), v = Eigen::Vector3d(0, 0, 1);
  for (int k = 0; k < n; ++k) {
    const double phi = 2 * M_PI * k / n;
    path.row(k) = (Eigen::Vector3d(0.3, 0, 0.5) + 0.06 * std::cos(phi) * u + 0.03 * std::sin(phi) * v).transpose();
    line.row(k) = (0.05 * std::sin(phi) * u).transpose();
  }
  const EllipseFit fit = FitPlanarEllipse(path);
  EXPECT_LT(fit.residual, 1e-9);
  EXPECT_NEAR(fit.semi_major, 0.06, 1e-9);
  EXPECT_NEAR(fit.semi_minor, 0.03, 1e-9);
  EXPECT_GT(FitPlanarEllipse(line).residual, 0.2);
}

}  // namespace
}  // namespace xstiff
