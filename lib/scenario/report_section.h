// Parses the top-level `report:` mapping of a scenario file (docs/scenarios.md).
#pragma once

#include <yaml-cpp/yaml.h>

#include "scenario/report_spec.h"
#include "scenario/scenario.h"
#include "scenario/yaml_reader.h"

namespace xstiff {

// Variant and metric names are checked against the file's runs: metric_names[i] are the
// metrics file.variants[i] reports (a check's metric must be one of its run's; a report.metrics
// name one of some run's). In a file with a `sweep:`, a check that names
// variants as written applies at every grid point (c above u → c_λ=10 above u_λ=10, ...), and
// `report.variants` may name them too.
ReportSpec ParseReportSection(const YamlReader& r, const YAML::Node& node, const ScenarioFile& file,
                              const std::vector<std::vector<std::string>>& metric_names);

}  // namespace xstiff
