// models/panda.xml against the checked reference numbers of shared/reference/panda.md §7.
#include <gtest/gtest.h>

#include "dynamics/rigid_body.h"
#include "model/model.h"
#include "test_support.h"

namespace xstiff {
namespace {

const Eigen::Matrix<double, 7, 1> kReady = (Eigen::Matrix<double, 7, 1>() << 0, -0.785, 0, -2.356, 0, 1.571, 0.785).finished();

class PandaModel : public ::testing::Test {
 protected:
  ModelPtr m = LoadModel(test::SourcePath("models/panda.xml"));
  DataPtr d = MakeData(m.get());

  Eigen::Vector3d FlangeAt(const Eigen::VectorXd& q) {
    mju_copy(d->qpos, q.data(), m->nq);
    mj_kinematics(m.get(), d.get());
    const int ee = RequireSite(m.get(), "ee");
    return Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * ee);
  }
};

TEST_F(PandaModel, HasSevenHingesWithTheFrankaRangesAndNoArmature) {
  ASSERT_EQ(m->nq, 7);
  ASSERT_EQ(m->nv, 7);
  const double lo[7] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
  const double hi[7] = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  for (int j = 0; j < 7; ++j) {
    EXPECT_EQ(m->jnt_type[j], mjJNT_HINGE);
    EXPECT_TRUE(m->jnt_limited[j]);
    EXPECT_DOUBLE_EQ(m->jnt_range[2 * j], lo[j]);
    EXPECT_DOUBLE_EQ(m->jnt_range[2 * j + 1], hi[j]);
    EXPECT_EQ(m->dof_armature[j], 0);
    EXPECT_EQ(m->dof_damping[j], 0);
  }
  for (int g = 0; g < m->ngeom; ++g) EXPECT_EQ(m->geom_contype[g] & m->geom_conaffinity[g], 0);
}

TEST_F(PandaModel, FlangeMatchesTheReferenceAtReadyZeroAndHome) {
  EXPECT_LT((FlangeAt(kReady) - Eigen::Vector3d(0.307020, 0, 0.590270)).norm(), 1e-4);
  EXPECT_LT((FlangeAt(Eigen::VectorXd::Zero(7)) - Eigen::Vector3d(0.088, 0, 0.926)).norm(), 1e-4);
  const int home = mj_name2id(m.get(), mjOBJ_KEY, "home");
  ASSERT_GE(home, 0);
  const Eigen::VectorXd q_home = Eigen::Map<const Eigen::VectorXd>(m->key_qpos + home * m->nq, m->nq);
  EXPECT_LT((FlangeAt(q_home) - Eigen::Vector3d(0.554499, 0, 0.624502)).norm(), 1e-4);
}

TEST_F(PandaModel, FlangeOrientationAndBodyOriginsMatchAtReady) {
  FlangeAt(kReady);
  const int ee = RequireSite(m.get(), "ee");
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(d->site_xmat + 9 * ee);
  EXPECT_LT((R.col(0) - Eigen::Vector3d(0.707388, -0.706825, 0)).norm(), 1e-5);
  EXPECT_LT((R.col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-5);
  const double origins[7][3] = {{0, 0, 0.333},           {0, 0, 0.333},          {-0.223357, 0, 0.556535},
                                {-0.164997, 0, 0.614848}, {0.219020, 0, 0.697270}, {0.219020, 0, 0.697270},
                                {0.307020, 0, 0.697270}};
  for (int i = 0; i < 7; ++i) {
    const int body = mj_name2id(m.get(), mjOBJ_BODY, ("link" + std::to_string(i + 1)).c_str());
    ASSERT_GE(body, 0);
    EXPECT_LT((Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * body) - Eigen::Vector3d(origins[i])).norm(), 1e-5)
        << "link" << i + 1;
  }
}

TEST_F(PandaModel, MassMatrixMatchesTheReferenceAtReady) {
  Eigen::Matrix<double, 7, 7> expected;
  expected << 0.461284, -0.022565, 0.399399, 0.001570, 0.022759, 0.001664, -0.007268,  //
      -0.022565, 1.445226, -0.019400, -0.599100, -0.012803, -0.045296, 0.000384,       //
      0.399399, -0.019400, 0.879122, -0.014315, 0.010351, 0.000597, -0.006557,         //
      0.001570, -0.599100, -0.014315, 0.788752, 0.023468, 0.093183, -0.001302,         //
      0.022759, -0.012803, 0.010351, 0.023468, 0.027853, 0.000820, -0.000794,          //
      0.001664, -0.045296, 0.000597, 0.093183, 0.000820, 0.032556, -0.001570,          //
      -0.007268, 0.000384, -0.006557, -0.001302, -0.000794, -0.001570, 0.004910;
  const Eigen::MatrixXd M = MassMatrix(m.get(), d.get(), kReady);
  // the reference is printed to 6 decimals: 1e-4 leaves room for that rounding only
  EXPECT_LT((M - expected).cwiseAbs().maxCoeff(), 1e-4) << M;
}

TEST_F(PandaModel, GravityTorqueMatchesTheReferenceAtReady) {
  ASSERT_DOUBLE_EQ(m->opt.gravity[2], -9.81);
  Eigen::Matrix<double, 7, 1> expected;
  expected << 0, -1.782856, -0.643765, 18.574611, 0.633876, 1.693697, 0;
  const Eigen::VectorXd g = GravityTorque(m.get(), d.get(), kReady);
  EXPECT_LT((g - expected).cwiseAbs().maxCoeff(), 1e-4) << g.transpose();
}

TEST_F(PandaModel, CarriesTheFrankaInterfaceLimits) {
  for (const char* name : {"franka_velocity_limit", "franka_acceleration_limit", "franka_jerk_limit",
                           "franka_torque_limit", "franka_joint_impedance"}) {
    const int id = mj_name2id(m.get(), mjOBJ_NUMERIC, name);
    ASSERT_GE(id, 0) << name;
    EXPECT_EQ(m->numeric_size[id], 7) << name;
  }
  const int v = mj_name2id(m.get(), mjOBJ_NUMERIC, "franka_velocity_limit");
  EXPECT_DOUBLE_EQ(m->numeric_data[m->numeric_adr[v]], 2.175);
  EXPECT_DOUBLE_EQ(m->numeric_data[m->numeric_adr[v] + 6], 2.61);
}

}  // namespace
}  // namespace xstiff
