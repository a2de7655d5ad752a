// A variable stiffness as a family of matrices, K(s) = Σ_j s_j K_j with constant K_j (issue 30):
//   coupled           K(λ) = λ·M(q0)                    s = λ (1/s²), one K_1 = M(q0)
//   uncoupled_common  K(k) = k·I                        s = k (N·m/rad), one K_1 = I
//   uncoupled_each    K(k) = diag(k_1 … k_n)            s_j = k_j (N·m/rad), K_j = e_j e_jᵀ
// The scenario's constant K is the family's member at t = 0: s0 is the least-squares fit of K
// (Frobenius), and `residual` says how far K lies from the family (0 when it is a member).
#pragma once

#include <vector>

#include <Eigen/Dense>

#include "common/enum_names.h"

namespace xstiff {

enum class VsaKind { kCoupled, kUncoupledCommon, kUncoupledEach };
inline constexpr EnumName<VsaKind> kVsaKindNames[] = {
    {VsaKind::kCoupled, "coupled"}, {VsaKind::kUncoupledCommon, "uncoupled_common"}, {VsaKind::kUncoupledEach, "uncoupled_each"}};

struct VsaFamily {
  std::vector<Eigen::MatrixXd> basis;  // K_j (n x n)
  Eigen::VectorXd s0;                  // (ns) K's coordinates
  double residual = 0;                 // ‖K(s0) − K‖ / ‖K‖
};

// M_q0: M(q0) (n x n), K: the scenario's constant stiffness (n x n)
VsaFamily MakeVsaFamily(VsaKind kind, const Eigen::MatrixXd& M_q0, const Eigen::MatrixXd& K);

}  // namespace xstiff
