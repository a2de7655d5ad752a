// Model access: loading MJCF with MuJoCo's message on failure, owning pointers, and the map
// from joint names to qpos/dof addresses that scenarios and stiffness laws work on.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "model/mjcf_files.h"

namespace xstiff {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// A model and the bytes MuJoCo compiled it from: the model file and every file it brings in,
// read once through common/input_file (mjcf_files.h). What `--resume` hashes is these bytes.
struct CompiledModel {
  ModelPtr model;
  std::vector<MjcfFile> files;
};

// Reads the model's files once and compiles them; throws InputError naming the file and
// MuJoCo's message. `appended`: MJCF elements added to the model through a wrapper document
// that includes it (MuJoCo 2.2.2 cannot add to a compiled model), e.g. a throw's motor
// actuators; the files are the model's own either way.
CompiledModel CompileModelFile(const std::string& path, const std::string& appended = "");

// The same from files already read (CompileModelFile's, or ReadMjcfFiles'): no file is read.
ModelPtr CompileModelFiles(const std::string& path, const std::vector<MjcfFile>& files, const std::string& appended = "");

// MuJoCo's compile of files already read and the finite-values check (RequireFiniteModel), no
// more: no joint requirement, nothing kept or counted. nullptr when MuJoCo rejects the model,
// with MuJoCo's own message in `error`; InputError for a non-finite value. `xstiff adapt` checks
// the model it writes with it.
ModelPtr CompileModelFilesOrExplain(const std::string& path, const std::vector<MjcfFile>& files, std::string& error);

// CompileModelFile(path).model
ModelPtr LoadModel(const std::string& path);

// Since the process started: `loads`, CompileModelFile calls (each reads the model's files);
// `compiles`, MuJoCo compiles of model files (CompileModelFiles; the rest were copies of a
// model of the same bytes). LoadModelFromString (tests, the figures' empty GL model) is not counted.
// Tests count them: a run of a batch loads its model once.
struct ModelLoadCounts {
  long loads = 0, compiles = 0;
};
ModelLoadCounts CountedModelLoads();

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

// The point `record.site` names (the `ee:x|y|z` columns, a throw's end effector): a site, else a
// body's frame origin (mjData.xpos, the point the body's <body pos=...> places; not its centre
// of mass xipos). A site wins when a site and a body share the name. The world body is no point.
struct RecordPoint {
  mjtObj type = mjOBJ_SITE;  // mjOBJ_SITE or mjOBJ_XBODY (the body's frame, as mj_objectVelocity names it)
  int id = -1;               // site or body id
};

// The site, else the body, named; InputError listing the model's sites and bodies.
RecordPoint RequireSiteOrBody(const mjModel* m, const std::string& name);

// The point's world position in d (position stage computed): site_xpos or xpos, (3).
const mjtNum* RecordPointPosition(const mjData* d, RecordPoint p);

}  // namespace xstiff
