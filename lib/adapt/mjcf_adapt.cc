#include "adapt/mjcf_adapt.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <memory>
#include <regex>
#include <sstream>

#include "adapt/mjcf_tree.h"
#include "common/errors.h"
#include "common/input_file.h"

namespace xstiff {

using tinyxml2::XMLElement;
namespace fs = std::filesystem;

namespace {

constexpr std::uintmax_t kMaxBytes = 16 << 20;  // an arm's MJCF is tens of kB; more is a wrong file
constexpr int kMaxIncludes = 64;

// through the safe reader: never a FIFO or device, the limit enforced while reading
std::string ReadModelText(const std::string& path) {
  return ReadInputFile({path, "model file", kMaxBytes, InputContent::kText});
}

void Parse(tinyxml2::XMLDocument& doc, const std::string& text, const std::string& path) {
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw InputError(path + ":" + std::to_string(doc.ErrorLineNum()) + ": XML error: " + doc.ErrorStr());
  }
  if (!doc.RootElement() || std::strcmp(doc.RootElement()->Name(), "mujoco") != 0) {
    throw InputError(path + ": expected an MJCF file (root element <mujoco>)");
  }
}

// <include file=…> replaced by the included file's elements (paths relative to the main
// model's folder, as MuJoCo resolves them): the adapted file stands alone. The copies are
// walked like the rest, so includes inside included files are inlined too; a cycle ends at
// kMaxIncludes.
void InlineIncludes(MjcfTree& tree, XMLElement* parent, const std::string& dir, int& count) {
  for (XMLElement* e = parent->FirstChildElement(); e;) {
    if (std::strcmp(e->Name(), "include") != 0) {
      InlineIncludes(tree, e, dir, count);
      e = e->NextSiblingElement();
      continue;
    }
    const char* file = e->Attribute("file");
    if (!file) tree.Refuse(e, "an <include> without file=");
    if (++count > kMaxIncludes) tree.Refuse(e, "more than 64 included files (does a file include itself?)");
    const std::string path = (fs::path(dir) / file).string();
    tinyxml2::XMLDocument included;
    Parse(included, ReadModelText(path), path);
    XMLElement* last = e;
    for (const XMLElement* c = included.RootElement()->FirstChildElement(); c; c = c->NextSiblingElement()) {
      last = parent->InsertAfterChild(last, c->DeepClone(&tree.doc()))->ToElement();
    }
    tree.Record(e, "inline", std::string("the elements of ") + file);
    XMLElement* first = e->NextSiblingElement();  // the first copy (or what followed the include)
    parent->DeleteChild(e);
    e = first;
  }
}

// "in.xml:12" for the first element named `tag` (with `attribute`, unless empty) in the input:
// MuJoCo's own line numbers count the adapted text, not the file the user has
std::string InputLine(MjcfTree& tree, const std::string& tag, const std::string& attribute) {
  for (const XMLElement* e : AllElements(tree.root())) {
    if (tag == e->Name() && (attribute.empty() || e->Attribute(attribute.c_str())) && e->GetLineNum() > 0) {
      return tree.path() + ":" + std::to_string(e->GetLineNum());
    }
  }
  return tree.path();
}

// MuJoCo 2.2.2 compiles the text as if it were a file in `dir` (where it will be written: its
// asset folders are relative to that)
void CheckCompiles(const std::string& xml, MjcfTree& tree, const std::string& dir, bool no_meshes) {
  const std::string& in_path = tree.path();
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const std::string name = (fs::path(dir) / "xstiff_adapt_candidate.xml").string();
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(xml.size())) != 0) {
    throw RunError("adapt: cannot hold the adapted model in memory");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name.c_str())], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name.c_str(), vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m) {
    mj_deleteModel(m);
    return;
  }
  std::string message = error;
  std::smatch match;
  if (std::regex_search(message, match, std::regex(R"(unrecognized (attribute|element): '([^']+)'[\s\S]*Element '([^']+)')"))) {
    const bool attribute = match[1].str() == "attribute";
    const std::string where =
        attribute ? InputLine(tree, match[3].str(), match[2].str()) : InputLine(tree, match[2].str(), "");
    throw InputError(where + ": <" + match[3].str() + "> " + match[1].str() + " '" + match[2].str() +
                     "': MuJoCo 2.2.2 does not know it and xstiff adapt has no rule to map it (MuJoCo: " + message + ")");
  }
  if (!no_meshes && std::regex_search(message, std::regex("(STL|OBJ|MSH|mesh|PNG|texture)[^\\n]*(file|open|parse)",
                                                          std::regex::icase))) {
    throw InputError(in_path + ": the adapted model needs its mesh or texture files (MuJoCo: " + message +
                     "); put them where the model's meshdir says, or use --no-meshes");
  }
  throw InputError(in_path + ": the adapted model does not load in MuJoCo 2.2.2: " + message);
}

