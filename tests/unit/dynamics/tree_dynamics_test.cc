// ocp/exact_derivatives.h: the derivatives of the tree's site velocity on the Panda equal
// central differences. The tree against MuJoCo on every shipped arm and on a model of every
// convention (a model file): tests/e2e/tree_dynamics_test.cc.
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

TEST(ExactDerivatives, SiteVelocityDerivativesEqualDifferences) {
  const ModelPtr m = LoadModel(SourcePath("models/panda.xml"));
  const int n = m->nv;
  std::string unsupported;
  const KinematicTree tree = ReadKinematicTree(m.get(), SiteOf(m.get()), &unsupported);
  Eigen::VectorXd y = Eigen::VectorXd::LinSpaced(2 * n, -0.8, 0.9);
  auto v_of = [&](const Eigen::VectorXd& z) {
    return Eigen::VectorXd(ExactSiteVelocity(tree, z.data(), z.data() + n).v);
  };
  const SiteVelocityDerivatives d = ExactSiteVelocity(tree, y.data(), y.data() + n);
  EXPECT_LT((d.jacobian - CentralDifferences(v_of, y, 1e-5)).norm(), 1e-8);
}

}  // namespace
}  // namespace xstiff::test
