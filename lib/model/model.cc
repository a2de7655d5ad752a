#include "model/model.h"

#include <algorithm>
#include <array>
#include <filesystem>

#include "common/errors.h"

namespace xstiff {
namespace {

std::string JoinNames(const mjModel* m, int type, int count) {
  std::string out;
  for (int i = 0; i < count; ++i) {
    const char* name = mj_id2name(m, type, i);
    if (!out.empty()) out += ", ";
    out += name ? name : ("#" + std::to_string(i));
  }
  return out.empty() ? "(none)" : out;
}

}  // namespace

ModelPtr LoadModel(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError("model file not found: " + path);
  if (fs::is_directory(path, ec)) throw InputError("model path is a directory, expected an MJCF file: " + path);
  std::array<char, 1000> error{};
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error.data(), error.size());
  if (!m) throw InputError("MuJoCo rejected model " + path + ": " + error.data());
  return ModelPtr(m);
}

ModelPtr LoadModelFromString(const std::string& xml) {
  // mj_loadXML reads files or a virtual file system; a VFS keeps tests free of temp files.
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const std::string name = "inline_model.xml";
  if (mj_makeEmptyFileVFS(&vfs, name.c_str(), static_cast<int>(xml.size())) != 0) {
    mj_deleteVFS(&vfs);
    throw InputError("could not allocate an in-memory model file");
  }
  const int index = mj_findFileVFS(&vfs, name.c_str());
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs.filedata[index]));
  std::array<char, 1000> error{};
  mjModel* m = mj_loadXML(name.c_str(), &vfs, error.data(), error.size());
  mj_deleteVFS(&vfs);
  if (!m) throw InputError(std::string("MuJoCo rejected inline model: ") + error.data());
  return ModelPtr(m);
}

DataPtr MakeData(const mjModel* m) {
  mjData* d = mj_makeData(m);
  XSTIFF_CHECK(d != nullptr);
  return DataPtr(d);
}

std::vector<ScalarJoint> ScalarJoints(const mjModel* m) {
  std::vector<ScalarJoint> joints;
  for (int j = 0; j < m->njnt; ++j) {
    const char* name = mj_id2name(m, mjOBJ_JOINT, j);
    const std::string label = name ? name : ("#" + std::to_string(j));
    const int type = m->jnt_type[j];
    if (type != mjJNT_HINGE && type != mjJNT_SLIDE) {
      throw InputError("joint '" + label + "' is a free or ball joint; xstiff supports hinge and slide joints only");
    }
    joints.push_back({label, j, m->jnt_qposadr[j], m->jnt_dofadr[j]});
  }
  return joints;
}

std::vector<ScalarJoint> SelectJoints(const mjModel* m, const std::vector<std::string>& names) {
  const std::vector<ScalarJoint> all = ScalarJoints(m);
  std::vector<ScalarJoint> selected;
  for (const std::string& name : names) {
    auto it = std::find_if(all.begin(), all.end(), [&](const ScalarJoint& j) { return j.name == name; });
    if (it == all.end()) {
      throw InputError("unknown joint '" + name + "'; the model's joints are: " + JoinNames(m, mjOBJ_JOINT, m->njnt));
    }
    selected.push_back(*it);
  }
  return selected;
}

int RequireSite(const mjModel* m, const std::string& name) {
  const int id = mj_name2id(m, mjOBJ_SITE, name.c_str());
  if (id < 0) {
    throw InputError("unknown site '" + name + "'; the model's sites are: " + JoinNames(m, mjOBJ_SITE, m->nsite));
  }
  return id;
}

}  // namespace xstiff
