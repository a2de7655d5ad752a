// The map and drop rewrites of `xstiff adapt` (mjcf_adapt.h), one function per construct.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <filesystem>
#include <string>

#include "adapt/attribute_rules.h"
#include "adapt/mjcf_tree.h"
#include "record/csv_writer.h"

namespace xstiff {

using tinyxml2::XMLElement;
namespace fs = std::filesystem;

void MapIntegrator(MjcfTree& tree) {
  XMLElement* option = tree.Section("option", false);
  const char* integrator = option ? option->Attribute("integrator") : nullptr;
  if (!integrator || std::strcmp(integrator, "implicitfast") != 0) return;
  option->SetAttribute("integrator", "implicit");
  tree.Record(option, "map",
              "integrator implicitfast -> implicit (2.2.2's implicit also differentiates the Coriolis terms that "
              "implicitfast skips; an xstiff scenario sets its own integrator anyway, RK4 by default)");
}

// 2.2.2 has meshdir and texturedir; 3.x's assetdir sets both
void MapAssetDir(MjcfTree& tree) {
  XMLElement* compiler = tree.Section("compiler", false);
  const char* assetdir = compiler ? compiler->Attribute("assetdir") : nullptr;
  if (!assetdir) return;
  const std::string dir = assetdir;
  compiler->DeleteAttribute("assetdir");
  for (const char* key : {"meshdir", "texturedir"}) {
    if (!compiler->Attribute(key)) compiler->SetAttribute(key, dir.c_str());
  }
  tree.Record(compiler, "map", "assetdir=\"" + dir + "\" -> meshdir and texturedir");
}

// MuJoCo 3.x infers `limited` from a given range (autolimits defaults to true); 2.2.2 has the
// same compiler option but defaults it to false and refuses a range without `limited`.
void MakeAutolimitsExplicit(MjcfTree& tree) {
  XMLElement* compiler = tree.Section("compiler", true);
  if (compiler->Attribute("autolimits")) return;
  compiler->SetAttribute("autolimits", "true");
  tree.Record(compiler, "map", "autolimits=\"true\" made explicit (the MuJoCo 3.x default; 2.2.2 defaults to false)");
}

// MuJoCo, 2.2.2 and 3.x alike, reads a file's angles (hinge ranges, refs and springrefs, euler,
// axisangle) in degrees unless <compiler angle="radian">; keyframes and the compiled model are in
// radians either way. The adapted file reads them as the input does, and states the unit. A file
// without the setting whose hinge ranges all lie within ±2π, not as whole numbers, was most
// likely written in radians for a world that sets them (robosuite's robot files: Jaco's
// "0.820305 5.46288"): said so, nothing changed, because only the author knows.
void MakeAngleUnitExplicit(MjcfTree& tree) {
  for (XMLElement* c = tree.root()->FirstChildElement("compiler"); c; c = c->NextSiblingElement("compiler")) {
    if (c->Attribute("angle")) return;  // the author's choice, whatever it is
  }
  XMLElement* compiler = tree.Section("compiler", true);
  compiler->SetAttribute("angle", "degree");
  tree.Record(compiler, "map",
              "angle=\"degree\" made explicit: the file sets no unit, and MuJoCo (2.2.2 and 3.x) then reads its "
              "angles in degrees");
  const XMLElement* first = nullptr;
  double largest = 0;
  bool fractional = false;
  for (XMLElement* e : AllElements(tree.root())) {
    const char* range = std::strcmp(e->Name(), "joint") == 0 ? e->Attribute("range") : nullptr;
    const char* type = range ? tree.Effective(e, "type") : nullptr;
    if (!range || (type && std::strcmp(type, "hinge") != 0)) continue;
    std::istringstream in(range);
    for (double v; in >> v;) {
      largest = std::max(largest, std::fabs(v));
      fractional = fractional || v != std::floor(v);
    }
    if (!first) first = e;
  }
  if (!first || !fractional || largest > 2 * 3.14159265358979 * (1 + 1e-4)) return;
  tree.Record(first, "warn",
              "every hinge range lies within +-2 pi (the largest is " + FormatDouble(largest) +
                  "): they look like radians, but without <compiler angle=\"radian\"> MuJoCo reads them in degrees (" +
                  FormatDouble(largest) + " deg = " + FormatDouble(largest * 3.14159265358979 / 180) +
                  " rad). robosuite's robot files are written for a world that sets radians; if this one is, add "
                  "<compiler angle=\"radian\"/> to it and adapt again");
}

namespace {

double NumberOr(const char* text, double fallback) { return text ? std::strtod(text, nullptr) : fallback; }

bool HasKv(const MjcfTree& tree, const XMLElement* e) {
  if (e->Attribute("kv")) return true;
  for (const XMLElement* d : tree.DefaultChain(tree.ClassOf(e), "position")) {
    if (d->Attribute("kv")) return true;
  }
  return false;
}

}  // namespace

// 3.x's <position kp kv> is the force law gain·ctrl + bias·(1, q, q̇) with gainprm = kp and
// biasprm = (0, −kp, −kv); 2.2.2 writes exactly that as a general actuator. Instances get
// explicit gains (kp and kv resolved through their default classes; 3.x defaults kp = 1,
// kv = 0), and default-class <position>s with kv become <general> without the gains.
void MapPositionServos(MjcfTree& tree) {
  XMLElement* actuators = tree.Section("actuator", false);
  std::vector<XMLElement*> instances;
  for (XMLElement* e : AllElements(actuators)) {
    if (std::strcmp(e->Name(), "position") == 0 && HasKv(tree, e)) instances.push_back(e);
  }
  for (XMLElement* e : instances) {
    const double kp = NumberOr(tree.Effective(e, "kp"), 1);
    const double kv = NumberOr(tree.Effective(e, "kv"), 0);
    tree.Record(e, "map", "position servo kp=" + FormatDouble(kp) + " kv=" + FormatDouble(kv) +
                              " -> general, gainprm=kp, biasprm=(0, -kp, -kv): the same force law");
    e->SetName("general");
    e->DeleteAttribute("kp");
    e->DeleteAttribute("kv");
    e->SetAttribute("gaintype", "fixed");
    e->SetAttribute("biastype", "affine");
    e->SetAttribute("gainprm", FormatDouble(kp).c_str());
    e->SetAttribute("biasprm", ("0 " + FormatDouble(-kp) + " " + FormatDouble(-kv)).c_str());
  }
  std::vector<XMLElement*> defaults;
  for (XMLElement* d = tree.root()->FirstChildElement("default"); d; d = d->NextSiblingElement("default")) {
    for (XMLElement* e : AllElements(d)) {
      if (std::strcmp(e->Name(), "position") == 0 && e->Attribute("kv")) defaults.push_back(e);
    }
  }
  for (XMLElement* e : defaults) {
    tree.Record(e, "map", "default position servo -> general (its instances carry their gains)");
    e->SetName("general");
    e->DeleteAttribute("kp");
    e->DeleteAttribute("kv");
  }
}

void ApplyAttributeRules(MjcfTree& tree) {
  for (XMLElement* e : AllElements(tree.root())) {
    // an element of its own (3.x only): dropped whole or refused
    if (const AttributeRule* rule = FindAttributeRule(e->Name(), "")) {
      if (rule->action == RuleAction::kRefuse) tree.Refuse(e, rule->reason);
    }
    std::vector<std::string> drop;
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      const AttributeRule* rule = FindAttributeRule(e->Name(), a->Name());
      if (!rule) continue;
      if (rule->action == RuleAction::kRefuse) tree.Refuse(e, std::string(a->Name()) + ": " + rule->reason);
      drop.push_back(a->Name());
    }
    for (const std::string& name : drop) {
      e->DeleteAttribute(name.c_str());
      tree.Record(e, "drop", name + ": " + FindAttributeRule(e->Name(), name)->reason);
    }
  }
  // dropped elements go after the walk, which holds pointers into the tree; in reverse document
  // order, so a dropped element inside another is deleted before its parent
  std::vector<XMLElement*> dropped;
  for (XMLElement* e : AllElements(tree.root())) {
    const AttributeRule* rule = FindAttributeRule(e->Name(), "");
    if (rule && rule->action == RuleAction::kDrop && e != tree.root()) dropped.push_back(e);
  }
  for (auto it = dropped.rbegin(); it != dropped.rend(); ++it) {
    tree.Record(*it, "drop", std::string("element: ") + FindAttributeRule((*it)->Name(), "")->reason);
    (*it)->Parent()->DeleteChild(*it);
  }
}

// Mesh and texture folders are relative to the model file; the adapted file may sit elsewhere.
void RelocateAssetDirs(MjcfTree& tree, const std::string& in_dir, const std::string& out_dir) {
  if (fs::weakly_canonical(in_dir) == fs::weakly_canonical(out_dir)) return;
  bool has_files = false;
  for (XMLElement* e : AllElements(tree.Section("asset", false))) has_files = has_files || e->Attribute("file");
  if (!has_files) return;
  XMLElement* compiler = tree.Section("compiler", true);
  for (const char* key : {"meshdir", "texturedir"}) {
    const char* given = compiler->Attribute(key);
    if (given && fs::path(given).is_absolute()) continue;
    const fs::path target = fs::weakly_canonical(fs::path(in_dir) / (given ? given : ""));
    const std::string relative = fs::relative(target, fs::weakly_canonical(out_dir)).string();
    compiler->SetAttribute(key, relative.empty() ? "." : relative.c_str());
    tree.Record(compiler, "map", std::string(key) + "=\"" + relative + "\": the asset folder seen from the adapted file");
  }
}

}  // namespace xstiff
