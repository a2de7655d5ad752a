#include "adapt/adapt_inputs.h"

#include <sys/stat.h>

#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

#include "common/errors.h"
#include "common/input_file.h"
#include "model/mjcf_files.h"
#include "model/xml_scan.h"

namespace xstiff {
namespace {

// Attributes that hold names, file names or words, never numbers: a body named "inf" is fine.
bool NamesSomething(const std::string& element, const std::string& attribute) {
  static const std::set<std::string> kNames = {
      "name",     "class",    "childclass", "joint",   "joint1",  "joint2",   "jointinparent", "body",  "body1",
      "body2",    "site",     "site1",      "site2",   "geom",    "geom1",    "geom2",         "mesh",  "material",
      "texture",  "hfield",   "skin",       "tendon",  "tendon1", "tendon2",  "actuator",      "target", "objname",
      "objtype",  "refname",  "reftype",    "model",   "prefix",  "meshdir",  "texturedir",    "mode",  "type",
      "file",     "fileright", "fileleft",  "fileup",  "filedown", "filefront", "fileback",    "content_type",
      "slidersite", "cranksite", "sidesite", "instance", "plugin", "user"};
  return element == "text" || kNames.count(attribute) > 0;
}

}  // namespace

std::string NonFiniteNumber(const std::string& xml, const std::string& path) {
  for (const XmlElement& e : ScanXmlElements(xml, path, {})) {
    for (const XmlAttribute& a : e.attributes) {
      if (NamesSomething(e.name, a.name)) continue;
      std::istringstream tokens(a.value);
      for (std::string token; tokens >> token;) {
        char* end = nullptr;
        const double v = std::strtod(token.c_str(), &end);
        if (end != token.c_str() && *end == '\0' && !std::isfinite(v)) {
          return path + ":" + std::to_string(a.line) + ":" + std::to_string(a.column) + ": " + e.name + " " + a.name +
                 "='" + a.value + "'";
        }
      }
    }
  }
  return "";
}

std::string AdaptInputs::ReadXml(const std::string& path, const std::string& what) {
  // the limits of a model's XML files for `run` (model/mjcf_files.h)
  const std::string bytes = ReadInputFile({path, what, kMaxMjcfXmlBytes, InputContent::kText});
  Remember(path);
  // the compile work, bounded before anything is parsed or compiled, where the file says it
  ScanXml(bytes, path, [&](const XmlElement& e) { budget_.Count(e, path); });
  const std::string non_finite = NonFiniteNumber(bytes, path);
  if (!non_finite.empty()) {
    throw InputError(non_finite +
                     ": a number that is not finite (NaN or infinite); MuJoCo 2.2.2 would compile it into a model "
                     "that xstiff run refuses; write a finite value");
  }
  return bytes;
}

void AdaptInputs::Remember(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return;  // the reader already said what was wrong with it
  read_.push_back({st.st_dev, st.st_ino, path, read_.empty() ? "the model file" : "a file the model brings in"});
}

void AdaptInputs::RefuseAsOutput(const std::string& out_path) const {
  struct stat st {};
  if (out_path.empty() || ::stat(out_path.c_str(), &st) != 0) return;  // absent: a new file
  for (const Identity& in : read_) {
    if (in.device == st.st_dev && in.inode == st.st_ino) {
      throw InputError(out_path + ": this is " + in.path + " (the same file on disk), " + in.what +
                       ", which adapt reads; writing the output there would overwrite it: give another output file name");
    }
  }
}

}  // namespace xstiff
