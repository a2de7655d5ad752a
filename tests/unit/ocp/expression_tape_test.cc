// The expression tape (ocp/expression_tape.h): values, Jacobian and Hessian of a function
// with every operation against hand derivatives, and the folding that keeps tapes short.
#include "ocp/expression_tape.h"

#include <cmath>

#include <gtest/gtest.h>

namespace xstiff::test {
namespace {

// f0 = sin(x0)·x1 / x2 + cos(x0·x1) − x2,  f1 = −x0·x0 + 3
struct Recorded {
  ExpressionTape tape;
  Recorded() {
    ExpressionTape::RecordingScope scope(tape);
    const Traced x0 = tape.Input(0), x1 = tape.Input(1), x2 = tape.Input(2);
    const Traced f0 = sin(x0) * x1 / x2 + cos(x0 * x1) - x2;
    const Traced f1 = -(x0 * x0) + Traced(3.0);
    tape.SetOutputs({f0, f1});
  }
};

TEST(ExpressionTape, ValuesAndDerivativesEqualTheHandDerivatives) {
  Recorded r;
  const double x[3] = {0.7, -1.3, 2.1};
  const double x0 = x[0], x1 = x[1], x2 = x[2];
  double y[2];
  Eigen::MatrixXd J;
  TapeWork work;
  r.tape.Jacobian(x, y, J, work);
  EXPECT_NEAR(y[0], std::sin(x0) * x1 / x2 + std::cos(x0 * x1) - x2, 1e-15);
  EXPECT_NEAR(y[1], -x0 * x0 + 3, 1e-15);
  const double s = std::sin(x0 * x1);
  EXPECT_NEAR(J(0, 0), std::cos(x0) * x1 / x2 - s * x1, 1e-14);
  EXPECT_NEAR(J(0, 1), std::sin(x0) / x2 - s * x0, 1e-14);
  EXPECT_NEAR(J(0, 2), -std::sin(x0) * x1 / (x2 * x2) - 1, 1e-14);
  EXPECT_NEAR(J(1, 0), -2 * x0, 1e-15);
  EXPECT_EQ(J(1, 1), 0.0);

  // ∇²(w0 f0 + w1 f1) along x0 and x2
  const double w[2] = {0.5, -2.0};
  Eigen::MatrixXd H;
  r.tape.Hessian(x, w, {0, 2}, H, work);
  const double c = std::cos(x0 * x1);
  const double f00 = -std::sin(x0) * x1 / x2 - c * x1 * x1, f01 = std::cos(x0) / x2 - s - c * x0 * x1;
  const double f02 = -std::cos(x0) * x1 / (x2 * x2), f12 = -std::sin(x0) / (x2 * x2);
  const double f22 = 2 * std::sin(x0) * x1 / (x2 * x2 * x2);
  ASSERT_EQ(H.rows(), 3);
  ASSERT_EQ(H.cols(), 2);
  EXPECT_NEAR(H(0, 0), w[0] * f00 + w[1] * -2, 1e-13);
  EXPECT_NEAR(H(1, 0), w[0] * f01, 1e-13);
  EXPECT_NEAR(H(2, 0), w[0] * f02, 1e-13);
  EXPECT_NEAR(H(0, 1), w[0] * f02, 1e-13);
  EXPECT_NEAR(H(1, 1), w[0] * f12, 1e-13);
  EXPECT_NEAR(H(2, 1), w[0] * f22, 1e-13);
}

TEST(ExpressionTape, ConstantsFoldAndRepeatedSubexpressionsAreRecordedOnce) {
  ExpressionTape tape;
  {
    ExpressionTape::RecordingScope scope(tape);
    const Traced x = tape.Input(0), y = tape.Input(1);
    const Traced zero = x * Traced(0.0) + Traced(2.0) * Traced(3.0) - Traced(6.0);  // folds to 0
    const Traced same = (x * y + sin(x)) + (y * x + sin(x));  // x·y and sin x once each
    tape.SetOutputs({zero + same * Traced(1.0), x - x});
  }
  // kept: the constant 0, x, y, x·y, sin x, their sum, the sum doubled
  EXPECT_EQ(tape.size(), 7);
  const double x[2] = {0.4, 2.0};
  double y[2];
  TapeWork work;
  tape.Forward(x, y, work);
  EXPECT_DOUBLE_EQ(y[0], 2 * (0.8 + std::sin(0.4)));
  EXPECT_EQ(y[1], 0.0);
}

}  // namespace
}  // namespace xstiff::test
