// How "directed" a path is: principal component analysis of its samples.
//
// The paper's hardware experiments (§3.2, Figs. 3–4) push the Panda's end effector along a
// straight line; with the cross-coupling stiffness K(q) = λ_s·M(q) (Eq. (5)) "the robot
// moves along the 'taught' line", without it there is "no such coordination". A path that
// stays on a line has one dominant principal variance; a path that fills a plane (an
// ellipse, a Lissajous figure, the uncoupled system's chaotic swing) has two comparable
// ones. Directedness is their ratio, AlignmentWith checks the line points along the push.
//
// Pitfall (docs/metrics.md): in the uncoupled Fig. 2 pendulum the fast mode carries little
// displacement but dominates velocities, so a position-only path can look directed while
// the motion is not single-mode. Judge with velocities or the full phase space too.
//
// Pure functions over Eigen types; no MuJoCo, no I/O.

#ifndef XSTIFF_METRICS_DIRECTEDNESS_H_
#define XSTIFF_METRICS_DIRECTEDNESS_H_

#include <Eigen/Core>

namespace xstiff {

// Principal components of a point cloud.
struct PrincipalAxes {
  Eigen::VectorXd variances;  // descending, ≥ 0, in (path units)²  (d)
  Eigen::MatrixXd axes;       // columns, unit, axes.col(i) belongs to variances(i)  (d x d)
};

// Principal components of a path: rows = samples x_k (N), cols = dims (d).
//   x̄ = (1/N) Σ_k x_k,   C = (1/(N − 1)) Σ_k (x_k − x̄)(x_k − x̄)ᵀ   (d x d),
//   C·axes.col(i) = variances(i)·axes.col(i),  variances(0) ≥ variances(1) ≥ … ≥ 0.
// Tiny negative eigenvalues from rounding are clipped to 0. Each axis is signed so that
// its largest-magnitude component is positive (deterministic output).
// Throws std::invalid_argument for fewer than 2 samples, no columns, or NaN/Inf.
PrincipalAxes PrincipalComponents(const Eigen::Ref<const Eigen::MatrixXd>& path);

// Second over first principal variance of a path (rows = samples, cols = dims):
//   directedness = σ₂² / σ₁²  ∈ [0, 1]   (dimensionless)
//   0 for a straight line, 1 for a circle (or any isotropic spread in its top two axes),
//   b²/a² for an ellipse with semi-axes a ≥ b sampled uniformly in phase.
// Lower is more directed. Only the top two variances count: a line wobbling slightly out
// of a plane in 3-D is judged by its in-plane spread.
// A path with zero variance (it never moves: σ₁² ≤ (1e-12·max|x|)², constant up to
// rounding) returns 0 — a point is trivially "directed"; never NaN. Callers that must tell
// "did not move" from "moved along a line" check PrincipalComponents(path).variances(0).
// Needs ≥ 2 dims and ≥ 3 samples (with two samples every path is a line); otherwise, or for
// NaN/Inf samples, throws std::invalid_argument.
double Directedness(const Eigen::Ref<const Eigen::MatrixXd>& path);

// |cos| of the angle between the first principal axis of a path and a direction (d):
//   alignment = |axes.col(0) · direction| / ‖direction‖  ∈ [0, 1]   (dimensionless)
// 1 when the path moves along the direction (e.g. the push in §3.2), 0 when it moves
// perpendicular to it. The sign of the axis is arbitrary, hence |·|.
// A path with zero variance (as in Directedness) has no axis and returns 0.
// Throws std::invalid_argument for fewer than 2 samples, a direction whose size is not the
// path's column count, a zero or non-finite direction, or NaN/Inf samples.
double AlignmentWith(const Eigen::Ref<const Eigen::MatrixXd>& path,
                     const Eigen::Ref<const Eigen::VectorXd>& direction);

// Reading the numbers.
//   - Directedness is the squared axis ratio of the path's covariance ellipse: for an
//     ellipse with semi-axes a ≥ b it is b²/a² = 1 − e² (e the eccentricity), so 0.01
//     means the path's width is a tenth of its length, 0.25 a half.
//   - PCA is not scale invariant: all columns must share one unit (m for an end-effector
//     path, rad for a configuration path). Mixing m and rad, or rad and rad/s, makes the
//     answer depend on the choice of units.
//   - The circle's 1 assumes whole turns sampled uniformly in time; a partial arc or a
//     non-uniform speed along the curve weights some directions more and gives less than 1.
//     For a decaying or transient motion, pass the steady part only.
//   - A path that is straight in configuration space need not be straight in task space
//     (and vice versa): the forward kinematics bends it. The paper's claim for the push
//     (§3.2) is about the end effector, so judge it on the end-effector path; the joint
//     path is a complement, to be read with the pitfall above in mind.

// Fewest samples Directedness accepts.
inline constexpr int kMinDirectednessSamples = 3;

}  // namespace xstiff

#endif  // XSTIFF_METRICS_DIRECTEDNESS_H_
