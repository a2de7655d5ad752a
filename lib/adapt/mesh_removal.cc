// `xstiff adapt --no-meshes`: a model whose mesh files are absent still simulates and renders.
// Mesh geoms and assets go; each body that is left without a geom gets display-only capsules
// from its origin to its child bodies (a stick figure that collides with nothing). The
// dynamics stay exact only where every moving body states its <inertial>: a moving body whose
// inertia MuJoCo would compute from its meshes is refused (massless mesh geoms, and bodies welded
// to the world, like a robot's base, lose nothing).
//
// Visible by default: MuJoCo draws geom groups 0, 1 and 2 unless a viewer is told otherwise
// (mjv_defaultOption; xstiff's renderer and `view` keep that default). Menagerie's arms draw
// with meshes in group 2 and keep their collision primitives in group 3; with the meshes gone,
// iiwa14's and UR5e's bodies keep only group-3 geoms, and would draw nothing. So the rule, for
// every body that has geoms: one of them is visible (group 0-2, not fully transparent). Where
// none is, its opaque hidden geoms move to kDisplayGroup (they have the link's shape; group is
// display only in MuJoCo, so contacts and inertia stay as they were), and a body whose geoms
// are all transparent gets the display capsules. The renderer does not widen its groups: a
// model drawn as written looks the same in xstiff and in MuJoCo's own viewer.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "adapt/mjcf_tree.h"

