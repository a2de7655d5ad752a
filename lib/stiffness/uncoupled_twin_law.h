// The parameters of law uncoupled_twin (uncoupled_twin_law.cc): an uncoupled K matched to the
// coupled K_c = λ·M(q_ref) of scaled_inertia (mode fixed), so that "coupled vs uncoupled" is
// a fair fight rather than λ·M against diag(λ). `match` says what the twin keeps of K_c:
//   diagonal:         K = diag(K_c)                      the coupling removed, nothing else
//   energy:           K = k·I, k = dᵀK_c d / dᵀd         equal ½dᵀKd at the initial deflection d
//   frobenius:        K = k·I, k = ‖K_c‖_F / √n          equal Frobenius norm
//   lowest_frequency: K = k·I, k = ω²_min(K_c)·λmax(M)   equal lowest modal frequency at q_ref
// Every twin is constant, like scaled_inertia in mode fixed.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "stiffness/law_params.h"

namespace xstiff {

enum class TwinMatch { kDiagonal, kEnergy, kFrobenius, kLowestFrequency };
inline constexpr EnumName<TwinMatch> kTwinMatchNames[] = {{TwinMatch::kDiagonal, "diagonal"},
                                                          {TwinMatch::kEnergy, "energy"},
                                                          {TwinMatch::kFrobenius, "frobenius"},
                                                          {TwinMatch::kLowestFrequency, "lowest_frequency"}};

struct UncoupledTwinParams {
  double lambda = 0;                        // λ of the coupled K_c = λ·M(q_ref), 1/s²
  TwinMatch match = TwinMatch::kDiagonal;
  // match energy only: the deflection direction d (rad, one per joint); empty = from the
  // initial state: q(0) − q_ref, or q̇(0) when the run starts at q_ref
  std::vector<double> direction;

  void VisitFields(ParamVisitor& v) {
    v.Number("lambda", lambda, {"1/s²", /*required=*/true, /*positive=*/true});
    v.Choice("match", match, kTwinMatchNames, {"", /*required=*/true});
    v.JointValues("direction", direction, {"rad"});
  }
};

// The twins as pure functions of K_c (n x n, symmetric positive definite) and M = M(q_ref).

// K = diag(K_c): the same joint springs without the cross terms.
Eigen::MatrixXd DiagonalTwin(const Eigen::MatrixXd& K_c);

// k with ½dᵀ(kI)d = ½dᵀK_c d: k = dᵀK_c d / dᵀd, the Rayleigh quotient of K_c along d (d ≠ 0).
double EnergyTwinStiffness(const Eigen::MatrixXd& K_c, const Eigen::VectorXd& d);

// k with ‖kI‖_F = ‖K_c‖_F: ‖kI‖_F = k√n, so k = ‖K_c‖_F / √n.
double FrobeniusTwinStiffness(const Eigen::MatrixXd& K_c);

// k with the same lowest modal frequency: the modes solve K v = ω² M v. For K = kI the
// squared frequencies are k / eig(M), the lowest k / λmax(M); so k = ω²_min(K_c)·λmax(M).
double LowestFrequencyTwinStiffness(const Eigen::MatrixXd& K_c, const Eigen::MatrixXd& M);

}  // namespace xstiff
