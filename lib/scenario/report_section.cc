#include "scenario/report_section.h"

#include <algorithm>

namespace xstiff {
namespace {

void RequireVariant(const YamlReader& r, const YAML::Node& node, const std::string& path,
                    const std::vector<Scenario>& variants) {
  const std::string name = r.String(node, path);
  std::vector<std::string> names;
  for (const Scenario& s : variants) names.push_back(s.variant);
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    r.Fail(node, path, "unknown variant '" + name + "'; expected one of: " + Join(names, ", "));
  }
}

ClaimCheck ParseCheck(const YamlReader& r, const YAML::Node& node, const std::string& path,
                      const std::vector<Scenario>& variants) {
  r.RejectUnknownKeys(node, path, {"variant", "metric", "min", "max", "below", "above", "factor"});
  ClaimCheck c;
  if (!node["variant"] || !node["metric"]) r.Fail(node, path, "a check needs variant and metric");
  RequireVariant(r, node["variant"], path + ".variant", variants);
  c.variant = node["variant"].Scalar();
  c.metric = r.String(node["metric"], path + ".metric");
  if (node["min"]) c.min = r.Number(node["min"], path + ".min");
  if (node["max"]) c.max = r.Number(node["max"], path + ".max");
  if (node["below"]) {
    RequireVariant(r, node["below"], path + ".below", variants);
    c.below = node["below"].Scalar();
  }
  if (node["above"]) {
    RequireVariant(r, node["above"], path + ".above", variants);
    c.above = node["above"].Scalar();
  }
  if (node["factor"]) c.factor = r.PositiveNumber(node["factor"], path + ".factor");
  if (!c.min && !c.max && c.below.empty() && c.above.empty()) {
    r.Fail(node, path, "a check needs min, max, below or above");
  }
  return c;
}

}  // namespace

ReportSpec ParseReportSection(const YamlReader& r, const YAML::Node& node, const std::vector<Scenario>& variants) {
  r.RejectUnknownKeys(node, "report", {"figures", "title", "variants", "metrics", "claims", "note"});
  ReportSpec spec;
  if (node["figures"]) {
    for (double f : r.Numbers(node["figures"], "report.figures")) {
      if (f < 1 || f != static_cast<int>(f)) r.Fail(node["figures"], "report.figures", "expected figure numbers");
      spec.figures.push_back(static_cast<int>(f));
    }
  }
  if (node["title"]) spec.title = r.String(node["title"], "report.title");
  if (node["note"]) spec.note = r.String(node["note"], "report.note");
  if (node["variants"]) {
    spec.variants = r.Strings(node["variants"], "report.variants");
    for (size_t i = 0; i < spec.variants.size(); ++i) {
      RequireVariant(r, node["variants"][i], "report.variants", variants);
    }
  }
  if (node["metrics"]) spec.metrics = r.Strings(node["metrics"], "report.metrics");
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
        claim.checks.push_back(ParseCheck(r, checks[k], path + ".checks[" + std::to_string(k) + "]", variants));
      }
      spec.claims.push_back(claim);
    }
  }
  return spec;
}

}  // namespace xstiff