namespace xstiff {

using tinyxml2::XMLElement;

namespace {

constexpr double kStickRadius = 0.02;  // m, display capsules: thin beside an arm's links
constexpr int kDisplayGroup = 1;       // a group MuJoCo's default view draws (0, 1 and 2)
constexpr int kLastVisibleGroup = 2;

bool IsMeshGeom(const MjcfTree& tree, const XMLElement* geom) {
  if (geom->Attribute("mesh")) return true;
  const char* type = tree.Effective(geom, "type");
  return type && std::strcmp(type, "mesh") == 0;
}

bool Named(const XMLElement* e, const char* tag) { return std::strcmp(e->Name(), tag) == 0; }

// A geom adds nothing to its body's inertia when its mass, or (without a mass) its density, is 0.
bool Massless(const MjcfTree& tree, const XMLElement* geom) {
  if (const char* mass = tree.Effective(geom, "mass")) return std::strtod(mass, nullptr) == 0;
  const char* density = tree.Effective(geom, "density");
  return density && std::strtod(density, nullptr) == 0;
}

// A body moves when it or a body above it has a joint; one welded to the world (a robot's
// base) never does, and its inertia enters no equation of motion.
bool Moves(const XMLElement* body) {
  for (const XMLElement* b = body; b && Named(b, "body"); b = b->Parent() ? b->Parent()->ToElement() : nullptr) {
    if (b->FirstChildElement("joint") || b->FirstChildElement("freejoint")) return true;
  }
  return false;
}

// "x y z" of a child body's pos (its origin in the parent frame); 0 0 0 when not given
bool ChildOffset(const XMLElement* body, double p[3]) {
  p[0] = p[1] = p[2] = 0;
  if (const char* pos = body->Attribute("pos")) {
    std::istringstream in(pos);
    in >> p[0] >> p[1] >> p[2];
  }
  return std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) > 1e-6;
}

// The class a display geom names, so that none of the body's childclass defaults (a mesh type,
// a hidden group) reach it: the top-level default ("main" unless it is named otherwise).
// MuJoCo 2.2.2 knows "main" only when the file has a <default>; without one there is no class
// to escape, and the geom names none (robosuite's Jaco and Kinova3 have no <default>).
const char* DisplayClass(MjcfTree& tree) {
  const XMLElement* top = tree.root()->FirstChildElement("default");
  if (!top) return nullptr;
  return top->Attribute("class") ? top->Attribute("class") : "main";
}

int GroupOf(const MjcfTree& tree, const XMLElement* geom) {
  const char* group = tree.Effective(geom, "group");
  return group ? std::atoi(group) : 0;
}

// The alpha MuJoCo draws a geom with: its rgba's (own or from its class), else its material's.
double AlphaOf(MjcfTree& tree, const XMLElement* geom) {
  double rgba[4] = {0.5, 0.5, 0.5, 1};
  const char* own = tree.Effective(geom, "rgba");
  const char* material = tree.Effective(geom, "material");
  if (!own && material) {
    for (XMLElement* asset = tree.Section("asset", false); asset; asset = asset->NextSiblingElement("asset")) {
      for (const XMLElement* m = asset->FirstChildElement("material"); m; m = m->NextSiblingElement("material")) {
        if (m->Attribute("name") && std::strcmp(m->Attribute("name"), material) == 0) own = tree.Effective(m, "rgba");
      }
    }
  }
  if (own) {
    std::istringstream in(own);
    in >> rgba[0] >> rgba[1] >> rgba[2] >> rgba[3];
  }
  return rgba[3];
}

bool Visible(MjcfTree& tree, const XMLElement* geom) {
  return GroupOf(tree, geom) <= kLastVisibleGroup && AlphaOf(tree, geom) > 0;
}

void AddDisplayGeoms(MjcfTree& tree, XMLElement* body, bool massless) {
  const std::string why = "a display geom xstiff adapt adds to " + Describe(body) + " in place of its meshes";
  int added = 0;
  for (XMLElement* child = body->FirstChildElement("body"); child; child = child->NextSiblingElement("body")) {
    double p[3];
    if (!ChildOffset(child, p)) continue;
    std::ostringstream fromto;
    fromto << "0 0 0 " << p[0] << " " << p[1] << " " << p[2];
    XMLElement* g = tree.NewElement("geom", why);
    g->SetAttribute("type", "capsule");
    g->SetAttribute("fromto", fromto.str().c_str());
    g->SetAttribute("size", kStickRadius);
    body->InsertFirstChild(g);
    ++added;
  }
  if (added == 0) {
    XMLElement* g = tree.NewElement("geom", why);
    g->SetAttribute("type", "sphere");
    g->SetAttribute("size", 2 * kStickRadius);
    body->InsertFirstChild(g);
    ++added;
  }
  // display only: no contacts, and (with the body's own <inertial>) no mass
  const char* display_class = DisplayClass(tree);
  for (XMLElement* g = body->FirstChildElement("geom"); added-- > 0; g = g->NextSiblingElement("geom")) {
    if (display_class) g->SetAttribute("class", display_class);
    g->SetAttribute("contype", 0);
    g->SetAttribute("conaffinity", 0);
    g->SetAttribute("group", kDisplayGroup);
    g->SetAttribute("rgba", "0.7 0.7 0.7 1");
    if (massless) g->SetAttribute("mass", 0);  // a body without <inertial> would take the geom's
  }
  tree.Record(body, "add", "display geoms in place of its meshes (no contacts, no mass)");
}

// A body whose geoms all sit in groups MuJoCo does not draw by default, or are transparent,
// is made to show (see the head of this file).
void MakeVisible(MjcfTree& tree, XMLElement* body, bool massless) {
  std::vector<XMLElement*> hidden;
  for (XMLElement* g = body->FirstChildElement("geom"); g; g = g->NextSiblingElement("geom")) {
    if (Visible(tree, g)) return;
    if (AlphaOf(tree, g) > 0) hidden.push_back(g);
  }
  if (hidden.empty()) {
    AddDisplayGeoms(tree, body, massless);
    return;
  }
  std::set<int> groups;
  for (XMLElement* g : hidden) {
    groups.insert(GroupOf(tree, g));
    g->SetAttribute("group", kDisplayGroup);
  }
  std::string from;
  for (int group : groups) from += (from.empty() ? "" : ", ") + std::to_string(group);
  tree.Record(body, "map",
              std::to_string(hidden.size()) + " geom(s) from group " + from + " to group " +
                  std::to_string(kDisplayGroup) +
                  ": without its meshes they are all that shows the body, and MuJoCo draws groups 0-2 by default "
                  "(group is display only: contacts and inertia unchanged)");
}

}  // namespace

