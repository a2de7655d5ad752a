#include "dynamics/motor_modes.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "common/errors.h"
#include "dynamics/modes.h"

namespace xstiff {
namespace {

// B as given may differ from Bᵀ by round-off (β·M from MuJoCo, a product A·Aᵀ): a few hundred
// ulps of its largest entry. An asymmetry written by hand is many orders above this.
constexpr double kSymmetryTolerance = 1e-12;  // relative to max |B_ij|

std::string Size(const Eigen::MatrixXd& A) { return std::to_string(A.rows()) + " x " + std::to_string(A.cols()); }

// B symmetric positive definite, else InputError naming what is wrong
void CheckMotorInertia(const Eigen::MatrixXd& B, int n) {
  if (B.rows() != n || B.cols() != n) {
    throw InputError("motor inertia B: expected " + std::to_string(n) + " x " + std::to_string(n) +
                     " (one row and column per joint of the law), got " + Size(B));
  }
  if (!B.allFinite()) throw InputError("motor inertia B: not every entry is a finite number");
  const double asymmetry = (B - B.transpose()).cwiseAbs().maxCoeff();
  if (asymmetry > kSymmetryTolerance * B.cwiseAbs().maxCoeff()) {
    std::ostringstream s;
    s << "motor inertia B is not symmetric (max |B_ij − B_ji| = " << asymmetry << "); an inertia matrix is";
    throw InputError(s.str());
  }
  const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(B, Eigen::EigenvaluesOnly).eigenvalues()[0];
  if (!(smallest > 0)) {
    std::ostringstream s;
    s << "motor inertia B is not positive definite (smallest eigenvalue " << smallest
      << "); every motor needs a positive inertia (kg·m² for a hinge, kg for a slide)";
    throw InputError(s.str());
  }
}

}  // namespace

MotorModes SolveMotorModes(const Eigen::MatrixXd& K, const Eigen::MatrixXd& M, const Eigen::MatrixXd& B,
                           const Eigen::MatrixXd& G) {
  if (K.rows() != K.cols() || M.rows() != M.cols() || K.rows() != M.rows()) {
    throw InputError("motor modes: K and M must be square and of the same size, got " + Size(K) + " and " + Size(M));
  }
  const int n = static_cast<int>(K.rows());
  XSTIFF_CHECK(n > 0);  // as SolveModes: an empty problem is a caller's bug
  XSTIFF_CHECK(G.size() == 0 || (G.rows() == n && G.cols() == n));
  CheckMotorInertia(B, n);

  // 𝕄 = [M 0; 0 B], 𝕂 = [K + G, −K; −K, K]   (2n x 2n)
  Eigen::MatrixXd M_big = Eigen::MatrixXd::Zero(2 * n, 2 * n), K_big(2 * n, 2 * n);
  M_big.topLeftCorner(n, n) = M;
  M_big.bottomRightCorner(n, n) = 0.5 * (B + B.transpose());
  K_big << K, -K, -K, K;
  if (G.size()) K_big.topLeftCorner(n, n) += G;
  // Cholesky of 𝕄, then the symmetric eigenproblem of L⁻¹ 𝕂 L⁻ᵀ: backward stable
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(K_big, M_big, Eigen::ComputeEigenvectors | Eigen::Ax_lBx);
  if (solver.info() != Eigen::Success) throw InputError("motor modes: M is not positive definite");

  MotorModes modes;
  modes.lambda = solver.eigenvalues();
  modes.xi = solver.eigenvectors();  // Eigen normalises them so that ξᵀ 𝕄 ξ = 1
  // A rigid mode's λ comes out as round-off, not 0: the symmetric solve is accurate to about
  // dim·ε·max|λ| (dim = 2n), and 100 is margin for the Cholesky of 𝕄. Read as ω, the bound is
  // ω_max·√(200 n ε) ≈ 5e-7·ω_max for n = 7: a true mode a million times slower than the
  // fastest would be taken for rigid, which no elastic joint comes near.
  const double max_abs = modes.lambda.cwiseAbs().maxCoeff();
  const double zero_tolerance = 100.0 * 2 * n * std::numeric_limits<double>::epsilon() * max_abs;
  modes.omega.resize(2 * n);
  modes.zero.resize(2 * n);
  for (int i = 0; i < 2 * n; ++i) {
    modes.zero[i] = std::abs(modes.lambda[i]) <= zero_tolerance;
    if (modes.zero[i]) {
      modes.lambda[i] = 0;  // between the negative and the positive ones: still ascending
      ++modes.zero_modes;
    }
    modes.omega[i] = modes.lambda[i] >= 0 ? std::sqrt(modes.lambda[i]) : std::numeric_limits<double>::quiet_NaN();
  }
  return modes;
}

double NonZeroFrequencySpread(const MotorModes& modes) {
  Modes moving;
  moving.omega.resize(modes.omega.size() - modes.zero_modes);
  for (int i = 0, k = 0; i < modes.omega.size(); ++i) {
    if (!modes.zero[i]) moving.omega[k++] = modes.omega[i];
  }
  if (moving.omega.size() == 0) return std::numeric_limits<double>::quiet_NaN();
  return FrequencySpread(moving);
}

}  // namespace xstiff
