#include "model/model.h"

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <sstream>
#include <cstring>
#include <atomic>
#include <map>
#include <mutex>

#include "common/errors.h"
#include "common/input_file.h"
#include "common/mujoco_handlers.h"
#include "model/mjcf_files.h"
#include "model/model_validation.h"
#include "model/xml_scan.h"

namespace xstiff {
namespace {

std::atomic<long> loads{0}, compiles{0};  // ModelLoadCounts()

std::string JoinNames(const mjModel* m, int type, int count) {
  std::string out;
  for (int i = 0; i < count; ++i) {
    const char* name = mj_id2name(m, type, i);
    if (!out.empty()) out += ", ";
    out += name ? name : ("#" + std::to_string(i));
  }
  return out.empty() ? "(none)" : out;
}

// Where the XML holds a NaN number: the first attribute, other than a name, with a token that
// reads as NaN, as "FILE:LINE:COLUMN: ELEMENT ATTRIBUTE='VALUE'".
std::string NaNAttribute(const std::vector<MjcfFile>& files) {
  static const char* const kNames[] = {"name", "class", "childclass", "joint", "body", "site", "geom", "mesh",
                                       "material", "texture", "hfield", "tendon", "target", "objname"};
  for (const MjcfFile& f : files) {
    if (!f.xml) continue;
    for (const XmlElement& e : ScanXmlElements(f.bytes, f.path, {})) {
      for (const XmlAttribute& a : e.attributes) {
        if (std::find(std::begin(kNames), std::end(kNames), a.name) != std::end(kNames)) continue;
        std::istringstream tokens(a.value);
        for (std::string token; tokens >> token;) {
          char* end = nullptr;
          const double v = std::strtod(token.c_str(), &end);
          if (*end == '\0' && std::isnan(v)) {
            return f.path + ":" + std::to_string(a.line) + ":" + std::to_string(a.column) + ": " + e.name + " " +
                   a.name + "='" + a.value + "'";
          }
        }
      }
    }
  }
  return "";
}

[[noreturn]] void RefuseNaNInXml(const std::string& path, const std::vector<MjcfFile>& files) {
  const std::string where = NaNAttribute(files);
  throw InputError((where.empty() ? path : where) +
                   ": a NaN number; xstiff needs finite model values (MuJoCo would take a NaN in the first "
                   "slot of a vector as 'not given')");
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// MuJoCo's OBJ reader opens the mtllib files of an OBJ it reads from disk, from the OBJ's
// folder: none may be a FIFO or a device. One that cannot be opened is fine (MuJoCo ignores it).
void CheckObjMaterials(const MjcfFile& f) {
  const std::string lower = Lower(f.path);
  if (lower.size() < 4 || lower.compare(lower.size() - 4, 4, ".obj") != 0) return;
  const std::string folder = f.path.substr(0, f.path.size() - FileNameOf(f.path).size());
  for (const std::string& name : ObjMaterialLibraries(f.bytes)) {
    struct stat st {};
    if (::stat((folder + name).c_str(), &st) != 0) continue;
    try {
      ReadInputFile({folder + name, "material file", kMaxMjcfAssetBytes, InputContent::kBinary});
    } catch (const InputError& e) {
      throw InputError(f.reference + ": " + f.path + ": mtllib " + name + ": " + e.what());
    }
  }
}

// MuJoCo 2.2.2's VFS keys a file by its name without folders (and may compare names ignoring
// case), so a file goes in only if no other file the model uses has the same name. One that
// shares its name is opened by MuJoCo itself, after ReadMjcfFiles checked it; an OBJ opened so
// also makes MuJoCo open its mtllib files, which are checked here too.
// `wrapper`: a document beside the model file that includes it and adds elements
// (CompileModelFile); it is compiled instead of the model file, from the same bytes.
// `mujoco_error`: where MuJoCo's own message goes when it rejects the model (nullptr returned);
// without it, that is an InputError.
ModelPtr CompileInMemory(const std::string& path, const std::vector<MjcfFile>& files, const MjcfFile* wrapper = nullptr,
                         std::string* mujoco_error = nullptr) {
  std::map<std::string, std::vector<const MjcfFile*>> by_name;
  for (const MjcfFile& f : files) by_name[Lower(FileNameOf(f.path))].push_back(&f);
  if (wrapper) by_name[Lower(FileNameOf(wrapper->path))].push_back(wrapper);
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  struct VfsDeleter {
    mjVFS* vfs;
    ~VfsDeleter() { mj_deleteVFS(vfs); }
  } deleter{vfs.get()};
  for (const auto& entry : by_name) {
    const std::vector<const MjcfFile*>& same = entry.second;  // clang 14: a lambda cannot capture a structured binding
    const bool one_content = std::all_of(same.begin(), same.end(), [&](const MjcfFile* f) { return f->bytes == same[0]->bytes; });
    if (!one_content) {
      for (const MjcfFile* f : same) CheckObjMaterials(*f);
      continue;
    }
    const MjcfFile& f = *same[0];
    const std::string key = FileNameOf(f.path);
    if (mj_makeEmptyFileVFS(vfs.get(), key.c_str(), static_cast<int>(f.bytes.size())) != 0) {
      throw InputError(path + ": could not hold " + f.path + " in memory for MuJoCo");
    }
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), key.c_str())], f.bytes.data(), f.bytes.size());
  }
  std::array<char, 1000> error{};
  mjModel* m = nullptr;
  MujocoWarningCapture warnings;
  const std::string& compiled = wrapper ? wrapper->path : path;
  try {
    m = mj_loadXML(compiled.c_str(), vfs.get(), error.data(), error.size());
  } catch (const RunError& e) {  // mju_error while loading (common/mujoco_handlers.h): the model's fault
    if (mujoco_error) {
      *mujoco_error = e.what();
      return nullptr;
    }
    throw InputError("MuJoCo rejected model " + path + ": " + e.what());
  }
  ModelPtr model(m);
  if (!m && mujoco_error) {
    *mujoco_error = error.data();
    return nullptr;
  }
  if (!m) throw InputError("MuJoCo rejected model " + path + ": " + error.data());
  // MuJoCo reads a NaN in the first slot of a vector (pos, quat, axis, ...) as "not given" and
  // only warns: the model would compile without the value the user wrote
  for (const std::string& w : warnings.Warnings()) {
    if (w.find("XML contains a 'NaN'") != std::string::npos) RefuseNaNInXml(path, files);
  }
  warnings.Print();
  return model;
}

}  // namespace

