// The run-kind sections of a scenario: one row per kind besides the default free simulation,
// in RunKindSpec's order (scenario.h), each with the key that selects it, the keys only it
// takes and its parser. ParseVariant reads them at one point: after the core keys, the joints
// and the stiffness (a kind's section checks them), before render:, divergence: and expect:
// (which depend on the kind). A scenario has at most one of them.
#pragma once

#include <yaml-cpp/yaml.h>

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "scenario/yaml_reader.h"

namespace xstiff {

// What a section's parser is given besides its scenario.
struct KindSectionInput {
  const YamlReader& r;
  const YAML::Node& doc;                 // the variant's whole document
  const std::string& label;              // " (variant NAME)" or ""
  const mjModel* m;                      // the scenario's model, prepared
  const std::vector<std::string>& names; // the model's scalar joints
  const std::string& dir;                // the folder replay files resolve from (VariantContext::replay_dir)
};

struct RunKindSection {
  const char* key;                       // "optimal_control", "virtual"
  const char* what;                      // for messages: "a throw", "the coupled robot"
  const char* run;                       // "an optimal-control run", "a virtual-coupling run"
  std::vector<const char*> companions;   // keys only this kind takes ("robot", "interactions")
  void (*parse)(const KindSectionInput& in, Scenario& s);  // sets s.kind
};

const std::vector<RunKindSection>& RunKindSections();

// The one section the document has, parsed into s.kind (none: a free simulation). Fails at
// the second of two kind sections, and at a companion key without its section.
void ParseRunKindSection(const KindSectionInput& in, Scenario& s);

}  // namespace xstiff
