// `xstiff adapt --no-meshes`: a model whose mesh files are absent still simulates and renders.
// Mesh geoms and assets go; each body that is left without a geom gets display-only capsules
// from its origin to its child bodies (a stick figure that collides with nothing). The
// dynamics stay exact only where every moving body states its <inertial>: a moving body whose
// inertia MuJoCo would compute from its meshes is refused (massless mesh geoms, and bodies welded
// to the world, like a robot's base, lose nothing).
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include "adapt/mjcf_tree.h"

namespace xstiff {

using tinyxml2::XMLElement;

namespace {

constexpr double kStickRadius = 0.02;  // m, display capsules: thin beside an arm's links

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

void AddDisplayGeoms(MjcfTree& tree, XMLElement* body, bool massless) {
  int added = 0;
  for (XMLElement* child = body->FirstChildElement("body"); child; child = child->NextSiblingElement("body")) {
    double p[3];
    if (!ChildOffset(child, p)) continue;
    std::ostringstream fromto;
    fromto << "0 0 0 " << p[0] << " " << p[1] << " " << p[2];
    XMLElement* g = tree.doc().NewElement("geom");
    g->SetAttribute("type", "capsule");
    g->SetAttribute("fromto", fromto.str().c_str());
    g->SetAttribute("size", kStickRadius);
    body->InsertFirstChild(g);
    ++added;
  }
  if (added == 0) {
    XMLElement* g = tree.doc().NewElement("geom");
    g->SetAttribute("type", "sphere");
    g->SetAttribute("size", 2 * kStickRadius);
    body->InsertFirstChild(g);
    ++added;
  }
  // display only: no contacts, and (with the body's own <inertial>) no mass
  for (XMLElement* g = body->FirstChildElement("geom"); added-- > 0; g = g->NextSiblingElement("geom")) {
    g->SetAttribute("class", "main");
    g->SetAttribute("contype", 0);
    g->SetAttribute("conaffinity", 0);
    g->SetAttribute("group", 1);
    g->SetAttribute("rgba", "0.7 0.7 0.7 1");
    if (massless) g->SetAttribute("mass", 0);  // a body without <inertial> would take the geom's
  }
  tree.Record(body, "add", "display geoms in place of its meshes (no contacts, no mass)");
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
