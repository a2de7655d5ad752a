// `xstiff adapt IN.xml OUT.xml`: rewrites an MJCF file written for a newer MuJoCo (3.x, e.g.
// MuJoCo Menagerie's arms) into one that MuJoCo 2.2.2 loads. Each rewrite is one of:
//   map    — the construct has a 2.2.2 equivalent (implicitfast → implicit, a position servo's kv
//            → a general actuator with the same force law, 3.x's autolimits default made explicit);
//   drop   — it only affects display or actuation (camera resolution, light intensity, …), or is
//            gravity compensation (gravcomp: the controller's job; gravity then acts fully);
//   refuse — anything else 2.2.2 cannot read: InputError naming the element, line and attribute.
// With no_meshes, mesh geoms and mesh assets are removed and simple display geoms (capsules
// between joints) added, so a model whose mesh files are absent still simulates and renders;
// that needs explicit <inertial>s, and is refused where a moving body's inertia comes from its
// meshes (a base welded to the world, or a massless mesh geom, loses nothing).
// Every body left with a geom shows one in MuJoCo's default view (groups 0-2), and angles keep
// the unit MuJoCo reads the input in (mesh_removal.cc, mjcf_rewrites.cc).
// The inputs are read as `run` reads a model (adapt_inputs.h: the safe reader, the compile-work
// bound, finite numbers), and the output may be none of them.
// The result is compiled by MuJoCo 2.2.2 exactly as it is returned: what comes back loads, and
// holds only finite values. A MuJoCo error about an element adapt added is adapt's (RunError).
#pragma once

#include <string>
#include <vector>

namespace xstiff {

struct AdaptOptions {
  bool no_meshes = false;
  // where the result will be written: mesh folders are made relative to it, and it may be none
  // of the files read (InputError otherwise)
  std::string out_path;
};

struct AdaptChange {
  int line = 0;          // in the input file (or the included file named in `element`); 0 = added
  std::string element;   // e.g. "<position name=\"joint_1\">"
  std::string action;    // "map", "drop", "add", "remove", "inline"; "warn": nothing changed, but look
  std::string what;      // what was done and why
};

struct AdaptedModel {
  std::string xml;                  // the adapted document, with a header comment listing the changes
  std::vector<AdaptChange> changes;  // in document order
};

// Reads `in_path` (and the files it includes), rewrites, compiles the result with MuJoCo.
// Throws InputError naming the file, line and element of anything it cannot map.
AdaptedModel AdaptMjcf(const std::string& in_path, const AdaptOptions& options);

// "gen3.xml:14: <position name="joint_1">: map: kv → …" for printing.
std::string DescribeChange(const std::string& in_path, const AdaptChange& change);

}  // namespace xstiff
