#include "adapt/mjcf_adapt.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <regex>
#include <sstream>

#include "adapt/adapt_inputs.h"
#include "adapt/mjcf_tree.h"
#include "common/errors.h"
#include "model/mjcf_files.h"
#include "model/model.h"

namespace xstiff {

using tinyxml2::XMLElement;
namespace fs = std::filesystem;

namespace {

constexpr int kMaxIncludes = 64;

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
// kMaxIncludes. Each included file is read as the model file is (AdaptInputs).
void InlineIncludes(MjcfTree& tree, AdaptInputs& inputs, XMLElement* parent, const std::string& dir, int& count) {
  for (XMLElement* e = parent->FirstChildElement(); e;) {
    if (std::strcmp(e->Name(), "include") != 0) {
      InlineIncludes(tree, inputs, e, dir, count);
      e = e->NextSiblingElement();
      continue;
    }
    const char* file = e->Attribute("file");
    if (!file) tree.Refuse(e, "an <include> without file=");
    if (++count > kMaxIncludes) tree.Refuse(e, "more than 64 included files (does a file include itself?)");
    const std::string path = (fs::path(dir) / file).string();
    std::string text;
    try {
      text = inputs.ReadXml(path, "included file");
    } catch (const InputError& error) {
      throw InputError(tree.Origin(e) + ": " + Describe(e) + ": " + error.what());
    }
    tinyxml2::XMLDocument included;
    Parse(included, text, path);
    XMLElement* last = e;
    for (const XMLElement* c = included.RootElement()->FirstChildElement(); c; c = c->NextSiblingElement()) {
      last = parent->InsertAfterChild(last, c->DeepClone(&tree.doc()))->ToElement();
      tree.NoteInlined(last, c, file);  // named as the include names it: messages and the header stay portable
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
    if (tag == e->Name() && (attribute.empty() || e->Attribute(attribute.c_str()))) return tree.Origin(e);
  }
  return tree.path();
}

// The element of the tree that MuJoCo's message names by its line: line 67 of the
// adapted text, found by parsing that text again (same elements, same order); nullptr if the
// message names no line.
const XMLElement* ElementOfMessage(MjcfTree& tree, const std::string& xml, const std::string& message) {
  std::smatch match;
  // the schema's "Element 'geom', line 67" and the compiler's "Object name = , id = 0, line = 67"
  if (!std::regex_search(message, match, std::regex(R"((?:Element '[^']*', line |, line = )(\d+))"))) return nullptr;
  const int line = std::stoi(match[1].str());
  tinyxml2::XMLDocument printed;
  if (printed.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) return nullptr;
  const std::vector<XMLElement*> seen = AllElements(printed.RootElement());
  const std::vector<XMLElement*> ours = AllElements(tree.root());
  if (seen.size() != ours.size()) return nullptr;
  for (size_t i = 0; i < seen.size(); ++i) {
    if (seen[i]->GetLineNum() == line) return ours[i];
  }
  return nullptr;
}

// MuJoCo's message about the adapted text, said of the element it concerns: one adapt added
// is adapt's fault (RunError: nothing in the user's file to fix), one adapt rewrote is said
// so, one of the input is located in the input's file.
[[noreturn]] void RefuseCompile(MjcfTree& tree, const std::string& xml, const std::string& message, bool no_meshes) {
  const std::string& in_path = tree.path();
  const std::string mujoco = " (MuJoCo, counting lines of the adapted text: " + message + ")";
  const XMLElement* e = ElementOfMessage(tree, xml, message);
  if (e && tree.AddedBy(e)) {
    throw RunError(in_path + ": " + Describe(e) + ", " + *tree.AddedBy(e) +
                   ", does not load in MuJoCo 2.2.2: the fault is xstiff adapt's, not the model's; please report it" +
                   mujoco);
  }
  std::smatch match;
  if (std::regex_search(message, match, std::regex(R"(unrecognized (attribute|element): '([^']+)'[\s\S]*Element '([^']+)')"))) {
    const bool attribute = match[1].str() == "attribute";
    const std::string where = e ? tree.Origin(e)
                              : attribute ? InputLine(tree, match[3].str(), match[2].str())
                                          : InputLine(tree, match[2].str(), "");
    throw InputError(where + ": <" + match[3].str() + "> " + match[1].str() + " '" + match[2].str() +
                     "': MuJoCo 2.2.2 does not know it and xstiff adapt has no rule to map it (MuJoCo: " + message + ")");
  }
  if (e && tree.Rewritten(e)) {
    throw InputError(tree.Origin(e) + ": " + Describe(e) +
                     ", as xstiff adapt rewrote it (see the changes listed for it), does not load in MuJoCo 2.2.2" + mujoco);
  }
  if (!no_meshes && std::regex_search(message, std::regex("(STL|OBJ|MSH|mesh|PNG|texture)[^\\n]*(file|open|parse)",
                                                          std::regex::icase))) {
    throw InputError(in_path + ": the adapted model needs its mesh or texture files (MuJoCo: " + message +
                     "); put them where the model's meshdir says, or use --no-meshes");
  }
  throw InputError((e ? tree.Origin(e) + ": " + Describe(e) : in_path) +
                   ": the adapted model does not load in MuJoCo 2.2.2" + mujoco);
}

// MuJoCo 2.2.2 compiles the text as if it were a file in `dir` (where it will be written: its
// asset folders are relative to that). The files it brings in (meshes, textures) are read
// through the safe reader, as `run` reads them, and none may be the output.
void CheckCompiles(const std::string& xml, MjcfTree& tree, AdaptInputs& inputs, const std::string& dir,
                   const AdaptOptions& options) {
  const std::string& in_path = tree.path();
  const std::string name = (fs::path(dir) / "xstiff_adapt_candidate.xml").string();
  // "…/xstiff_adapt_candidate.xml:12:5" is a place in the adapted text: the message names the input instead
  auto said_of_input = [&](std::string text) {
    const std::string input = in_path + " (as adapted)";
    for (size_t at, from = 0; (at = text.find(name, from)) != std::string::npos; from = at + input.size()) {
      size_t end = at + name.size();
      for (int field = 0; field < 2 && end < text.size() && text[end] == ':' && end + 1 < text.size() &&
                          std::isdigit(static_cast<unsigned char>(text[end + 1]));
           ++field) {
        for (++end; end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]));) ++end;
      }
      text.replace(at, end - at, input);
    }
    return text;
  };
  std::vector<MjcfFile> files;
  try {
    files = ReadMjcfFilesOf(name, xml);
  } catch (const InputError& error) {
    const std::string why = said_of_input(error.what());
    if (options.no_meshes) throw InputError(why);
    throw InputError(why + "; the adapted model needs its mesh and texture files: put them where the model's "
                           "meshdir says, or use --no-meshes");
  }
  for (const MjcfFile& f : files) {
    if (!f.xml) inputs.Remember(f.path);
  }
  inputs.RefuseAsOutput(options.out_path);
  std::string message;
  ModelPtr m;
  try {
    m = CompileModelFilesOrExplain(name, files, message);
  } catch (const InputError& error) {  // a value that is not finite once compiled
    throw InputError(said_of_input(error.what()));
  }
  if (!m) RefuseCompile(tree, xml, message, options.no_meshes);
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
  AdaptInputs inputs;
  tinyxml2::XMLDocument doc;
  Parse(doc, inputs.ReadXml(in_path, "model file"), in_path);
  MjcfTree tree(doc, in_path);
  const std::string in_dir = fs::absolute(in_path).parent_path().string();
  int includes = 0;
  InlineIncludes(tree, inputs, tree.root(), in_dir, includes);
  // refused before any work: the output is one of the files read (an included part, say)
  inputs.RefuseAsOutput(options.out_path);

  MapIntegrator(tree);
  MapAssetDir(tree);
  MakeAutolimitsExplicit(tree);
  MakeAngleUnitExplicit(tree);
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
  CheckCompiles(out.xml, tree, inputs, out_dir, options);
  return out;
}

}  // namespace xstiff
