// One variant's document (the base with the variant merged over it, at one sweep grid point)
// becomes one Scenario: the core keys here, then each section's parser in the order their
// defaults depend on each other. The file around it (variants, sweep, report) is
// scenario_loader.cc's.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "scenario/yaml_reader.h"

namespace xstiff {

// The keys a variant may set, which are also the top-level keys of the base.
const std::vector<std::string>& VariantKeys();

struct VariantContext {
  const YamlReader& r;
  std::string dir;                         // folder relative paths resolve from; "" = the working folder
  std::vector<std::string> variant_names;  // the file's, in file order, for render.compare; empty = not known
  bool resolved = false;                   // a resolved scenario: its empty lists are defaults written out
  // folder a replay file resolves from: the scenario file's own, a resolved scenario's too (its
  // replays are the copies kept beside it, replay_file.h ReplayFileName)
  std::string replay_dir;
};

// s carries name, variant and source; the rest is filled from doc and validated against the model.
// metric_names, if given, receives the names of the metrics the run reports (for report:).
Scenario ParseVariant(const VariantContext& c, const YAML::Node& doc, Scenario s,
                      std::vector<std::string>* metric_names = nullptr);

}  // namespace xstiff
