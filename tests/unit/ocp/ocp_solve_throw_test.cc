// The double-pendulum throw of paper Fig. 10 solved end to end: Ipopt's status, the solved
// trajectory's defects and bounds, its re-simulation, multistart and the failure channel.
#include "ocp/solve_throw.h"

#include <gtest/gtest.h>

#include "ocp/throw_transcription.h"
#include "ocp/trajectory_rollout.h"
#include "ocp_support.h"

namespace xstiff::test {
namespace {

ThrowProblem Fig10Problem(bool coupled) {
  static ModelPtr model = LoadModel(DoublePendulumPath());
  ThrowProblem p;
  p.model = model.get();
  p.q0 = Eigen::Vector2d::Zero();
  p.K = coupled ? ScaledInertia(model.get(), p.q0, 50.0)
                : Eigen::MatrixXd(50.0 * Eigen::Matrix2d::Identity());
  p.T = 1.0;
  p.theta_dot_max = 2.0;
  p.N = 100;
  p.seed = 1;
  return p;
}

class SolveThrowTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    problem_ = new ThrowProblem(Fig10Problem(true));
    result_ = new ThrowResult(SolveThrow(*problem_));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete problem_;
  }
  static ThrowProblem* problem_;
  static ThrowResult* result_;
};
ThrowProblem* SolveThrowTest::problem_ = nullptr;
ThrowResult* SolveThrowTest::result_ = nullptr;

TEST_F(SolveThrowTest, CoupledDoublePendulumSolves) {
  EXPECT_TRUE(result_->success()) << result_->stats.status_name;
  EXPECT_EQ(result_->stats.status_name, "Solve_Succeeded");
  EXPECT_LT(result_->stats.iterations, 100);
  // the elastic arm beats the rigid-arm bound (both joints at θ̇_max, arm stretched: 2.04 m/s)
  EXPECT_GT(result_->stats.ee_speed, 2.04);
  EXPECT_NEAR(result_->stats.objective, -result_->stats.ee_speed, 1e-12);
}

TEST_F(SolveThrowTest, DefectsAndBoundsHoldOnTheSolvedTrajectory) {
  const ElasticJointModel model = MakeElasticJointModel(problem_->model, problem_->K);
  ThrowTranscription tr(*problem_, model);
  const Eigen::VectorXd z = tr.Pack(result_->trajectory);
  EXPECT_LT(tr.MaxDefect(z.data()), 1e-8);
  EXPECT_LE(result_->trajectory.u.cwiseAbs().maxCoeff(), problem_->theta_dot_max + 1e-7);
  EXPECT_LT((result_->trajectory.x.row(0).transpose() - tr.x_init()).norm(), 1e-12);
}

// The control a replay applies is the piecewise quadratic between the points: it stays within
// |u| ≤ θ̇_max at every instant (control_shape.h), not only at the nodes and midpoints. Without
// the shape rows this optimum's interpolant reached 2.48 rad/s (issue 14). The coupled throw is
// bang-bang with switches, where an unconstrained quadratic overshoots.
TEST_F(SolveThrowTest, TheInterpolatedControlStaysWithinItsBoundEverywhere) {
  double peak = 0;
  for (int k = 0; k <= 100000; ++k) {
    peak = std::max(peak, ControlAt(result_->trajectory, problem_->T * k / 100000.0).cwiseAbs().maxCoeff());
  }
  // Ipopt meets inequalities to its constraint tolerance (1e-8 here, relaxed bounds 1e-8 relative)
  EXPECT_LE(peak, problem_->theta_dot_max * (1 + 1e-7));
  EXPECT_GE(peak, problem_->theta_dot_max * (1 - 1e-6));  // bang-bang: it does reach the bound
}

TEST_F(SolveThrowTest, ReplayEndsNearTheCollocationFinalState) {
  const ElasticJointModel model = MakeElasticJointModel(problem_->model, problem_->K);
  ElasticJointData data = MakeElasticJointData(model);
  const Trajectory& traj = result_->trajectory;
  const Eigen::VectorXd replay = ReplayFinalState(model, data, traj, 1e-4);
  const Eigen::VectorXd final_x = traj.x.row(traj.x.rows() - 1).transpose();
  // measured 1.3e-5 at N = 100 (Hermite–Simpson is fourth order)
  EXPECT_LT((replay - final_x).cwiseAbs().maxCoeff(), 1e-3 * (1 + final_x.cwiseAbs().maxCoeff()));
  const double speed = EeVelocity(model, data, replay.data() + 2, replay.data() + 4).norm();
  EXPECT_NEAR(speed, result_->stats.ee_speed, 1e-3 * result_->stats.ee_speed);
}

