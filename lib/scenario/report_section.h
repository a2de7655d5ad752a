// Parses the top-level `report:` mapping of a scenario file (docs/scenarios.md).
#pragma once

#include <yaml-cpp/yaml.h>

#include "scenario/report_spec.h"
#include "scenario/scenario.h"
#include "scenario/yaml_reader.h"

namespace xstiff {

// Variant and metric names are checked against the file's variants (metrics by name only,
// because kinds of run report different ones).
ReportSpec ParseReportSection(const YamlReader& r, const YAML::Node& node, const std::vector<Scenario>& variants);

}  // namespace xstiff
