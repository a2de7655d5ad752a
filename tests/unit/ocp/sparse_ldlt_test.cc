// The sparse LDLᵀ behind Ipopt's KKT solves (ocp/sparse_ldlt.h): solutions and inertia of
// saddle-point matrices like Ipopt's [W + Σ, Jᵀ; J, −δ] against a dense eigen-solve.
#include "ocp/sparse_ldlt.h"

#include <random>
#include <vector>

#include <Eigen/Dense>
#include <gtest/gtest.h>

namespace xstiff::test {
namespace {

struct Triplets {
  std::vector<int> row, col;
  std::vector<double> value;
  void Add(int r, int c, double v) {
    row.push_back(r);
    col.push_back(c);
    value.push_back(v);
  }
};

// a banded KKT matrix of `nx` variables and `m` constraints, W indefinite when `indefinite`;
// entries are split into duplicates and spread over both triangles, as Ipopt may pass them
Triplets Kkt(int nx, int m, bool indefinite, std::mt19937_64& rng, Eigen::MatrixXd& dense) {
  std::uniform_real_distribution<double> uni(-1, 1);
  const int n = nx + m;
  dense.setZero(n, n);
  Triplets t;
  auto put = [&](int r, int c, double v) {
    dense(r, c) += v;
    if (r != c) dense(c, r) += v;
    const double part = 0.3 * v;  // two entries that sum to v, one of them in the other triangle
    t.Add(r, c, v - part);
    t.Add(c, r, part);
  };
  for (int i = 0; i < nx; ++i) {
    put(i, i, (indefinite && i % 5 == 0 ? -1.0 : 1.0) * (0.5 + std::abs(uni(rng))));
    if (i + 1 < nx) put(i + 1, i, 0.2 * uni(rng));
  }
  for (int k = 0; k < m; ++k) {  // constraint k touches three variables near 2k
    for (int c = 0; c < 3; ++c) put(nx + k, (2 * k + c) % nx, 1 + uni(rng));
  }
  return t;
}

void CheckSolveAndInertia(bool indefinite) {
  std::mt19937_64 rng(indefinite ? 3 : 4);
  Eigen::MatrixXd dense;
  const int nx = 60, m = 25;
  const Triplets t = Kkt(nx, m, indefinite, rng, dense);
  SparseLdlt ldlt;
  ldlt.Analyse(nx + m, static_cast<int>(t.row.size()), t.row.data(), t.col.data());
  ASSERT_TRUE(ldlt.Factorise(t.value.data(), 1e-10));
  EXPECT_EQ(ldlt.perturbed_pivots(), 0);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(dense);
  int negative = 0;
  for (int i = 0; i < eig.eigenvalues().size(); ++i) negative += eig.eigenvalues()[i] < 0;
  EXPECT_EQ(ldlt.negative_pivots(), negative);  // Sylvester: D's signs are the inertia
  if (!indefinite) {
    EXPECT_EQ(negative, m);  // W positive definite: m negative, as Ipopt wants
  }
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(nx + m, -1, 2), x = b;
  ldlt.Solve(x.data());
  EXPECT_LT((dense * x - b).norm(), 1e-10 * b.norm());
}

TEST(SparseLdlt, SolvesASaddlePointSystemAndCountsItsInertia) { CheckSolveAndInertia(false); }

TEST(SparseLdlt, CountsTheExtraNegativeEigenvaluesOfAnIndefiniteHessian) { CheckSolveAndInertia(true); }

TEST(SparseLdlt, AZeroPivotIsFlooredAndCountedNotDividedBy) {
  // [0 1; 1 0]: the first pivot is exactly zero in any order without pivoting
  const int row[] = {0, 1, 1}, col[] = {0, 0, 1};
  const double value[] = {0, 1, 0};
  SparseLdlt ldlt;
  ldlt.Analyse(2, 3, row, col);
  ASSERT_TRUE(ldlt.Factorise(value, 1e-10));
  EXPECT_EQ(ldlt.perturbed_pivots(), 1);
  EXPECT_EQ(ldlt.negative_pivots(), 1);  // floored to +1e-10, the second pivot is −1e10
  const double bad[] = {0, std::nan(""), 0};
  EXPECT_FALSE(ldlt.Factorise(bad, 1e-10));
}

}  // namespace
}  // namespace xstiff::test