TEST_F(SolveThrowTest, MultistartReturnsTheBestAndKeepsEveryStart) {
  ThrowProblem p = *problem_;
  p.multistart = 3;
  p.seed = 4;
  const ThrowResult r = SolveThrow(p);
  ASSERT_EQ(r.starts.size(), 3u);
  ASSERT_GE(r.best_start, 0);
  for (const SolveStats& s : r.starts) {
    if (s.success) {
      EXPECT_LE(r.stats.objective, s.objective);
    }
  }
  EXPECT_EQ(r.starts[r.best_start].objective, r.stats.objective);
}

// Starts as tasks (lib/batch): a start solved alone, in any order, is the start SolveThrow
// solved, to the last bit, and the best of them is picked as SolveThrow picks it.
TEST_F(SolveThrowTest, AStartSolvedAloneIsBitForBitTheSameStartAndPicksTheSameBest) {
  ThrowProblem p = *problem_;
  p.N = 30;
  p.multistart = 3;
  p.seed = 4;
  std::vector<StartSolution> kept(3);
  StartStore store;
  store.save = [&](int s, const StartSolution& solution) { kept[s] = solution; };
  const ThrowResult whole = SolveThrow(p, store);
  std::vector<StartSolution> alone(3);
  for (int s : {2, 0, 1}) alone[s] = SolveThrowStart(p, s);  // another order, fresh transcriptions
  for (int s = 0; s < 3; ++s) {
    ASSERT_EQ(alone[s].z.size(), kept[s].z.size());
    EXPECT_TRUE((alone[s].z.array() == kept[s].z.array()).all()) << "start " << s;
    EXPECT_EQ(alone[s].stats.iterations, kept[s].stats.iterations);
    EXPECT_EQ(alone[s].stats.objective, kept[s].stats.objective);
  }
  const ElasticJointModel model = MakeElasticJointModel(p.model, p.K, p.site);
  const ThrowTranscription transcription(p, model);
  const ThrowResult picked = PickBestStart(transcription, alone);
  EXPECT_EQ(picked.best_start, whole.best_start);
  EXPECT_TRUE((picked.trajectory.u.array() == whole.trajectory.u.array()).all());
  EXPECT_THROW(SolveThrowStart(p, 3), InputError);
}

// Given starts are used as solved, not solved again; the rule is success first, then the
// lower objective, then the lower start index.
TEST_F(SolveThrowTest, GivenStartsAreUsedAndTiesGoToTheLowerIndex) {
  ThrowProblem p = *problem_;
  p.N = 30;
  p.multistart = 3;
  const StartSolution one = SolveThrowStart(p, 1);
  StartStore store;
  int loads = 0;
  store.load = [&](int) -> std::optional<StartSolution> { ++loads; return one; };  // every start: start 1's
  store.save = [](int, const StartSolution&) { ADD_FAILURE() << "a given start was solved again"; };
  const ThrowResult r = SolveThrow(p, store);
  EXPECT_EQ(loads, 3);
  EXPECT_EQ(r.best_start, 0);  // three equal objectives: the first
  StartSolution failed = one, worse = one;
  failed.stats.success = false;
  failed.stats.objective = one.stats.objective - 1;  // lower, but failed
  worse.stats.objective = one.stats.objective + 1;
  const ElasticJointModel model = MakeElasticJointModel(p.model, p.K, p.site);
  const ThrowTranscription transcription(p, model);
  EXPECT_EQ(PickBestStart(transcription, {failed, worse, one}).best_start, 2);
  EXPECT_EQ(PickBestStart(transcription, {failed, failed}).best_start, 0);
}

