// The stiffness laws and the mjcb_passive plugin (the laws' keys and <custom> fields read from
// files: tests/e2e/stiffness_test.cc).
#include <gtest/gtest.h>

#include <map>

#include "common/errors.h"
#include "dynamics/rigid_body.h"
#include "model/model.h"
#include "stiffness/bias_cancellation.h"
#include "stiffness/diagonal_law.h"
#include "stiffness/law_registry.h"
#include "stiffness/matrix_law.h"
#include "stiffness/model_custom_stiffness.h"
#include "stiffness/scaled_inertia_law.h"
#include "stiffness/stiffness_builder.h"
#include "stiffness/stiffness_check.h"
#include "stiffness/uncoupled_twin_law.h"
#include "pendulum_stiffness.h"
#include "test_support.h"

namespace xstiff {
namespace {

using test::Spec;

class PendulumStiffness : public ::testing::Test {
 protected:
  void SetUp() override {
    m = LoadModel(test::SourcePath("models/double_pendulum.xml"));
    mju_zero3(m->opt.gravity);
    d = MakeData(m.get());
  }
  // One (model, data) force set with a spring built from spec, anchored at q_ref.
  PassiveForceSet SpringSet(const StiffnessSpec& spec, const std::vector<double>& q_ref) {
    PassiveForceSet set(m.get(), d.get());
    set.Push(MakeSpringForce(m.get(), BuildStiffness(m.get(), spec, q_ref)));
    return set;
  }
  ModelPtr m;
  DataPtr d;
};

TEST_F(PendulumStiffness, EveryRegisteredLawBuildsASymmetricFiniteK) {
  for (const LawEntry& entry : StiffnessLaws()) {
    SCOPED_TRACE(entry.name);
    const BuiltStiffness built = BuildStiffness(m.get(), Spec(entry.name), {0.2, -0.4});
    ASSERT_EQ(built.K_ref.rows(), 2);
    EXPECT_TRUE(built.K_ref.allFinite());
    EXPECT_LT((built.K_ref - built.K_ref.transpose()).norm(), 1e-12);
    EXPECT_FALSE(built.law->Describe().empty());
  }
}

// The torque the plugin adds equals −K(q)(q − q_ref) computed independently from M(q).
TEST_F(PendulumStiffness, PluginTorqueEqualsMinusKTimesDeflection) {
  const std::vector<double> q_ref = {0.1, -0.2};
  const Eigen::Vector2d q(0.6, 0.3), delta = q - Eigen::Vector2d(q_ref[0], q_ref[1]);
  DataPtr scratch = MakeData(m.get());
  const Eigen::MatrixXd M_q = MassMatrix(m.get(), scratch.get(), q);
  const Eigen::MatrixXd M_ref = MassMatrix(m.get(), scratch.get(), Eigen::Vector2d(q_ref[0], q_ref[1]));

  struct Case {
    std::string law;
    StiffnessMode mode;
    Eigen::MatrixXd K;
  };
  Eigen::MatrixXd explicit_K(2, 2);
  explicit_K << 60, 5, 5, 20;
  const std::vector<Case> cases = {{"diagonal", StiffnessMode::kFixed, 50 * Eigen::MatrixXd::Identity(2, 2)},
                                   {"scaled_inertia", StiffnessMode::kFixed, 50 * M_ref},
                                   {"scaled_inertia", StiffnessMode::kConfiguration, 50 * M_q},
                                   {"matrix", StiffnessMode::kFixed, explicit_K}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.law + " " + NameOf(kStiffnessModeNames, c.mode));
    const StiffnessSpec spec = Spec(c.law, c.mode);
    PassiveForceSet set = SpringSet(spec, q_ref);
    mju_copy(d->qpos, q.data(), 2);
    mju_zero(d->qvel, 2);
    {
      ScopedPassiveBinding bind(set);
      mj_forward(m.get(), d.get());
    }
    const Eigen::Vector2d tau(d->qfrc_passive[0], d->qfrc_passive[1]);
    EXPECT_LT((tau + c.K * delta).norm(), 1e-10 * (c.K * delta).norm());
  }
}

TEST_F(PendulumStiffness, UnboundDataGetsNoForce) {
  PassiveForceSet set = SpringSet(Spec("diagonal"), {0, 0});
  DataPtr other = MakeData(m.get());
  other->qpos[0] = 0.5;
  ScopedPassiveBinding bind(set);
  mj_forward(m.get(), other.get());  // bound set belongs to `d`, not `other`
  EXPECT_EQ(other->qfrc_passive[0], 0);
}

// With K = λ·M(q) and the bias cancelled, q̈ = −λ(q − q0) exactly, whose one-step maps under
// MuJoCo's integrators are known: RK4 applies Σ (hA)^k/k!, k ≤ 4; semi-implicit Euler updates
// v then q. A force seen only at some RK4 stages would miss the RK4 map at O(h²).
TEST_F(PendulumStiffness, Rk4AndEulerSeeThePluginAtEveryStage) {
  const StiffnessSpec spec = Spec("scaled_inertia", StiffnessMode::kConfiguration);
  const double lambda = ParamsOf<ScaledInertiaParams>(spec).lambda, h = 0.01;  // a large h makes stage errors visible
  for (int integrator : {mjINT_RK4, mjINT_EULER}) {
    SCOPED_TRACE(integrator == mjINT_RK4 ? "RK4" : "Euler");
    m->opt.integrator = integrator;
    m->opt.timestep = h;
    PassiveForceSet set = SpringSet(spec, {0, 0});
    set.Push(std::make_unique<BiasCancellation>(m.get()));
    mj_resetData(m.get(), d.get());
    const Eigen::Vector2d q0(0.4, -0.3), v0(2.0, -1.0);
    mju_copy(d->qpos, q0.data(), 2);
    mju_copy(d->qvel, v0.data(), 2);
    {
      ScopedPassiveBinding bind(set);
      mj_step(m.get(), d.get());
    }
    Eigen::Matrix2d A;  // per joint: [q, v]' = A [q, v]
    A << 0, 1, -lambda, 0;
    Eigen::Matrix2d T = Eigen::Matrix2d::Identity();
    if (integrator == mjINT_RK4) {
      Eigen::Matrix2d term = Eigen::Matrix2d::Identity();
      for (int k = 1; k <= 4; ++k) {
        term = term * (h * A) / k;
        T += term;
      }
    } else {
      T << 1 - h * h * lambda, h, -h * lambda, 1;  // v' = v − hλq, q' = q + h v'
    }
    for (int j = 0; j < 2; ++j) {
      const Eigen::Vector2d expected = T * Eigen::Vector2d(q0[j], v0[j]);
      EXPECT_NEAR(d->qpos[j], expected[0], 1e-12);
      EXPECT_NEAR(d->qvel[j], expected[1], 1e-12);
    }
  }
}

TEST_F(PendulumStiffness, RejectsNonPositiveDefiniteAndAsymmetricK) {
  StiffnessSpec spec = Spec("matrix");
  MatrixParams& params = *spec.params.As<MatrixParams>();
  params.K = {{10, 20}, {20, 10}};  // eigenvalues 30, −10
  EXPECT_THROW(
      {
        try {
          BuildStiffness(m.get(), spec, {0, 0});
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("not positive definite"), std::string::npos) << e.what();
          throw;
        }
      },
      InputError);
  params.K = {{10, 1}, {2, 10}};
  EXPECT_THROW(BuildStiffness(m.get(), spec, {0, 0}), InputError);
  params.K = {{10, 0}, {0, 10}, {1, 1}};
  EXPECT_THROW(BuildStiffness(m.get(), spec, {0, 0}), InputError);
}

// Gravity on: K = λ·M(q0) − G(q0) makes K + G = λ·M(q0), so Eq. (3) with the total
// linearised stiffness has the single eigenvalue λ; such a K is indefinite here.
TEST(GravityAware, RestoresTheSingleResonanceAndWarnsWhenIndefinite) {
  ModelPtr m = LoadModel(test::SourcePath("models/double_pendulum.xml"));
  StiffnessSpec spec = Spec("scaled_inertia");
  spec.params.As<ScaledInertiaParams>()->gravity_aware = true;
  EXPECT_THROW(BuildStiffness(m.get(), spec, {0, 0}), InputError);  // indefinite, not allowed
  spec.allow_indefinite = true;
  const BuiltStiffness built = BuildStiffness(m.get(), spec, {0, 0});
  EXPECT_LT(MinEigenvalue(built.K_ref), 0);
  ASSERT_EQ(built.warnings.size(), 1u);
  EXPECT_NE(built.warnings[0].find("only a controller"), std::string::npos);
  const Eigen::MatrixXd total = built.K_ref + built.G_ref;
  EXPECT_LT((total - 50 * built.M_ref).norm(), 1e-9 * total.norm());
}

}  // namespace
}  // namespace xstiff
