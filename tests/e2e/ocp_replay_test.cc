// The MuJoCo replay of a throw (lib/ocp/mujoco_replay.h) through the core stiffness plugin:
// the wrapper model, θ in d->act, agreement with RK4 on Eq. (12), and the energy columns (the
// scenario is written to a file first). The energies alone: tests/unit/ocp/throw_energies_test.cc.
#include <gtest/gtest.h>

#include <cmath>

#include "ocp/mujoco_replay.h"
#include "ocp/throw_energies.h"
#include "ocp/trajectory_rollout.h"
#include "ocp_support.h"
#include "scenario/scenario.h"
#include "scenario/scenario_model.h"

namespace xstiff::test {
namespace {

constexpr double kT = 0.4;  // s
constexpr int kN = 20;

std::string ScenarioYaml(const std::string& stiffness) {
  return "model: " + DoublePendulumPath() + "\n"
         "initial: {q: [0.3, -0.2]}\n"
         "stiffness: " + stiffness + "\n"
         "optimal_control: {T: 0.4, N: 20}\n";
}

Scenario LoadOne(const std::string& name, const std::string& yaml) {
  const auto dir = TempDir(name);
  WriteText(dir / "s.yaml", yaml);
  return LoadScenarioFile((dir / "s.yaml").string()).variants.at(0);
}

// a smooth control on the grid and the states RK4 integrates from it: a consistent trajectory
Trajectory SmoothTrajectory(const ElasticJointModel& model, ElasticJointData& data, const Eigen::VectorXd& x0) {
  Trajectory traj;
  traj.time = Eigen::VectorXd::LinSpaced(2 * kN + 1, 0, kT);
  auto u = [](double t) { return Eigen::Vector2d(1.5 * std::sin(9 * t), -2.0 * std::cos(6 * t)).eval(); };
  traj.u.resize(traj.time.size(), 2);
  for (int j = 0; j < traj.time.size(); ++j) traj.u.row(j) = u(traj.time[j]).transpose();
  // the states follow the grid's own piecewise-quadratic control
  traj.x = Rk4Rollout(model, data, x0, [&traj](double t) { return ControlAt(traj, t); }, traj.time, 1e-4);
  return traj;
}

class ReplayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    s_ = LoadOne("replay", ScenarioYaml("{law: scaled_inertia, lambda: 50, mode: fixed}"));
    m_ = PrepareModel(s_);
    DataPtr d = MakeData(m_.get());
    K_ = ScaledInertia(m_.get(), Eigen::Vector2d(0.3, -0.2), 50.0);
    model_ = std::make_unique<ElasticJointModel>(MakeElasticJointModel(m_.get(), K_));
    data_ = std::make_unique<ElasticJointData>(MakeElasticJointData(*model_));
    Eigen::VectorXd x0(6);
    x0 << BalancedTheta(*model_, *data_, Eigen::Vector2d(0.3, -0.2)), 0.3, -0.2, 0, 0;
    traj_ = SmoothTrajectory(*model_, *data_, x0);
  }
  Scenario s_;
  ModelPtr m_;
  Eigen::MatrixXd K_;
  std::unique_ptr<ElasticJointModel> model_;
  std::unique_ptr<ElasticJointData> data_;
  Trajectory traj_;
};

TEST_F(ReplayTest, AThrowsPreparedModelHasOneZeroForceIntegratorPerJoint) {
  const std::shared_ptr<const PreparedModel> prepared = PreparedModelOf(s_);
  const mjModel* m = prepared->get();
  EXPECT_EQ(m->nv, 2);
  EXPECT_EQ(m->nu, 2);
  EXPECT_EQ(m->na, 2);
  for (int i = 0; i < m->nu; ++i) {
    EXPECT_EQ(m->actuator_dyntype[i], mjDYN_INTEGRATOR);
    EXPECT_EQ(m->actuator_gainprm[i * mjNGAIN], 0);
  }
  EXPECT_EQ(m->opt.timestep, m_->opt.timestep);
  EXPECT_EQ(m->opt.integrator, m_->opt.integrator);
  const std::vector<int> adr = MotorActAddresses(m, ScalarJoints(m));
  EXPECT_EQ(adr, (std::vector<int>{0, 1}));
}

TEST_F(ReplayTest, AgreesWithRk4OnEquationTwelve) {
  const ReplayOutcome out = ReplayThrow(s_, *model_, traj_);
  ASSERT_FALSE(out.diverged) << out.reason;
  EXPECT_NEAR(out.stop_time, kT, 1e-12);
  const Eigen::VectorXd x_T = traj_.x.row(traj_.x.rows() - 1).transpose();
  // θ is exact at step ends (ctrl = mean of u over the step)
  EXPECT_LT((out.x_final.head(2) - x_T.head(2)).cwiseAbs().maxCoeff(), 1e-9);
  // q, q̇: 1 ms RK4 with θ linear inside each step vs 0.1 ms RK4 on the quadratic control
  EXPECT_LT((out.x_final.tail(4) - x_T.tail(4)).cwiseAbs().maxCoeff(), 1e-5);
  // the collocation interpolant at the samples is close to the replay too (N = 20 only)
  const Recording& rec = out.recording;
  EXPECT_LT((rec.Column("q:joint1") - rec.Column("ocp:q:joint1")).cwiseAbs().maxCoeff(), 1e-3);
}

TEST_F(ReplayTest, EnergyColumnsAddUpAndFollowEquationSixteen) {
  const ReplayOutcome out = ReplayThrow(s_, *model_, traj_);
  const Recording& rec = out.recording;
  const Eigen::VectorXd kin = rec.Column("E:kin");
  const Eigen::VectorXd links = rec.Column("E:kin:link1") + rec.Column("E:kin:link2");
  EXPECT_LT((kin - links).cwiseAbs().maxCoeff(), 1e-9 * (1 + kin.cwiseAbs().maxCoeff()));
  // Eq. (16)-(17): E_cross,1 = k3 (θ2 − q2)², E_cross,2 = k3 (θ1 − q1)²
  const double k3 = K_(0, 1);
  const Eigen::ArrayXd d1 = rec.Column("theta:joint1") - rec.Column("q:joint1");
  const Eigen::ArrayXd d2 = rec.Column("theta:joint2") - rec.Column("q:joint2");
  EXPECT_LT((rec.Column("E_cross:joint1").array() - k3 * d2.square()).abs().maxCoeff(), 1e-12);
  EXPECT_LT((rec.Column("E_cross:joint2").array() - k3 * d1.square()).abs().maxCoeff(), 1e-12);
  // spring energy ½ δᵀKδ from the plugin
  const Eigen::ArrayXd spring = 0.5 * (K_(0, 0) * d1.square() + 2 * k3 * d1 * d2 + K_(1, 1) * d2.square());
  EXPECT_LT((rec.Column("E:spring").array() - spring).abs().maxCoeff(), 1e-10);
}

}  // namespace
}  // namespace xstiff::test
