#include "report/results_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace xstiff {
namespace {

std::string Number(double x, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, x);
  return text;
}

std::optional<double> ValueOf(const std::vector<VariantOutcome>& outcomes, const std::string& run, const std::string& metric) {
  for (const VariantOutcome& o : outcomes) {
    if (o.scenario.variant != run) continue;
    auto it = o.metrics.find(metric);
    if (it == o.metrics.end() || !std::isfinite(it->second)) return std::nullopt;
    return it->second;
  }
  return std::nullopt;
}

// max or min over the runs a variant names (itself, or its runs at every grid point)
std::optional<double> Extreme(const std::vector<VariantOutcome>& outcomes, const ResultsField& f, bool largest) {
  std::optional<double> best;
  for (const VariantOutcome& o : outcomes) {
    if (o.scenario.variant != f.run && o.scenario.base_variant != f.run) continue;
    const std::optional<double> v = ValueOf(outcomes, o.scenario.variant, f.metric);
    if (!v) return std::nullopt;  // a missing run's value could be the extreme: no number
    if (!best || (largest ? *v > *best : *v < *best)) best = v;
  }
  return best;
}

std::string Holds(const std::vector<ClaimAtPoint>& points) {
  const long holding = std::count_if(points.begin(), points.end(), [](const ClaimAtPoint& p) { return p.holds; });
  return std::to_string(holding) + " of " + std::to_string(points.size());
}

std::string UpTo(const std::vector<ClaimAtPoint>& points) {
  std::string last = "no grid point";
  for (const ClaimAtPoint& p : points) {
    if (!p.holds) break;
    last = p.point;
  }
  return last;
}

}  // namespace

std::string FillResultsLine(const ResultsRow& row, const std::vector<VariantOutcome>& outcomes,
                            const std::vector<std::vector<ClaimAtPoint>>& points) {
  std::string line;
  for (const ResultsField& f : row.numbers) {
    using Kind = ResultsField::Kind;
    switch (f.kind) {
      case Kind::kText: line += f.text; break;
      case Kind::kHolds:
      case Kind::kUpTo: {
        const std::vector<ClaimAtPoint> none;
        const auto& at = f.claim < static_cast<int>(points.size()) ? points[f.claim] : none;
        line += f.kind == Kind::kHolds ? Holds(at) : UpTo(at);
        break;
      }
      default: {
        const std::optional<double> v =
            f.kind == Kind::kValue ? ValueOf(outcomes, f.run, f.metric) : Extreme(outcomes, f, f.kind == Kind::kMax);
        line += v ? Number(*v, f.digits) : "missing (" + f.run + "." + f.metric + ")";
      }
    }
  }
  return line;
}

std::string ResultsTableMarkdown(const std::vector<ResultsTableRow>& rows) {
  std::string md = std::string(kResultsBegin) + "\n\n| paper figure | verdict | the numbers |\n|---|---|---|\n";
  for (const ResultsTableRow& r : rows) md += "| " + r.label + " | " + r.verdict + " | " + r.numbers + " |\n";
  return md + "\n" + kResultsEnd + "\n";
}

}  // namespace xstiff
