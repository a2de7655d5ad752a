// How well a 3-D path is one planar ellipse (the guided run of paper §3.3, Fig. 5).
//   centre x̄ = mean of the path; (u_k, v_k) = coordinates of x_k − x̄ on the first two principal
//   axes; least squares for Q = [[A, B/2], [B/2, C]] in A u² + B uv + C v² = 1;
//   residual = √((1/N) Σ_k (ρ_k − 1)²),  ρ_k = √(p_kᵀ Q p_k)
// ρ_k − 1 is the radial error relative to the ellipse's radius along the ray through p_k:
// 0 on an ellipse, ~0.3-0.5 for a straight segment or a scribble. A fit whose Q is not positive
// definite (no ellipse at all) reports residual 1. Assumes the mean is the centre: the path
// should cover whole cycles.
#pragma once

#include <Eigen/Dense>

namespace xstiff {

struct EllipseFit {
  double residual = 1;    // dimensionless, see above
  double semi_major = 0;  // m (path units)
  double semi_minor = 0;
};

// path: rows = samples (≥ 5), 3 columns. Throws std::invalid_argument for fewer samples.
EllipseFit FitPlanarEllipse(const Eigen::Ref<const Eigen::MatrixXd>& path);

}  // namespace xstiff
