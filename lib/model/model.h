// Model access: loading MJCF with MuJoCo's message on failure, owning pointers, and the map
// from joint names to qpos/dof addresses that scenarios and stiffness laws work on.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

namespace xstiff {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Loads an MJCF file; throws InputError naming the file and MuJoCo's message.
ModelPtr LoadModel(const std::string& path);

// Loads an MJCF document held in memory (tests use inline models).
ModelPtr LoadModelFromString(const std::string& xml);

DataPtr MakeData(const mjModel* m);

// One scalar (hinge or slide) joint: the unit the stiffness laws act on.
struct ScalarJoint {
  std::string name;
  int id = -1;        // joint id
  int qpos_adr = -1;  // address in qpos
  int dof_adr = -1;   // address in qvel / qfrc
};

// All joints of the model in model order; throws InputError if a joint is not scalar
// (free or ball joints have no scalar stiffness).
std::vector<ScalarJoint> ScalarJoints(const mjModel* m);

// The joints named, in the order given; throws InputError for a name not in the model,
// listing the model's joints.
std::vector<ScalarJoint> SelectJoints(const mjModel* m, const std::vector<std::string>& names);

// Site id by name or InputError listing the model's sites.
int RequireSite(const mjModel* m, const std::string& name);

}  // namespace xstiff