void RemoveMeshes(MjcfTree& tree) {
  XMLElement* compiler = tree.Section("compiler", false);
  const char* from_geom = compiler ? compiler->Attribute("inertiafromgeom") : nullptr;
  const bool geoms_give_inertia = from_geom && std::strcmp(from_geom, "true") == 0;

  std::vector<XMLElement*> bodies;  // collected first: the loop below deletes geoms
  for (XMLElement* e : AllElements(tree.Section("worldbody", false))) {
    if (Named(e, "body") || Named(e, "worldbody")) bodies.push_back(e);
  }
  std::set<std::string> removed_geoms;
  for (XMLElement* body : bodies) {
    int before = 0, removed = 0;
    const bool mesh_inertia = Named(body, "body") && (geoms_give_inertia || !body->FirstChildElement("inertial"));
    const bool moves = Named(body, "body") && Moves(body);
    for (XMLElement* g = body->FirstChildElement("geom"); g;) {
      XMLElement* next = g->NextSiblingElement("geom");
      ++before;
      if (IsMeshGeom(tree, g)) {
        if (mesh_inertia && moves && !Massless(tree, g)) {
          tree.Refuse(g, "without its mesh file the inertia of " + Describe(body) +
                             " is unknown (it has no <inertial>, or the compiler sets inertiafromgeom=\"true\"); "
                             "give the mesh files, or add an <inertial> to the body");
        }
        if (const char* name = g->Attribute("name")) removed_geoms.insert(name);
        body->DeleteChild(g);
        ++removed;
      }
      g = next;
    }
    if (removed == 0) continue;
    tree.Record(body, "remove",
                std::to_string(removed) + " mesh geom(s)" +
                    (mesh_inertia && !moves ? " (the body is welded to the world: its inertia enters no equation of motion)"
                     : mesh_inertia         ? " (massless: its inertia is unchanged)"
                                            : ""));
    if (removed == before && Named(body, "body")) AddDisplayGeoms(tree, body, mesh_inertia);
  }
  // every body with a geom shows one, whether or not it lost meshes
  for (XMLElement* body : bodies) {
    const bool mesh_inertia = Named(body, "body") && (geoms_give_inertia || !body->FirstChildElement("inertial"));
    if (Named(body, "body") && body->FirstChildElement("geom")) MakeVisible(tree, body, mesh_inertia);
  }

  // assets read from files: meshes always; textures (their materials keep their colour); hfields
  // are terrain, not display, and refused
  std::set<std::string> removed_textures;
  for (XMLElement* asset = tree.Section("asset", false); asset; asset = asset->NextSiblingElement("asset")) {
    for (XMLElement* e = asset->FirstChildElement(); e;) {
      XMLElement* next = e->NextSiblingElement();
      const bool from_file = e->Attribute("file") || e->Attribute("fileright") || e->Attribute("fileup");
      if (Named(e, "hfield") && from_file) tree.Refuse(e, "a height field read from a file is terrain, not display");
      if (Named(e, "mesh") || (from_file && (Named(e, "texture") || Named(e, "skin")))) {
        // a texture read from one file without a name is named by the file's stem (MuJoCo's rule)
        if (Named(e, "texture") && e->Attribute("name")) removed_textures.insert(e->Attribute("name"));
        if (Named(e, "texture") && !e->Attribute("name") && e->Attribute("file")) {
          removed_textures.insert(std::filesystem::path(e->Attribute("file")).stem().string());
        }
        tree.Record(e, "remove", "asset read from a file");
        asset->DeleteChild(e);
      }
      e = next;
    }
  }
  for (XMLElement* e : AllElements(tree.root())) {
    const char* texture = Named(e, "material") ? e->Attribute("texture") : nullptr;
    if (texture && removed_textures.count(texture)) {
      tree.Record(e, "remove", std::string("texture=\"") + texture + "\" (its file is not used)");
      e->DeleteAttribute("texture");
    }
  }
  // a default geom naming a mesh would hand the removed asset to every geom of its class, the
  // display geoms included
  for (XMLElement* d = tree.root()->FirstChildElement("default"); d; d = d->NextSiblingElement("default")) {
    for (XMLElement* e : AllElements(d)) {
      if (Named(e, "geom") && e->Attribute("mesh")) {
        tree.Record(e, "remove", std::string("mesh=\"") + e->Attribute("mesh") + "\" (the mesh asset is removed)");
        e->DeleteAttribute("mesh");
      }
    }
  }
  // contact pairs of removed geoms
  for (XMLElement* contact = tree.Section("contact", false); contact; contact = contact->NextSiblingElement("contact")) {
    for (XMLElement* pair = contact->FirstChildElement("pair"); pair;) {
      XMLElement* next = pair->NextSiblingElement("pair");
      for (const char* key : {"geom1", "geom2"}) {
        const char* geom = pair->Attribute(key);
        if (geom && removed_geoms.count(geom)) {
          tree.Record(pair, "remove", std::string("contact pair of the removed mesh geom '") + geom + "'");
          contact->DeleteChild(pair);
          break;
        }
      }
      pair = next;
    }
  }
}

}  // namespace xstiff
