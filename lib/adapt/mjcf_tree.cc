#include "adapt/mjcf_tree.h"

#include <cstring>

#include "common/errors.h"

namespace xstiff {

using tinyxml2::XMLElement;

std::string Describe(const XMLElement* e) {
  std::string text = "<" + std::string(e->Name());
  for (const char* key : {"name", "class", "mesh", "joint", "file"}) {
    if (const char* value = e->Attribute(key)) {
      text += " " + std::string(key) + "=\"" + value + "\"";
      break;
    }
  }
  return text + ">";
}

std::vector<XMLElement*> AllElements(XMLElement* e) {
  std::vector<XMLElement*> out;
  if (!e) return out;
  out.push_back(e);
  for (XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    for (XMLElement* d : AllElements(c)) out.push_back(d);
  }
  return out;
}

void MjcfTree::Record(const XMLElement* e, const std::string& action, const std::string& what) {
  // an inlined element's line is in its own file: the description names that file
  const auto origin = e ? origins_.find(e) : origins_.end();
  const std::string element = e ? (origin != origins_.end() ? origin->second + ": " : "") + Describe(e) : "";
  changes_.push_back({e && origin == origins_.end() ? e->GetLineNum() : 0, element, action, what});
  if (e && action == "map") rewritten_.insert(e);
}

void MjcfTree::Refuse(const XMLElement* e, const std::string& what) const {
  throw InputError(Origin(e) + ": " + Describe(e) + ": cannot be adapted to MuJoCo 2.2.2: " + what);
}

std::string MjcfTree::Origin(const XMLElement* e) const {
  const auto origin = origins_.find(e);
  if (origin != origins_.end()) return origin->second;
  return e->GetLineNum() > 0 ? path_ + ":" + std::to_string(e->GetLineNum()) : path_;
}

void MjcfTree::NoteInlined(const XMLElement* copy, const XMLElement* original, const std::string& file) {
  // a deep copy has the original's shape: walk both in step
  origins_[copy] = file + ":" + std::to_string(original->GetLineNum());
  const XMLElement* c = copy->FirstChildElement();
  for (const XMLElement* o = original->FirstChildElement(); c && o; o = o->NextSiblingElement()) {
    NoteInlined(c, o, file);
    c = c->NextSiblingElement();
  }
}

XMLElement* MjcfTree::NewElement(const char* name, const std::string& why) {
  XMLElement* e = doc_.NewElement(name);
  added_[e] = why;
  return e;
}

const std::string* MjcfTree::AddedBy(const XMLElement* e) const {
  const auto it = added_.find(e);
  return it == added_.end() ? nullptr : &it->second;
}

XMLElement* MjcfTree::Section(const char* name, bool create) {
  XMLElement* section = root()->FirstChildElement(name);
  if (!section && create) {
    section = NewElement(name, std::string("the <") + name + "> xstiff adapt adds to state its settings");
    root()->InsertFirstChild(section);
  }
  return section;
}

XMLElement* MjcfTree::FindClass(const std::string& name) const {
  for (XMLElement* d = doc_.RootElement()->FirstChildElement("default"); d; d = d->NextSiblingElement("default")) {
    if (name == "main" && (!d->Attribute("class") || std::strcmp(d->Attribute("class"), "main") == 0)) return d;
    for (XMLElement* e : AllElements(d)) {
      if (std::strcmp(e->Name(), "default") == 0 && e->Attribute("class") && name == e->Attribute("class")) return e;
    }
  }
  return nullptr;
}

std::vector<XMLElement*> MjcfTree::DefaultChain(const std::string& class_name, const char* tag) const {
  std::vector<XMLElement*> chain;
  for (XMLElement* d = FindClass(class_name); d && std::strcmp(d->Name(), "default") == 0;
       d = d->Parent() ? d->Parent()->ToElement() : nullptr) {
    for (XMLElement* c = d->FirstChildElement(tag); c; c = c->NextSiblingElement(tag)) chain.push_back(c);
  }
  return chain;
}

std::string MjcfTree::ClassOf(const XMLElement* e) const {
  if (const char* own = e->Attribute("class")) return own;
  for (const tinyxml2::XMLNode* p = e->Parent(); p && p->ToElement(); p = p->Parent()) {
    if (const char* childclass = p->ToElement()->Attribute("childclass")) return childclass;
  }
  return "main";
}

const char* MjcfTree::Effective(const XMLElement* e, const char* attribute) const {
  if (const char* own = e->Attribute(attribute)) return own;
  for (const XMLElement* d : DefaultChain(ClassOf(e), e->Name())) {
    if (const char* value = d->Attribute(attribute)) return value;
  }
  return nullptr;
}

}  // namespace xstiff
