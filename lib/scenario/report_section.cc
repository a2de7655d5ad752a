#include "scenario/report_section.h"

#include <algorithm>
#include <cctype>

namespace xstiff {
namespace {

// The runs a variant name in the report means: itself, or with a sweep, the variant as
// written at every grid point (in grid order).
std::vector<std::string> RunsNamed(const YamlReader& r, const YAML::Node& node, const std::string& path,
                                   const ScenarioFile& file) {
  const std::string name = r.String(node, path);
  std::vector<std::string> names, runs;
  for (const Scenario& s : file.variants) {
    names.push_back(s.variant);
    if (s.variant == name || (!file.sweep.empty() && s.base_variant == name)) runs.push_back(s.variant);
  }
  if (runs.empty()) {
    const std::vector<std::string>& known = file.sweep.empty() ? names : file.base_variants;
    r.Fail(node, path, "unknown variant '" + name + "'; expected one of: " + Join(known, ", "));
  }
  return runs;
}

// The run of variant `base` at the grid point of run `at` (a check's other side).
std::string AtSamePoint(const ScenarioFile& file, const std::string& at, const std::string& base) {
  for (const Scenario& s : file.variants) {
    if (s.variant == at && !s.sweep.empty()) return SweepRunName(base, SweepPointLabel(s.sweep));
  }
  return base;
}

// The metrics run `run` reports (the names of metric_names at its index in file.variants).
const std::vector<std::string>& MetricsOf(const ScenarioFile& file, const std::vector<std::vector<std::string>>& metric_names,
                                          const std::string& run) {
  static const std::vector<std::string> none;
  for (size_t i = 0; i < file.variants.size() && i < metric_names.size(); ++i) {
    if (file.variants[i].variant == run) return metric_names[i];
  }
  return none;
}

bool Has(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

std::vector<ClaimCheck> ParseCheck(const YamlReader& r, const YAML::Node& node, const std::string& path,
                                   const ScenarioFile& file, const std::vector<std::vector<std::string>>& metric_names) {
  r.RejectUnknownKeys(node, path, {"variant", "metric", "min", "max", "below", "above", "factor"});
  ClaimCheck c;
  if (!node["variant"] || !node["metric"]) r.Fail(node, path, "a check needs variant and metric");
  const std::vector<std::string> runs = RunsNamed(r, node["variant"], path + ".variant", file);
  const bool per_point = runs.size() > 1 || runs.front() != node["variant"].Scalar();
  c.metric = r.String(node["metric"], path + ".metric");
  for (const std::string& run : runs) {
    const std::vector<std::string>& known = MetricsOf(file, metric_names, run);
    if (!Has(known, c.metric)) {
      r.Fail(node["metric"], path + ".metric",
             "unknown metric '" + c.metric + "' for run " + run + "; expected one of: " + Join(known, ", "));
    }
  }
  if (node["min"]) c.min = r.Number(node["min"], path + ".min");
  if (node["max"]) c.max = r.Number(node["max"], path + ".max");
  for (const char* key : {"below", "above"}) {
    if (!node[key]) continue;
    const std::vector<std::string> others = RunsNamed(r, node[key], path + "." + key, file);
    const bool other_per_point = others.size() > 1 || others.front() != node[key].Scalar();
    if (per_point != other_per_point) {
      r.Fail(node[key], path + "." + key, "compare a variant as written with another as written (at every grid point), or two runs");
    }
    (std::string(key) == "below" ? c.below : c.above) = node[key].Scalar();
  }
  if (node["factor"]) c.factor = r.PositiveNumber(node["factor"], path + ".factor");
  if (!c.min && !c.max && c.below.empty() && c.above.empty()) {
    r.Fail(node, path, "a check needs min, max, below or above");
  }
  std::vector<ClaimCheck> checks;
  for (const std::string& run : runs) {
    ClaimCheck at = c;
    at.variant = run;
    if (per_point && !c.below.empty()) at.below = AtSamePoint(file, run, c.below);
    if (per_point && !c.above.empty()) at.above = AtSamePoint(file, run, c.above);
    checks.push_back(at);
  }
  return checks;
}

// report.readme: {label, numbers}; every field of the numbers names a run (or variant), a
// metric it reports, or a claim of a sweep (scenario/results_row.h)
// A line of text with {run.metric|P} fields (report.readme.numbers, report.summary), each field
// checked against the file's runs and their metrics.
ResultsRow ParseResultsFields(const YamlReader& r, const YAML::Node& numbers, const std::string& path,
                              const ScenarioFile& file, const std::vector<std::vector<std::string>>& metric_names,
                              size_t claims) {
  ResultsRow row;
  row.source = r.String(numbers, path);
  if (const std::string error = ParseResultsLine(row.source, row.numbers); !error.empty()) r.Fail(numbers, path, error);
  for (const ResultsField& f : row.numbers) {
    using Kind = ResultsField::Kind;
    if (f.kind == Kind::kText) continue;
    if (f.kind == Kind::kHolds || f.kind == Kind::kUpTo) {
      if (file.sweep.empty()) r.Fail(numbers, path, "{holds N} and {upto N} count grid points: this file has no sweep");
      if (f.claim >= static_cast<int>(claims)) {
        r.Fail(numbers, path, "claim " + std::to_string(f.claim + 1) + ": the file has " + std::to_string(claims) + " claims");
      }
      continue;
    }
    std::vector<std::string> runs;
    for (const Scenario& s : file.variants) {
      const bool named = f.kind == Kind::kValue ? s.variant == f.run : s.variant == f.run || s.base_variant == f.run;
      if (named) runs.push_back(s.variant);
    }
    if (runs.empty()) {
      std::vector<std::string> names;
      for (const Scenario& s : file.variants) names.push_back(s.variant);
      r.Fail(numbers, path, "unknown run '" + f.run + "'; expected one of: " + Join(f.kind == Kind::kValue ? names : file.base_variants.empty() ? names : file.base_variants, ", "));
    }
    for (const std::string& run : runs) {
      const std::vector<std::string>& known = MetricsOf(file, metric_names, run);
      if (!Has(known, f.metric)) {
        r.Fail(numbers, path, "unknown metric '" + f.metric + "' for run " + run + "; expected one of: " + Join(known, ", "));
      }
    }
  }
  return row;
}

ResultsRow ParseReadmeRow(const YamlReader& r, const YAML::Node& node, const ScenarioFile& file,
                          const std::vector<std::vector<std::string>>& metric_names, size_t claims) {
  r.RejectUnknownKeys(node, "report.readme", {"label", "numbers"});
  if (!node["label"] || !node["numbers"]) r.Fail(node, "report.readme", "expected label and numbers");
  ResultsRow row = ParseResultsFields(r, node["numbers"], "report.readme.numbers", file, metric_names, claims);
  row.label = r.String(node["label"], "report.readme.label");
  return row;
}

int FigureNumber(const YamlReader& r, const YAML::Node& node, const std::string& path) {
  const double f = r.Number(node, path);
  if (f < 1 || f != static_cast<int>(f)) r.Fail(node, path, "expected figure numbers");
  return static_cast<int>(f);
}

// A file name of the figure: it goes beside the scenario's outputs as NAME.svg, .pdf, .png.
std::string FigureFileName(const YamlReader& r, const YAML::Node& node, const std::string& path) {
  const std::string name = r.Name(node, path);
  for (char c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') {
      r.Fail(node, path, "expected letters, digits, '_' or '-' (a file name), got '" + name + "'");
    }
  }
  return name;
}

PaperFigureDecl ParsePaperFigure(const YamlReader& r, const YAML::Node& node, const std::string& path,
                                 const ScenarioFile& file) {
  r.RejectUnknownKeys(node, path, {"paper", "layout", "file", "parts", "variants"});
  if (!node["layout"] || !node["file"] || !node["variants"]) r.Fail(node, path, "a paper figure needs layout, file and variants");
  PaperFigureDecl d;
  if (node["paper"]) {
    const YAML::Node& paper = node["paper"];
    if (paper.IsSequence()) {
      for (size_t k = 0; k < paper.size(); ++k) d.paper.push_back(FigureNumber(r, paper[k], path + ".paper"));
    } else {
      d.paper.push_back(FigureNumber(r, paper, path + ".paper"));
    }
  }
  d.layout = r.Choice(node["layout"], path + ".layout", {"phase_plots", "joint_phases", "energy_transfer", "throw", "slingshot", "variable_stiffness"});
  d.file = FigureFileName(r, node["file"], path + ".file");
  if (node["parts"]) {
    const YAML::Node& parts = node["parts"];
    if (d.layout != "joint_phases") r.Fail(parts, path + ".parts", "only a joint_phases figure splits into parts (its phase plots, its end effector)");
    if (!parts.IsSequence() || parts.size() != 2) r.Fail(parts, path + ".parts", "expected two file names: the phase plots', the end effector's");
    for (size_t k = 0; k < parts.size(); ++k) d.parts.push_back(FigureFileName(r, parts[k], path + ".parts"));
  }
  const YAML::Node& variants = node["variants"];
  const std::vector<std::string> names = r.DistinctNames(variants, path + ".variants");
  for (size_t k = 0; k < names.size(); ++k) {
    RunsNamed(r, variants[k], path + ".variants", file);  // each must name a variant
    d.variants.push_back(names[k]);
  }
  return d;
}

}  // namespace

ReportSpec ParseReportSection(const YamlReader& r, const YAML::Node& node, const ScenarioFile& file,
                              const std::vector<std::vector<std::string>>& metric_names) {
  r.RejectUnknownKeys(node, "report", {"figures", "figure_width", "title", "variants", "metrics", "claims", "note", "readme", "summary"});
  ReportSpec spec;
  if (node["figure_width"]) {
    const std::string width = r.Choice(node["figure_width"], "report.figure_width", {"column", "text"});
    spec.figure_width = width == "text" ? FigureWidth::kText : FigureWidth::kColumn;
  }
  if (node["figures"]) {
    const YAML::Node& figures = node["figures"];
    // a number (the paper's figure this file reproduces) or a map: a paper-layout figure
    const bool list = figures.IsSequence();
    for (size_t i = 0; i < (list ? figures.size() : 1); ++i) {
      const YAML::Node& f = list ? figures[i] : figures;
      const std::string path = list ? "report.figures[" + std::to_string(i) + "]" : "report.figures";
      if (f.IsMap()) {
        PaperFigureDecl d = ParsePaperFigure(r, f, path, file);
        spec.figures.insert(spec.figures.end(), d.paper.begin(), d.paper.end());
        spec.paper_figures.push_back(std::move(d));
      } else {
        spec.figures.push_back(FigureNumber(r, f, path));
      }
    }
  }
  if (node["title"]) spec.title = r.String(node["title"], "report.title");
  if (node["note"]) spec.note = r.String(node["note"], "report.note");
  if (node["variants"]) {
    r.Strings(node["variants"], "report.variants");  // type check
    for (size_t i = 0; i < node["variants"].size(); ++i) {
      for (const std::string& run : RunsNamed(r, node["variants"][i], "report.variants", file)) spec.variants.push_back(run);
    }
  }
  if (node["metrics"]) {
    spec.metrics = r.Strings(node["metrics"], "report.metrics");
    // a column of the report's table: some run must report it
    std::vector<std::string> known;
    for (const std::vector<std::string>& names : metric_names) {
      for (const std::string& name : names) {
        if (!Has(known, name)) known.push_back(name);
      }
    }
    for (size_t i = 0; i < spec.metrics.size(); ++i) {
      if (!Has(known, spec.metrics[i])) {
        r.Fail(node["metrics"][i], "report.metrics[" + std::to_string(i) + "]",
               "unknown metric '" + spec.metrics[i] + "'; expected one of: " + Join(known, ", "));
      }
    }
  }
  if (node["claims"]) {
    const YAML::Node& claims = node["claims"];
    if (!claims.IsSequence()) r.Fail(claims, "report.claims", "expected a list of claims");
    for (size_t i = 0; i < claims.size(); ++i) {
      const std::string path = "report.claims[" + std::to_string(i) + "]";
      r.RejectUnknownKeys(claims[i], path, {"text", "checks"});
      Claim claim;
      if (!claims[i]["text"] || !claims[i]["checks"]) r.Fail(claims[i], path, "a claim needs text and checks");
      claim.text = r.String(claims[i]["text"], path + ".text");
      const YAML::Node& checks = claims[i]["checks"];
      if (!checks.IsSequence() || checks.size() == 0) r.Fail(checks, path + ".checks", "expected a list of checks");
      for (size_t k = 0; k < checks.size(); ++k) {
        for (const ClaimCheck& c : ParseCheck(r, checks[k], path + ".checks[" + std::to_string(k) + "]", file, metric_names)) {
          claim.checks.push_back(c);
        }
      }
      spec.claims.push_back(claim);
    }
  }
  if (node["readme"]) spec.readme = ParseReadmeRow(r, node["readme"], file, metric_names, spec.claims.size());
  if (node["summary"]) {
    spec.summary = ParseResultsFields(r, node["summary"], "report.summary", file, metric_names, spec.claims.size());
  }
  return spec;
}

}  // namespace xstiff
