#include "figures/sweep_table.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

namespace xstiff {
namespace {

std::string Value(double x) {
  if (std::isnan(x)) return "—";
  std::ostringstream s;
  s << std::setprecision(4) << x;
  return s.str();
}

}  // namespace

SweepTable MakeSweepTable(const ScenarioFile& file, const std::vector<VariantOutcome>& outcomes,
                          const std::string& metric) {
  SweepTable t;
  t.metric = metric;
  for (const SweepAxis& a : file.sweep) t.axes.push_back(a.name);
  t.variants = file.base_variants;
  // the grid points in file order: those of the first variant as written
  for (const Scenario& s : file.variants) {
    if (s.base_variant == file.base_variants.front()) t.points.push_back(s.sweep);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  t.values.assign(t.points.size(), std::vector<double>(t.variants.size(), nan));
  for (size_t row = 0; row < t.points.size(); ++row) {
    const std::string point = SweepPointLabel(t.points[row]);
    for (size_t col = 0; col < t.variants.size(); ++col) {
      const std::string run = SweepRunName(t.variants[col], point);
      for (const VariantOutcome& o : outcomes) {
        if (o.scenario.variant != run) continue;
        const auto it = o.metrics.find(metric);
        if (it != o.metrics.end()) t.values[row][col] = it->second;
      }
    }
  }
  return t;
}

std::vector<std::string> SweepMetrics(const ScenarioFile& file, const std::vector<VariantOutcome>& outcomes) {
  if (!file.report.metrics.empty()) return file.report.metrics;
  std::vector<std::string> names;
  std::set<std::string> seen;
  for (const Scenario& s : file.variants) {
    for (const Expectation& e : s.expect) {
      if (seen.insert(e.metric).second) names.push_back(e.metric);
    }
  }
  if (!names.empty()) return names;
  for (const VariantOutcome& o : outcomes) {
    for (const auto& item : o.metrics) {
      if (seen.insert(item.first).second) names.push_back(item.first);
    }
  }
  return names;
}

std::string SweepTableMarkdown(const SweepTable& t) {
  std::ostringstream md;
  md << "**" << t.metric << "** over the sweep\n\n|";
  for (const std::string& a : t.axes) md << " " << a << " |";
  for (const std::string& v : t.variants) md << " " << v << " |";
  md << "\n|";
  for (size_t i = 0; i < t.axes.size() + t.variants.size(); ++i) md << "---|";
  md << "\n";
  for (size_t row = 0; row < t.points.size(); ++row) {
    md << "|";
    for (const SweepCoordinate& c : t.points[row]) md << " " << c.label << " |";
    for (double v : t.values[row]) md << " " << Value(v) << " |";
    md << "\n";
  }
  return md.str();
}

std::string SweepTableHtml(const SweepTable& t) {
  std::ostringstream h;
  h << "<p><b>" << t.metric << "</b> over the sweep</p><table><tr>";
  for (const std::string& a : t.axes) h << "<th>" << a << "</th>";
  for (const std::string& v : t.variants) h << "<th>" << v << "</th>";
  h << "</tr>\n";
  for (size_t row = 0; row < t.points.size(); ++row) {
    h << "<tr>";
    for (const SweepCoordinate& c : t.points[row]) h << "<td>" << c.label << "</td>";
    for (double v : t.values[row]) h << "<td>" << Value(v) << "</td>";
    h << "</tr>\n";
  }
  h << "</table>\n";
  return h.str();
}

}  // namespace xstiff
