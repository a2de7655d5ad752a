// The timestep advice (sim/timestep_advice.h) predicts the energy RK4 removes from the stiffest
// mode, steps·(ωh)⁶/72; checked here against a MuJoCo run of one harmonic joint written to a
// model file (when the advice is given: tests/unit/sim/timestep_advice_test.cc).
#include <gtest/gtest.h>

#include <cmath>

#include "run/run_kinds.h"
#include "sim/timestep_advice.h"
#include "stiffness/diagonal_law.h"
#include "test_support.h"

namespace xstiff {
namespace {

// one hinge about z (gravity does no work), I_zz = 0.01 kg·m², no damping or armature
constexpr char kOneJoint[] = R"(<mujoco model="one">
  <option gravity="0 0 0"/>
  <worldbody>
    <body name="link">
      <joint name="j" type="hinge" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="1" diaginertia="0.01 0.01 0.01"/>
      <site name="ee" pos="0.1 0 0"/>
    </body>
  </worldbody>
</mujoco>
)";

TEST(TimestepAdvice, PredictedRk4EnergyLossMatchesAMujocoRun) {
  const std::filesystem::path dir = test::TempDir("timestep_advice");
  test::WriteText(dir / "one.xml", kOneJoint);
  const double omega = 237;  // rad/s: the iiwa's stiffest diag(50) mode (issue 13)
  Scenario s;
  s.model = (dir / "one.xml").string();
  s.duration = 3;
  s.timestep = 0.001;
  s.gravity = false;
  s.initial.q = {0};
  s.initial.qd = {1};
  s.stiffness.law = "diagonal";
  s.stiffness.params = DiagonalParams{{omega * omega * 0.01}};
  s.divergence.energy_growth = 0;
  const RunResult r = RunScenario(s);
  ASSERT_FALSE(r.diverged()) << r.reason;
  const Eigen::VectorXd e = r.recording.Column("E:total");
  const double measured = 1 - e[e.size() - 1] / e[0];
  const double predicted = Rk4EnergyLoss(omega, s.timestep, s.duration / s.timestep);
  // |R(iωh)|^(2N) is exact for a linear oscillator under RK4; what is left is MuJoCo's
  // arithmetic and the energy's own round-off (1e-3 of the loss leaves room for both)
  EXPECT_NEAR(measured, predicted, 1e-3 * predicted) << "measured " << measured << ", predicted " << predicted;
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("omega = 237 rad/s"), std::string::npos) << r.warnings[0];
}

}  // namespace
}  // namespace xstiff