ModelPtr CompileModelFiles(const std::string& path, const std::vector<MjcfFile>& files, const std::string& appended) {
  // A compiled model is kept per content: a sweep of 10,000 points loads its model 10,000
  // times (the loader validates every point), and compiling it each time took minutes
  // (fuzz/open_findings). The key is every file's path and bytes, as read by the caller, so an
  // edited file compiles again; a copy (mj_copyModel) is handed out, never the kept model.
  std::string key = path + '\0' + appended;
  for (const MjcfFile& f : files) key += '\0' + f.path + '\0' + std::to_string(f.bytes.size()) + '\0' + f.bytes;
  static std::mutex mutex;
  static std::map<std::string, ModelPtr> compiled;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    auto it = compiled.find(key);
    if (it != compiled.end()) return ModelPtr(mj_copyModel(nullptr, it->second.get()));
  }
  ModelPtr m;
  ++compiles;
  if (appended.empty()) {
    m = CompileInMemory(path, files);
  } else {
    // the wrapper sits (virtually) beside the model file, so the include and the file's own
    // relative asset paths resolve as if the file were compiled directly
    const std::string folder = path.substr(0, path.size() - FileNameOf(path).size());
    const MjcfFile wrapper{folder + "xstiff_wrapper.xml",
                           "<mujoco><include file=\"" + FileNameOf(path) + "\"/>" + appended + "</mujoco>", true, ""};
    m = CompileInMemory(path, files, &wrapper);
  }
  RequireFiniteModel(m.get(), path);
  RequireElasticJoints(m.get(), path);
  const std::lock_guard<std::mutex> lock(mutex);
  if (compiled.size() >= 16) compiled.clear();  // a few models per process; bounded all the same
  compiled.emplace(key, ModelPtr(mj_copyModel(nullptr, m.get())));
  return m;
}

ModelPtr CompileModelFilesOrExplain(const std::string& path, const std::vector<MjcfFile>& files, std::string& error) {
  ModelPtr m = CompileInMemory(path, files, nullptr, &error);
  if (m) RequireFiniteModel(m.get(), path);
  return m;
}

CompiledModel CompileModelFile(const std::string& path, const std::string& appended) {
  ++loads;
  CompiledModel c;
  // every file the model brings in is read here, once, checked and handed to MuJoCo in memory
  c.files = ReadMjcfFiles(path);
  c.model = CompileModelFiles(path, c.files, appended);
  return c;
}

ModelPtr LoadModel(const std::string& path) { return CompileModelFile(path).model; }

ModelLoadCounts CountedModelLoads() { return {loads.load(), compiles.load()}; }

ModelPtr LoadModelFromString(const std::string& xml) {
  // mj_loadXML reads files or a virtual file system; a VFS keeps tests free of temp files
  const std::string name = "inline_model.xml";
  if (xml.empty()) throw InputError("MuJoCo rejected inline model: the document is empty");
  std::vector<MjcfFile> files;
  files.push_back({name, xml, true, ""});
  ModelPtr m = CompileInMemory(name, files);
  RequireFiniteModel(m.get(), "inline model");
  return m;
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

RecordPoint RequireSiteOrBody(const mjModel* m, const std::string& name) {
  const int site = mj_name2id(m, mjOBJ_SITE, name.c_str());
  if (site >= 0) return {mjOBJ_SITE, site};
  const int body = mj_name2id(m, mjOBJ_BODY, name.c_str());
  if (body > 0) return {mjOBJ_XBODY, body};  // body 0 is the world: it never moves
  std::string bodies;
  for (int b = 1; b < m->nbody; ++b) {
    const char* body_name = mj_id2name(m, mjOBJ_BODY, b);
    if (!body_name) continue;  // an unnamed body cannot be named
    bodies += (bodies.empty() ? "" : ", ") + std::string(body_name);
  }
  // the message of RequireSite, then the bodies
  throw InputError("unknown site '" + name + "'; the model's sites are: " + JoinNames(m, mjOBJ_SITE, m->nsite) +
                   "; no body of that name either, its bodies (a body names its frame origin) are: " +
                   (bodies.empty() ? std::string("(none)") : bodies));
}

const mjtNum* RecordPointPosition(const mjData* d, RecordPoint p) {
  return p.type == mjOBJ_SITE ? d->site_xpos + 3 * p.id : d->xpos + 3 * p.id;
}

}  // namespace xstiff
