// The parsed MJCF document that `xstiff adapt` rewrites, and what the rewrites share: element
// descriptions for messages, default-class resolution (MuJoCo's <default class> inheritance),
// and the list of changes. Internal to lib/adapt.
#pragma once

#include <tinyxml2.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "adapt/mjcf_adapt.h"

namespace xstiff {

class MjcfTree {
 public:
  MjcfTree(tinyxml2::XMLDocument& doc, std::string path) : doc_(doc), path_(std::move(path)) {}

  tinyxml2::XMLDocument& doc() { return doc_; }
  tinyxml2::XMLElement* root() { return doc_.RootElement(); }
  const std::string& path() const { return path_; }
  std::vector<AdaptChange>& changes() { return changes_; }

  void Record(const tinyxml2::XMLElement* e, const std::string& action, const std::string& what);
  [[noreturn]] void Refuse(const tinyxml2::XMLElement* e, const std::string& what) const;

  // Where an element came from, for messages: "in.xml:12", or "part.xml:3" for an element
  // inlined from an included file; the input's path alone for one without a line.
  std::string Origin(const tinyxml2::XMLElement* e) const;
  // `copy` (and the elements below it) came from `original`'s place in `file` (an include).
  void NoteInlined(const tinyxml2::XMLElement* copy, const tinyxml2::XMLElement* original, const std::string& file);

  // Elements adapt made itself (display geoms, a <compiler>, a <default>): a message about
  // one of them names adapt, not the user's file. `why` says what the element is for.
  tinyxml2::XMLElement* NewElement(const char* name, const std::string& why);
  // The reason an element was made by adapt; nullptr for the input's own elements.
  const std::string* AddedBy(const tinyxml2::XMLElement* e) const;
  // Input elements adapt rewrote (renamed, or attributes set): its "map" changes.
  bool Rewritten(const tinyxml2::XMLElement* e) const { return rewritten_.count(e) > 0; }

  // The first child of root() named `name`, created (as the first child) when `create`.
  tinyxml2::XMLElement* Section(const char* name, bool create);

  // The value an element gets for `attribute`: its own, else from its default class chain
  // (the element's `class`, else the nearest enclosing body's `childclass` for elements in the
  // body tree, else "main"), looking at default elements of the same tag. nullptr if none.
  const char* Effective(const tinyxml2::XMLElement* e, const char* attribute) const;

  // The default elements of `tag` along the class chain of `class_name` up to "main".
  std::vector<tinyxml2::XMLElement*> DefaultChain(const std::string& class_name, const char* tag) const;

  std::string ClassOf(const tinyxml2::XMLElement* e) const;

 private:
  tinyxml2::XMLElement* FindClass(const std::string& name) const;

  tinyxml2::XMLDocument& doc_;
  std::string path_;
  std::vector<AdaptChange> changes_;
  std::map<const tinyxml2::XMLElement*, std::string> origins_;  // inlined elements: "file:line"
  std::map<const tinyxml2::XMLElement*, std::string> added_;    // adapt's own elements: why
  std::set<const tinyxml2::XMLElement*> rewritten_;
};

// `<tag name="…">`, or with class=…, or `<tag>`.
std::string Describe(const tinyxml2::XMLElement* e);

// Every element below `e` (e included), depth first in document order.
std::vector<tinyxml2::XMLElement*> AllElements(tinyxml2::XMLElement* e);

// The rewrites, each a pass over the tree (mjcf_rewrites.cc, mesh_removal.cc).
void MapIntegrator(MjcfTree& tree);
void MapAssetDir(MjcfTree& tree);
void MakeAutolimitsExplicit(MjcfTree& tree);
void MakeAngleUnitExplicit(MjcfTree& tree);
void MapPositionServos(MjcfTree& tree);
void ApplyAttributeRules(MjcfTree& tree);
void RemoveMeshes(MjcfTree& tree);
void RelocateAssetDirs(MjcfTree& tree, const std::string& in_dir, const std::string& out_dir);

}  // namespace xstiff
