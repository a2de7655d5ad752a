// The stiffness laws and the mjcb_passive plugin.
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
#include "test_support.h"

namespace xstiff {
namespace {

// A spec of that law on the double pendulum: K = diag(50), 50·M, [[60, 5], [5, 20]] or the
// Frobenius twin of 50·M; a law not listed here gets its parameters' defaults.
StiffnessSpec Spec(const std::string& law, StiffnessMode mode = StiffnessMode::kFixed) {
  StiffnessSpec spec;
  spec.law = law;
  if (law == "diagonal") spec.params = DiagonalParams{{50}};
  if (law == "scaled_inertia") spec.params = ScaledInertiaParams{50, mode};
  if (law == "matrix") spec.params = MatrixParams{{{60, 5}, {5, 20}}};
  if (law == "uncoupled_twin") spec.params = UncoupledTwinParams{50, TwinMatch::kFrobenius, {}};
  return spec;
}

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

// The parameter list of each law is the order the resolved scenario writes its keys in.
TEST(LawParams, EachLawListsItsKeysOnceInTheOrderTheyAreWritten) {
  const std::map<std::string, std::vector<std::string>> expected = {
      {"none", {}}, {"diagonal", {"k"}}, {"scaled_inertia", {"lambda", "mode", "gravity_aware"}}, {"matrix", {"K"}},
      {"uncoupled_twin", {"lambda", "match", "direction"}}};
  ASSERT_EQ(StiffnessLaws().size(), expected.size());
  for (const LawEntry& entry : StiffnessLaws()) EXPECT_EQ(entry.keys(), expected.at(entry.name)) << entry.name;
  // a copy of the parameters is a copy, not a second handle
  StiffnessSpec a = Spec("scaled_inertia");
  StiffnessSpec b = a;
  b.params.As<ScaledInertiaParams>()->lambda = 7;
  EXPECT_EQ(ParamsOf<ScaledInertiaParams>(a).lambda, 50);
  EXPECT_EQ(a.params.As<DiagonalParams>(), nullptr);
}

// The model's <custom> fields: xstiff_law, then xstiff_<key> for each parameter of that law.
class ModelCustomStiffness : public ::testing::Test {
 protected:
  // The double pendulum with these <custom> entries.
  ModelPtr Model(const std::string& custom) {
    std::string xml = test::ReadText(test::SourcePath("models/double_pendulum.xml"));
    xml.replace(xml.find("<worldbody>"), std::string("<worldbody>").size(), "<custom>" + custom + "</custom><worldbody>");
    const auto path = test::TempDir("custom_stiffness") / "custom.xml";
    test::WriteText(path, xml);
    return LoadModel(path.string());
  }
  std::string Error(const std::string& custom) {
    try {
      StiffnessFromModel(Model(custom).get());
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(ModelCustomStiffness, EveryParameterIsReadFromItsXstiffField) {
  EXPECT_FALSE(StiffnessFromModel(Model("<numeric name=\"xstiff_k\" data=\"1\"/>").get()));
  const auto diagonal = StiffnessFromModel(Model(R"(<text name="xstiff_law" data="diagonal"/>
      <numeric name="xstiff_k" data="30 40"/><numeric name="xstiff_lambda" data="9"/>)").get());
  ASSERT_TRUE(diagonal);
  EXPECT_EQ(ParamsOf<DiagonalParams>(*diagonal).k, (std::vector<double>{30, 40}));  // another law's field ignored
  const auto matrix = StiffnessFromModel(Model(R"(<text name="xstiff_law" data="matrix"/>
      <numeric name="xstiff_K" data="60 5 5 20"/>)").get());
  ASSERT_TRUE(matrix);
  EXPECT_EQ(ParamsOf<MatrixParams>(*matrix).K, (std::vector<std::vector<double>>{{60, 5}, {5, 20}}));
  const auto inertia = StiffnessFromModel(Model(R"(<text name="xstiff_law" data="scaled_inertia"/>
      <numeric name="xstiff_lambda" data="25"/><numeric name="xstiff_gravity_aware" data="1"/>)").get());
  ASSERT_TRUE(inertia);
  EXPECT_EQ(ParamsOf<ScaledInertiaParams>(*inertia).lambda, 25);
  EXPECT_EQ(ParamsOf<ScaledInertiaParams>(*inertia).mode, StiffnessMode::kFixed);
  EXPECT_TRUE(ParamsOf<ScaledInertiaParams>(*inertia).gravity_aware);
}

TEST_F(ModelCustomStiffness, MalformedOrMissingFieldsNameTheField) {
  const std::string inertia = R"(<text name="xstiff_law" data="scaled_inertia"/>)";
  EXPECT_EQ(Error(inertia), "<custom> numeric xstiff_lambda: missing; law scaled_inertia needs it (1/s²)");
  EXPECT_EQ(Error(inertia + R"(<numeric name="xstiff_lambda" data="5"/><text name="xstiff_mode" data="sometimes"/>)"),
            "<custom> text xstiff_mode: expected fixed | configuration, got 'sometimes'");
  EXPECT_EQ(Error(inertia + R"(<numeric name="xstiff_lambda" data="5 6"/>)"),
            "<custom> numeric xstiff_lambda: expected one value");
  EXPECT_EQ(Error(R"(<text name="xstiff_law" data="matrix"/><numeric name="xstiff_K" data="1 2 3"/>)"),
            "<custom> numeric xstiff_K: expected n² values (an n x n matrix, row by row), got 3");
  EXPECT_EQ(Error(R"(<text name="xstiff_law" data="springy"/>)"),
            "<custom> text xstiff_law: unknown stiffness law 'springy', expected none | diagonal | scaled_inertia | "
            "matrix | uncoupled_twin");
}

}  // namespace
}  // namespace xstiff
