// What a scenario says about the joint stiffness: plain data, parsed and validated by the
// scenario loader, turned into a StiffnessLaw by the law registry.
#pragma once

#include <string>
#include <vector>

namespace xstiff {

struct StiffnessSpec {
  std::string law = "none";              // registry name: none | diagonal | scaled_inertia | matrix
  std::vector<std::string> joints;       // joints the law acts on; empty = all joints, model order
  std::vector<double> q_ref;             // equilibrium q0 (rad), per selected joint; empty = initial q
  bool allow_indefinite = false;         // accept an indefinite K if K + G (gravity) is positive definite

  // diagonal: K = diag(k); one value applies to every joint.
  std::vector<double> k;                 // N·m/rad

  // scaled_inertia: K = λ·M(q_ref) (mode fixed, Eq. 10) or K = λ·M(q) (mode configuration, Eq. 5).
  double lambda = 0;                     // λ_s = ω², 1/s²
  std::string mode = "fixed";            // fixed | configuration
  bool gravity_aware = false;            // fixed only: K = λ·M(q_ref) − G(q_ref)

  // matrix: an explicit symmetric K, row by row (n x n).
  std::vector<std::vector<double>> matrix;  // N·m/rad
};

}  // namespace xstiff
