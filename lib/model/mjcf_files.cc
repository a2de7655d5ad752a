#include "model/mjcf_files.h"

#include <cctype>
#include <map>
#include <set>
#include <sstream>

#include "common/errors.h"
#include "common/input_file.h"
#include "model/mjcf_budget.h"
#include "model/xml_scan.h"

namespace xstiff {
namespace {

bool StartsWithSeparator(const std::string& s) { return !s.empty() && (s[0] == '/' || s[0] == '\\'); }

std::string FolderOf(const std::string& path) {
  const size_t slash = path.find_last_of("/\\");
  return slash == std::string::npos ? "" : path.substr(0, slash + 1);
}

// "FILE:LINE:COLUMN: ELEMENT ATTRIBUTE='VALUE'"
std::string Reference(const std::string& file, const XmlElement& e, const XmlAttribute& a) {
  return file + ":" + std::to_string(a.line) + ":" + std::to_string(a.column) + ": " + e.name + " " + a.name +
         "='" + a.value + "'";
}

// A file attribute of an asset element, resolved once the compiler settings are known.
struct AssetReference {
  std::string element;  // lower case: mesh, hfield, skin, texture
  std::string value;
  std::string reference;
};

bool IsAssetElement(const std::string& name) {
  for (const char* asset : {"mesh", "hfield", "skin", "texture"}) {
    if (EqualsIgnoringCase(name, asset)) return true;
  }
  return false;
}

struct CompilerSettings {
  std::string meshdir, texturedir;
  bool strippath = false;
};

class ModelWalk {
 public:
  explicit ModelWalk(const std::string& model_path) : model_folder_(FolderOf(model_path)) {}

  // `bytes`: the model file's content when it is held in memory (not read); null: read it
  void Model(const std::string& path, const std::string* bytes) {
    included_.insert(path);
    Xml(path, "", "model file", bytes);
  }

  std::vector<MjcfFile> Finish() {
    for (const AssetReference& asset : assets_) {
      std::string name = asset.value;
      if (compiler_.strippath) name = FileNameOf(name);
      const std::string& dir = asset.element == "texture" ? compiler_.texturedir : compiler_.meshdir;
      std::string path;
      if (StartsWithSeparator(name)) {
        path = name;
      } else {
        std::string folder = dir;
        if (!folder.empty() && folder.back() != '/' && folder.back() != '\\') folder += '/';
        path = (StartsWithSeparator(folder) ? "" : model_folder_) + folder + name;
      }
      if (read_.count(path)) continue;  // two meshes of one file: read once
      const std::string bytes =
          Read(path, asset.reference, asset.element + " file", kMaxMjcfAssetBytes, InputContent::kBinary, false);
      CheckPngSize(bytes, asset.reference, path);  // textures and height fields
    }
    return std::move(files_);
  }

 private:
  void Xml(const std::string& path, const std::string& reference, const std::string& what,
           const std::string* given = nullptr) {
    const std::string bytes =
        given ? Held(path, *given) : Read(path, reference, what, kMaxMjcfXmlBytes, InputContent::kText, true);
    // in document order: an include is expanded where it stands, so a later <compiler> wins
    ScanXml(bytes, path, [&](const XmlElement& e) {
      budget_.Count(e, path);
      if (EqualsIgnoringCase(e.name, "include")) {
        Include(path, e);
      } else if (EqualsIgnoringCase(e.name, "compiler")) {
        for (const XmlAttribute& a : e.attributes) {
          if (a.name == "meshdir") compiler_.meshdir = a.value;
          if (a.name == "texturedir") compiler_.texturedir = a.value;
          if (a.name == "strippath") compiler_.strippath = a.value == "true";
        }
      } else if (IsAssetElement(e.name)) {
        std::string element = e.name;
        for (char& c : element) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        for (const XmlAttribute& a : e.attributes) {
          // file, and the six faces of a cube texture: fileright, fileleft, ...
          if (a.name.compare(0, 4, "file") == 0) assets_.push_back({element, a.value, Reference(path, e, a)});
        }
      }
    });
  }

  void Include(const std::string& from, const XmlElement& e) {
    for (const XmlAttribute& a : e.attributes) {
      if (a.name != "file") continue;
      const std::string reference = Reference(from, e, a);
      const std::string path = model_folder_ + a.value;  // MuJoCo 2.2.2: always from the model's folder
      if (!included_.insert(path).second) {
        throw InputError(reference + ": " + path + " is already included (MuJoCo includes each file once)");
      }
      Xml(path, reference, "included file");
    }
  }

  // The model file's bytes held in memory, kept as if read (the size limit of a model file applies)
  std::string Held(const std::string& path, const std::string& bytes) {
    if (bytes.size() > kMaxMjcfXmlBytes) {
      throw InputError(path + ": the model is " + ByteSize(bytes.size()) + "; the limit is " + ByteSize(kMaxMjcfXmlBytes));
    }
    ++count_;
    total_bytes_ += bytes.size();
    read_.insert(path);
    files_.push_back({path, bytes, true, ""});
    return bytes;
  }

  // Reads one file within the limits; InputError prefixed with the reference that named it.
  std::string Read(const std::string& path, const std::string& reference, const std::string& what,
                   std::size_t max_bytes, InputContent content, bool xml) {
    const std::string where = reference.empty() ? "" : reference + ": ";
    if (++count_ > kMaxMjcfFiles) {
      throw InputError(where + "the model brings in more than " + std::to_string(kMaxMjcfFiles) + " files");
    }
    std::string bytes;
    try {
      bytes = ReadInputFile({path, what, max_bytes, content});
    } catch (const InputError& e) {
      throw InputError(where + e.what());
    }
    if (bytes.empty()) throw InputError(where + path + ": the " + what + " is empty");
    total_bytes_ += bytes.size();
    if (total_bytes_ > kMaxMjcfTotalBytes) {
      throw InputError(where + "the model's files add up to more than " + ByteSize(kMaxMjcfTotalBytes));
    }
    read_.insert(path);
    files_.push_back({path, bytes, xml, reference});
    return bytes;
  }

  std::string model_folder_;
  CompilerSettings compiler_;
  MjcfBudget budget_;
  std::vector<AssetReference> assets_;
  std::set<std::string> included_;  // include paths as MuJoCo compares them: by string
  std::set<std::string> read_;
  std::vector<MjcfFile> files_;
  int count_ = 0;
  std::size_t total_bytes_ = 0;
};

}  // namespace

std::string FileNameOf(const std::string& path) {
  const size_t slash = path.find_last_of("/\\");
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::vector<MjcfFile> ReadMjcfFiles(const std::string& model_path) {
  ModelWalk walk(model_path);
  walk.Model(model_path, nullptr);
  return walk.Finish();
}

std::vector<MjcfFile> ReadMjcfFilesOf(const std::string& model_path, const std::string& model_bytes) {
  ModelWalk walk(model_path);
  walk.Model(model_path, &model_bytes);
  return walk.Finish();
}

std::vector<std::string> ObjMaterialLibraries(const std::string& obj_bytes) {
  std::vector<std::string> names;
  std::istringstream in(obj_bytes);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string keyword, name;
    if (!(words >> keyword) || keyword != "mtllib") continue;
    while (words >> name) names.push_back(name);
  }
  return names;
}

}  // namespace xstiff
