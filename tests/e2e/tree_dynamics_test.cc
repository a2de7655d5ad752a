// dynamics/tree_dynamics.h against MuJoCo, and ocp/exact_derivatives.h against differences.
// The tree is an independent implementation of M(q), h(q, q̇) and the site velocity: it must
// agree with mj_crb, mj_rne and mj_jacSite to round-off on every shipped arm and on a model
// that uses each convention (several joints in one body, off-centre anchors, slides, ref,
// armature, tilted frames, written to a model file), or the exact derivatives would be of the
// wrong function. The site velocity's derivatives on the Panda: tests/unit/dynamics/.
#include "dynamics/tree_dynamics.h"

#include <random>
#include <string>

#include <gtest/gtest.h>

#include "dynamics/rigid_body.h"
#include "model/model.h"
#include "ocp/elastic_dynamics.h"
#include "ocp/exact_derivatives.h"
#include "test_support.h"
#include "tree_dynamics_helpers.h"

namespace xstiff::test {
namespace {

// every convention of kinematic_tree.h at once
constexpr const char* kConventionsModel = R"(<mujoco>
  <option gravity="0.3 -1.2 -9.6"/>
  <worldbody>
    <body name="a" pos="0.1 -0.2 0.3" quat="0.9 0.1 -0.3 0.2">
      <joint name="j1" type="hinge" axis="0.3 1 0.2" pos="0.05 0 -0.02" armature="0.02"/>
      <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.03"/>
      <body name="b" pos="0.3 0 0" euler="10 -20 30">
        <joint name="j2" type="hinge" axis="0 0 1" pos="0 0.02 0" ref="0.4"/>
        <joint name="j3" type="slide" axis="1 0.2 0" ref="-0.1" armature="0.5"/>
        <joint name="j4" type="hinge" axis="1 0 0" pos="0.01 0 0.03"/>
        <geom type="box" size="0.1 0.03 0.02" pos="0.1 0.01 0" euler="5 0 15" mass="0.7"/>
        <body name="c" pos="0.2 0.05 0">
          <joint name="j5" type="hinge" axis="0 1 0"/>
          <geom type="sphere" size="0.04" pos="0.05 0 0.02"/>
          <site name="ee" pos="0.1 0.02 -0.03"/>
        </body>
      </body>
      <body name="side" pos="0 0.1 0">
        <joint name="j6" type="hinge" axis="0 0 1"/>
        <geom type="capsule" fromto="0 0 0 0 0.2 0" size="0.02"/>
      </body>
    </body>
  </worldbody>
</mujoco>)";

struct Case {
  std::string name;
  ModelPtr model;
};

std::vector<Case> Models() {
  std::vector<Case> cases;
  for (const char* path : {"models/double_pendulum.xml", "models/shoulder_arm.xml", "models/panda.xml",
                           "models/seven_dof_arm.xml", "models/menagerie/iiwa14.xml",
                           "models/menagerie/ur5e.xml", "models/menagerie/gen3.xml"}) {
    cases.push_back({path, LoadModel(SourcePath(path))});
  }
  const auto dir = TempDir("tree_dynamics");
  WriteText(dir / "conventions.xml", kConventionsModel);
  cases.push_back({"conventions", LoadModel((dir / "conventions.xml").string())});
  return cases;
}

TEST(TreeDynamics, MassMatrixBiasAndSiteVelocityEqualMujocos) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uni(-1.5, 1.5);
  for (const Case& c : Models()) {
    const mjModel* m = c.model.get();
    std::string unsupported;
    const KinematicTree tree = ReadKinematicTree(m, SiteOf(m), &unsupported);
    ASSERT_TRUE(unsupported.empty()) << c.name << ": " << unsupported;
    DataPtr d = MakeData(m);
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::VectorXd q(m->nv), qd(m->nv);
      for (int i = 0; i < m->nv; ++i) {
        q[i] = m->qpos0[i] + uni(rng);
        qd[i] = 2 * uni(rng);
      }
      const TreePose<double> pose = PoseTree<double>(tree, q.data());
      const Eigen::MatrixXd M = MassMatrix(m, d.get(), q);
      EXPECT_LT((TreeMassMatrix<double>(tree, pose) - M).norm(), 1e-12 * (1 + M.norm())) << c.name;
      const Eigen::VectorXd h = BiasTorque(m, d.get(), q, qd);
      EXPECT_LT((TreeBias<double>(tree, pose, qd.data()) - h).norm(), 1e-11 * (1 + h.norm())) << c.name;
      if (m->nsite == 0) continue;
      SetState(m, d.get(), q, qd);
      mj_forward(m, d.get());
      Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> J(3, m->nv);
      mj_jacSite(m, d.get(), J.data(), nullptr, SiteOf(m));
      const Eigen::Vector3d v = J * qd;
      EXPECT_LT((TreeSiteVelocity<double>(tree, pose, qd.data()) - v).norm(), 1e-12 * (1 + v.norm())) << c.name;
    }
  }
}

TEST(TreeDynamics, BallAndFreeJointsAreReportedUnsupported) {
  const auto dir = TempDir("tree_dynamics_ball");
  WriteText(dir / "ball.xml", R"(<mujoco><worldbody><body><joint type="ball"/><geom size="0.1"/>
    </body></worldbody></mujoco>)");
  // xstiff's LoadModel refuses ball joints; MuJoCo's own loader does not
  char error[200] = "";
  mjModel* model = mj_loadXML((dir / "ball.xml").c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(model, nullptr) << error;
  std::string unsupported;
  ReadKinematicTree(model, -1, &unsupported);
  mj_deleteModel(model);
  EXPECT_NE(unsupported.find("ball or free"), std::string::npos) << unsupported;
}

TEST(ExactDerivatives, AccelerationJacobianEqualsDifferencesOfMujocosAcceleration) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (const Case& c : Models()) {
    const mjModel* m = c.model.get();
    const int n = m->nv;
    Eigen::MatrixXd K = Eigen::MatrixXd::Random(n, n);
    K = 40 * (K * K.transpose() + n * Eigen::MatrixXd::Identity(n, n));
    std::string unsupported;
    const KinematicTree tree = ReadKinematicTree(m, -1, &unsupported);
    ASSERT_GT(m->nsite, 0) << c.name;
    const ElasticJointModel model = MakeElasticJointModel(m, K, mj_id2name(m, mjOBJ_SITE, SiteOf(m)));
    ElasticJointData data = MakeElasticJointData(model);
    Eigen::VectorXd x(3 * n), mu(n);
    for (int i = 0; i < 3 * n; ++i) x[i] = uni(rng);
    for (int i = 0; i < n; ++i) mu[i] = uni(rng);
    // MuJoCo's a(x), and the gradient of μᵀa from the exact Jacobian, differenced
    auto a_mujoco = [&](const Eigen::VectorXd& y) {
      Eigen::VectorXd xdot(3 * n), u = Eigen::VectorXd::Zero(n);
      Dynamics(model, data, y.data(), u.data(), xdot.data());
      return Eigen::VectorXd(xdot.tail(n));
    };
    Eigen::VectorXd a;
    Eigen::MatrixXd A;
    ExactAccelerationJacobian(tree, K, x.data(), a, A);
    EXPECT_LT((a - a_mujoco(x)).norm(), 1e-10 * (1 + a.norm())) << c.name;
    const Eigen::MatrixXd A_fd = CentralDifferences(a_mujoco, x, 1e-5);
    EXPECT_LT((A - A_fd).norm(), 1e-6 * (1 + A.norm())) << c.name;
  }
}

}  // namespace
}  // namespace xstiff::test
