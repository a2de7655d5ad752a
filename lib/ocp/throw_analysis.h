// Readings of a solved throw that the paper's §5 talks about: when each link's velocity
// peaks (a proximo-distal sequence has the peaks in chain order), how bang-bang the control
// is (time at ±θ̇_max, number of switches).
#pragma once

#include <Eigen/Dense>

#include "ocp/elastic_dynamics.h"
#include "ocp/throw_problem.h"

namespace xstiff {

// when each joint velocity |q̇_i| and each link's absolute angular speed ‖ω_i‖ peak on the
// collocation grid; link i is the body moved by joint i
struct VelocityPeaks {
  Eigen::VectorXd joint_time, joint_value;  // s, rad/s (n)
  Eigen::VectorXd link_time, link_value;    // s, rad/s (n)
  bool proximo_distal = false;              // link peak times strictly increase with i
};
VelocityPeaks FindVelocityPeaks(const ElasticJointModel& model, ElasticJointData& data,
                                const Trajectory& traj);

// sign changes down each column, ignoring entries with |value| < deadband (a bang-bang
// control's switches, a joint velocity's reversals)
Eigen::VectorXi SignChanges(const Eigen::MatrixXd& columns, double deadband);

// fraction of grid points where |u_i| is within tol of θ̇_max, per joint
Eigen::VectorXd FractionAtBound(const Trajectory& traj, double theta_dot_max, double tol);

}  // namespace xstiff
