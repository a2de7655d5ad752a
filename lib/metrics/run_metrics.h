// The metrics of one run, computed from its recording (definitions in docs/metrics.md).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "record/recording.h"

namespace xstiff {

struct MetricInputs {
  std::vector<std::string> joints;  // joint names, as in the recording's q:/qd: columns
  double omega_nominal = 0;         // rad/s for orbit closure; 0 leaves it out
  double skip = 0;                  // s left out at the start
  // the linearised spring-mass system for mode_energy_share (mode_energy.h): the law's joints,
  // M and K (+ G with gravity) at q_ref; empty: not reported (a run driven by more than its springs)
  std::vector<std::string> modal_joints;
  Eigen::MatrixXd M, K;
  Eigen::VectorXd q_ref;
};

using MetricValues = std::map<std::string, double>;

MetricValues ComputeMetrics(const Recording& rec, const MetricInputs& in);

}  // namespace xstiff
