// The parameters of law scaled_inertia, K shaped like the mass matrix (scaled_inertia_law.cc):
//   mode fixed:          K = λ·M(q_ref)            (Eq. 10), constant
//   mode configuration:  K(q) = λ·M(q)             (Eq. 5), re-evaluated at every stage
//   gravity_aware:       K = λ·M(q_ref) − G(q_ref) (fixed only)
#pragma once

#include "stiffness/law_params.h"

namespace xstiff {

enum class StiffnessMode { kFixed, kConfiguration };
inline constexpr EnumName<StiffnessMode> kStiffnessModeNames[] = {{StiffnessMode::kFixed, "fixed"},
                                                                  {StiffnessMode::kConfiguration, "configuration"}};

struct ScaledInertiaParams {
  double lambda = 0;                           // λ_s = ω², 1/s²
  StiffnessMode mode = StiffnessMode::kFixed;
  bool gravity_aware = false;                  // fixed only: K = λ·M(q_ref) − G(q_ref)

  void VisitFields(ParamVisitor& v) {
    v.Number("lambda", lambda, {"1/s²", /*required=*/true, /*positive=*/true});
    v.Choice("mode", mode, kStiffnessModeNames);
    v.Flag("gravity_aware", gravity_aware, {});
  }
};

}  // namespace xstiff
