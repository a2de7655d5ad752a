// A virtual-coupling scenario (issue 4, paper §3): the robot's velocity interface, the virtual
// system of Eq. (6)-(7) and the human interactions. Present in Scenario when `virtual:` is.
#pragma once

#include <vector>

#include "scenario/interaction_spec.h"
#include "scenario/robot_spec.h"
#include "scenario/virtual_spec.h"

namespace xstiff {

struct VirtualCouplingSpec {
  RobotSpec robot;
  VirtualSpec virtual_system;
  std::vector<InteractionSpec> interactions;  // in file order
};

}  // namespace xstiff
