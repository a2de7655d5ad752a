// What a scenario says about the joint stiffness: plain data, parsed and validated by the
// scenario loader, turned into a StiffnessLaw by the law registry. The keys every law shares
// are fields here; a law's own parameters are its struct (diagonal_law.h, scaled_inertia_law.h,
// matrix_law.h), held in `params` and listed by its VisitFields (law_params.h).
#pragma once

#include <string>
#include <vector>

#include "stiffness/law_params.h"

namespace xstiff {

struct StiffnessSpec {
  std::string law = "none";              // registry name: none | diagonal | scaled_inertia | matrix
  std::vector<std::string> joints;       // joints the law acts on; empty = all joints, model order
  std::vector<double> q_ref;             // equilibrium q0 (rad), per selected joint; empty = initial q
  bool allow_indefinite = false;         // accept an indefinite K if K + G (gravity) is positive definite
  LawParams params;                      // the law's own parameters; empty = the law's defaults
};

}  // namespace xstiff