std::string HeaderComment(const std::string& in_path, const std::vector<AdaptChange>& changes, bool no_meshes) {
  std::ostringstream out;
  out << "\n  Adapted for MuJoCo 2.2.2 by xstiff adapt" << (no_meshes ? ", without meshes," : "") << " from "
      << fs::path(in_path).filename().string() << ". Changes (input line: element: action: what):\n";
  for (const AdaptChange& c : changes) out << "    " << DescribeChange("", c) << "\n";
  out << "  ";
  std::string text = out.str();
  // "--" may not appear inside an XML comment
  for (size_t at; (at = text.find("--")) != std::string::npos;) text.replace(at, 2, "- -");
  return text;
}

}  // namespace

std::string DescribeChange(const std::string& in_path, const AdaptChange& c) {
  std::string where = in_path.empty() ? "" : in_path + ":";
  where += c.line > 0 ? std::to_string(c.line) + ": " : (in_path.empty() ? "" : " ");
  return where + (c.element.empty() ? "" : c.element + ": ") + c.action + ": " + c.what;
}

AdaptedModel AdaptMjcf(const std::string& in_path, const AdaptOptions& options) {
  tinyxml2::XMLDocument doc;
  Parse(doc, ReadModelText(in_path), in_path);
  MjcfTree tree(doc, in_path);
  const std::string in_dir = fs::absolute(in_path).parent_path().string();
  int includes = 0;
  InlineIncludes(tree, tree.root(), in_dir, includes);

  MapIntegrator(tree);
  MapAssetDir(tree);
  MakeAutolimitsExplicit(tree);
  ApplyAttributeRules(tree);  // first: its messages name the elements as the input spells them
  MapPositionServos(tree);
  if (options.no_meshes) {
    RemoveMeshes(tree);
  } else if (!options.out_path.empty()) {
    RelocateAssetDirs(tree, in_dir, fs::absolute(options.out_path).parent_path().string());
  }

  AdaptedModel out;
  out.changes = tree.changes();
  std::stable_sort(out.changes.begin(), out.changes.end(),
                   [](const AdaptChange& a, const AdaptChange& b) { return a.line < b.line; });
  // the header goes after an <?xml ...?> declaration, which must stay the document's first node
  tinyxml2::XMLComment* header = doc.NewComment(HeaderComment(in_path, out.changes, options.no_meshes).c_str());
  if (doc.FirstChild() && doc.FirstChild()->ToDeclaration()) {
    doc.InsertAfterChild(doc.FirstChild(), header);
  } else {
    doc.InsertFirstChild(header);
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  out.xml = printer.CStr();
  // what is compiled is exactly what is returned (and written)
  const std::string out_dir =
      options.out_path.empty() ? in_dir : fs::absolute(options.out_path).parent_path().string();
  CheckCompiles(out.xml, tree, out_dir, options.no_meshes);
  return out;
}

}  // namespace xstiff