TEST_F(SolveThrowTest, FailedSolveIsReportedNotDropped) {
  ThrowProblem p = *problem_;
  p.max_iter = 2;
  const ThrowResult r = SolveThrow(p);
  EXPECT_FALSE(r.success());
  EXPECT_EQ(r.stats.status_name, "Maximum_Iterations_Exceeded");
  EXPECT_EQ(r.stats.iterations, 2);
  EXPECT_EQ(r.trajectory.x.rows(), 2 * p.N + 1);
  // the LDLT's failure is not the last word: MUMPS solved the start again (and failed too)
  EXPECT_EQ(r.stats.linear_solver_note,
            "xstiff's LDLT ended Maximum_Iterations_Exceeded after 2 iterations; MUMPS solved the start "
            "again: Maximum_Iterations_Exceeded after 2 iterations");
  EXPECT_TRUE(result_->stats.linear_solver_note.empty());  // a start the LDLT solves carries no note
  p.linear_solver = LinearSolverKind::kMumps;
  EXPECT_TRUE(SolveThrow(p).stats.linear_solver_note.empty());  // MUMPS asked for: no second solve
}

TEST_F(SolveThrowTest, RestGuessStopsAtTheTrivialStationaryPoint) {
  // measured fact: at rest the objective's gradient vanishes; start from motion instead
  ThrowProblem p = *problem_;
  p.objective = ObjectiveKind::kSpeedSquared;
  p.initial_guess = InitialGuessKind::kRest;
  const ThrowResult r = SolveThrow(p);
  EXPECT_TRUE(r.success()) << r.stats.status_name;
  EXPECT_LT(r.stats.ee_speed, 1e-6);
}

TEST_F(SolveThrowTest, LimitedMemoryHessianReachesTheSameOptimum) {
  ThrowProblem p = *problem_;
  p.hessian = HessianKind::kLimitedMemory;
  const ThrowResult r = SolveThrow(p);
  ASSERT_TRUE(r.success()) << r.stats.status_name;
  EXPECT_NEAR(r.stats.ee_speed, result_->stats.ee_speed, 1e-4);
}

// xstiff's LDLᵀ (the default) and MUMPS solve the same KKT systems: the same local optimum,
// to Ipopt's tolerance, on both the coupled and the uncoupled throw
TEST_F(SolveThrowTest, BothLinearSolversReachTheSameOptimum) {
  EXPECT_EQ(problem_->linear_solver, LinearSolverKind::kLdlt);
  for (bool coupled : {true, false}) {
    ThrowProblem ldlt = Fig10Problem(coupled), mumps = ldlt;
    mumps.linear_solver = LinearSolverKind::kMumps;
    const ThrowResult a = SolveThrow(ldlt), b = SolveThrow(mumps);
    ASSERT_TRUE(a.success() && b.success()) << a.stats.status_name << " " << b.stats.status_name;
    EXPECT_NEAR(a.stats.ee_speed, b.stats.ee_speed, 1e-7 * b.stats.ee_speed) << coupled;
    EXPECT_LT((a.trajectory.u - b.trajectory.u).cwiseAbs().maxCoeff(), 1e-4) << coupled;
  }
}

TEST_F(SolveThrowTest, GivenGuessFromTheSolutionConvergesAtOnce) {
  ThrowProblem p = *problem_;
  p.initial_guess = InitialGuessKind::kGiven;
  p.guess = result_->trajectory;
  const ThrowResult r = SolveThrow(p);
  ASSERT_TRUE(r.success()) << r.stats.status_name;
  EXPECT_LT(r.stats.iterations, 15);
  EXPECT_NEAR(r.stats.ee_speed, result_->stats.ee_speed, 1e-6);
}

TEST(SolveThrowUncoupled, DiagonalStiffnessSolves) {
  const ThrowResult r = SolveThrow(Fig10Problem(false));
  EXPECT_TRUE(r.success()) << r.stats.status_name;
  EXPECT_GT(r.stats.ee_speed, 2.04);
}

TEST(SolveThrowValidation, BadProblemThrowsWithHowToFix) {
  ThrowProblem p = Fig10Problem(true);
  p.K = Eigen::Matrix3d::Identity();
  EXPECT_THROW(SolveThrow(p), InputError);
  p = Fig10Problem(true);
  p.theta_dot_max = 0;
  EXPECT_THROW(SolveThrow(p), InputError);
  p = Fig10Problem(true);
  p.model = nullptr;
  EXPECT_THROW(SolveThrow(p), InputError);
}

}  // namespace
}  // namespace xstiff::test
