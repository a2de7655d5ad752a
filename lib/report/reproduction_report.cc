#include "report/reproduction_report.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <numeric>
#include <set>
#include <sstream>

#include "record/atomic_file.h"
#include "report/claim_points.h"
#include "report/claims.h"
#include "report/results_table.h"
#include "output/metric_order.h"
#include "figures/paper_figures.h"
#include "output/provenance.h"
#include "figures/sweep_table.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

struct Section {
  const ScenarioFile* file;
  const std::vector<VariantOutcome>* outcomes;
  std::vector<ClaimResult> claims;
  std::vector<std::string> claim_points;  // per claim, for a sweep: the grid points it holds at
  std::vector<std::vector<ClaimAtPoint>> points;  // the same, per point
  Verdict verdict = Verdict::kUnknown;
  int passed = 0, failed = 0;        // expectations
  std::string paper_png, paper_svg;  // the paper-layout figure (figures/paper_figures.h), or empty
  std::string paper_caption;         // its caption (<stem>.caption.txt), shown under it
  std::vector<std::string> images;   // scenario-level figures (phase_compare, sweep plots)
  std::vector<std::string> run_images;  // each run's own figures: a click away, not shown inline
  // all relative to the report folder
};

std::string Figures(const ReportSpec& r) {
  if (r.figures.empty()) return "—";
  std::string out = r.figures.size() > 1 ? "Figs. " : "Fig. ";
  for (size_t i = 0; i < r.figures.size(); ++i) out += (i ? ", " : "") + std::to_string(r.figures[i]);
  return out;
}

std::string Number(double x) {
  std::ostringstream s;
  s << std::setprecision(4) << x;
  return s.str();
}

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

Section Build(const OutputLayout& out, const ScenarioFile& file, const std::vector<VariantOutcome>& outcomes) {
  Section s{&file, &outcomes, {}, {}, {}, Verdict::kUnknown, 0, 0, {}, {}, {}, {}, {}};
  MetricsByVariant metrics;
  NotApplicableByVariant not_applicable;
  for (const VariantOutcome& o : outcomes) {
    metrics[o.scenario.variant] = o.metrics;
    if (!o.run.not_applicable.empty()) not_applicable[o.scenario.variant] = o.run.not_applicable;
    for (const ExpectationResult& c : o.checks) (c.pass ? s.passed : s.failed)++;
  }
  for (const Claim& claim : file.report.claims) {
    s.claims.push_back(EvaluateClaim(claim, metrics, not_applicable));
    const std::vector<ClaimAtPoint> points = ClaimByPoint(claim, file, metrics);
    for (const ClaimAtPoint& p : points) s.claims.back().holds_somewhere |= p.holds;
    s.claim_points.push_back(ClaimByPointLine(points));
    s.points.push_back(points);
  }
  s.verdict = OverallVerdict(s.claims);
  const fs::path root = out.ScenarioDir(file.name).dir();
  std::error_code ec;
  if (fs::is_directory(root, ec)) {
    for (const auto& e : fs::recursive_directory_iterator(root)) {
      // figures, not video frames; for a sweep the plots across it, not every run's figures
      const bool run_figure = e.path().parent_path() != root;
      if (e.path().extension() == ".png" && e.path().parent_path().filename() != "frames" &&
          !(run_figure && !file.sweep.empty())) {
        (run_figure ? s.run_images : s.images).push_back(fs::relative(e.path(), out.root()).string());
      }
    }
  }
  // the paper-layout figure leads; it is not repeated among the others
  if (const std::optional<PaperFigureSpec> paper = PaperFigureFor(file)) {
    const ScenarioFolder folder = out.ScenarioDir(file.name);
    if (fs::exists(folder.PaperFigure(paper->stem, "png"), ec)) {
      s.paper_png = fs::relative(folder.PaperFigure(paper->stem, "png"), out.root()).string();
      s.images.erase(std::remove(s.images.begin(), s.images.end(), s.paper_png), s.images.end());
    }
    if (fs::exists(folder.PaperFigure(paper->stem, "svg"), ec)) {
      s.paper_svg = fs::relative(folder.PaperFigure(paper->stem, "svg"), out.root()).string();
    }
    // the paper's figures of a combined one drawn apart (fig03, fig04) are its panels again
    for (const std::string& part : paper->parts) {
      const std::string png = fs::relative(folder.PaperFigure(part, "png"), out.root()).string();
      s.images.erase(std::remove(s.images.begin(), s.images.end(), png), s.images.end());
    }
    std::ifstream caption(folder.PaperFigure(paper->stem, "caption.txt"));
    std::getline(caption, s.paper_caption);
  }
  std::sort(s.images.begin(), s.images.end());
  std::sort(s.run_images.begin(), s.run_images.end());
  return s;
}

std::vector<const VariantOutcome*> Columns(const Section& s) {
  std::vector<const VariantOutcome*> columns;
  for (const VariantOutcome& o : *s.outcomes) {
    const auto& wanted = s.file->report.variants;
    if (wanted.empty() || std::find(wanted.begin(), wanted.end(), o.scenario.variant) != wanted.end()) {
      columns.push_back(&o);
    }
  }
  return columns;
}

std::vector<std::string> Rows(const Section& s, const std::vector<const VariantOutcome*>& columns) {
  if (!s.file->report.metrics.empty()) return s.file->report.metrics;
  return MetricDisplayOrder(columns);
}

// a value fixed by the model's structure reads "n/a", explained under the table (NotApplicableNotes)
std::string Cell(const VariantOutcome& o, const std::string& metric) {
  if (o.run.not_applicable.count(metric)) return "n/a";
  auto it = o.metrics.find(metric);
  return it == o.metrics.end() ? "—" : Number(it->second);
}

// "n/a: variant.metric: why", one per shown cell that is not applicable
std::vector<std::string> NotApplicableNotes(const Section& s, const std::vector<const VariantOutcome*>& columns) {
  std::vector<std::string> notes;
  for (const std::string& metric : Rows(s, columns)) {
    for (const VariantOutcome* o : columns) {
      auto it = o->run.not_applicable.find(metric);
      if (it != o->run.not_applicable.end()) notes.push_back(o->scenario.variant + "." + metric + ": " + it->second);
    }
  }
  return notes;
}

const char* ClaimLabel(const ClaimResult& c) {
  if (c.holds) return "holds";
  if (c.holds_somewhere) return "holds at some grid points only";
  if (!c.applicable) return "not applicable";
  return c.known ? "does not hold" : "not judged";
}

// Metric × variant, or for a sweep one table per metric along the grid.
std::string MetricTableMarkdown(const Section& s) {
  std::ostringstream md;
  if (!s.file->sweep.empty()) {
    for (const std::string& metric : SweepMetrics(*s.file, *s.outcomes)) {
      md << "\n" << SweepTableMarkdown(MakeSweepTable(*s.file, *s.outcomes, metric));
    }
    return md.str();
  }
  const auto columns = Columns(s);
  md << "\n| metric |";
  for (const VariantOutcome* o : columns) md << " " << o->scenario.variant << " |";
  md << "\n|---|";
  for (size_t i = 0; i < columns.size(); ++i) md << "---|";
  md << "\n";
  for (const std::string& metric : Rows(s, columns)) {
    md << "| " << metric << " |";
    for (const VariantOutcome* o : columns) md << " " << Cell(*o, metric) << " |";
    md << "\n";
  }
  const std::vector<std::string> notes = NotApplicableNotes(s, columns);
  if (!notes.empty()) md << "\n";
  for (const std::string& note : notes) md << "- n/a: " << note << "\n";
  return md.str();
}

std::string MetricTableHtml(const Section& s) {
  std::ostringstream h;
  if (!s.file->sweep.empty()) {
    for (const std::string& metric : SweepMetrics(*s.file, *s.outcomes)) {
      h << SweepTableHtml(MakeSweepTable(*s.file, *s.outcomes, metric));
    }
    return h.str();
  }
  const auto columns = Columns(s);
  h << "<table><tr><th>metric</th>";
  for (const VariantOutcome* o : columns) h << "<th>" << o->scenario.variant << "</th>";
  h << "</tr>\n";
  for (const std::string& metric : Rows(s, columns)) {
    h << "<tr><td>" << metric << "</td>";
    for (const VariantOutcome* o : columns) h << "<td>" << Cell(*o, metric) << "</td>";
    h << "</tr>\n";
  }
  h << "</table>\n";
  for (const std::string& note : NotApplicableNotes(s, columns)) h << "<p>n/a: " << Escape(note) << "</p>\n";
  return h.str();
}

std::string Markdown(const std::vector<Section>& sections) {
  std::ostringstream md;
  md << "# Reproduction of Ossadnik & Haddadin, \"Cross-coupling stiffness for natural goal-directed robot "
        "motion\"\n\n"
     << "Generated by `xstiff report` from the outputs beside this file. A **claim** is the paper's statement as a "
        "check on the metrics (judged, not gated); **expectations** are what `xstiff check` gates on (physics and "
        "documented findings). Metrics are defined in `docs/metrics.md`.\n\n"
     << "| figure | scenario | verdict | claims holding | expectations | paper-layout figure |\n|---|---|---|---|---|---|\n";
  for (const Section& s : sections) {
    const int holding = std::count_if(s.claims.begin(), s.claims.end(), [](const ClaimResult& c) { return c.holds; });
    md << "| " << Figures(s.file->report) << " | [" << s.file->name << "](#" << s.file->name << ") | "
       << VerdictName(s.verdict) << " | " << holding << "/" << s.claims.size() << " | " << s.passed << " passed, "
       << s.failed << " failed | " << (s.paper_png.empty() ? "—" : "[" + fs::path(s.paper_png).filename().string() + "](#" + s.file->name + ")")
       << " |\n";
  }
  for (const Section& s : sections) {
    const ReportSpec& r = s.file->report;
    md << "\n## <a id=\"" << s.file->name << "\"></a>" << Figures(r) << " — "
       << (r.title.empty() ? s.file->name : r.title) << "\n\n";
    if (!s.outcomes->empty() && !s.outcomes->front().scenario.description.empty()) {
      md << s.outcomes->front().scenario.description << "\n\n";
    }
    md << "**Verdict: " << VerdictName(s.verdict) << ".**\n\n";
    if (r.summary) md << FillResultsLine(*r.summary, *s.outcomes, s.points) << "\n\n";
    if (!s.paper_png.empty()) md << "![" << s.paper_png << "](" << s.paper_png << ")\n\n";
    if (!s.paper_png.empty() && !s.paper_caption.empty()) md << "*" << s.paper_caption << "*\n\n";
    for (size_t k = 0; k < s.claims.size(); ++k) {
      const ClaimResult& c = s.claims[k];
      md << "- *" << c.claim->text << "* — **" << ClaimLabel(c) << "**\n";
      if (!s.claim_points[k].empty()) md << "  - by grid point: " << s.claim_points[k] << "\n";
      for (const std::string& e : c.evidence) md << "  - " << e << "\n";
    }
    if (!r.note.empty()) md << "\n" << r.note << "\n";
    md << MetricTableMarkdown(s);
    md << "\nExpectations: " << s.passed << " passed, " << s.failed << " failed (`" << s.file->name
       << "/comparison.md`).\n";
    for (const std::string& image : s.images) md << "\n![" << image << "](" << image << ")\n";
    if (!s.run_images.empty()) {
      md << "\nEach run's own figures:";
      for (size_t k = 0; k < s.run_images.size(); ++k) {
        md << (k ? " · " : " ") << "[" << s.run_images[k] << "](" << s.run_images[k] << ")";
      }
      md << "\n";
    }
  }
  md << "\n---\nxstiff " << XSTIFF_VERSION << ", MuJoCo " << mj_versionString() << ", " << CpuArchitecture() << ".\n";
  return md.str();
}

std::string Html(const std::vector<Section>& sections) {
  std::ostringstream h;
  h << "<!doctype html><html><head><meta charset=\"utf-8\"><title>xstiff reproduction report</title><style>"
       "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em}"
       "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}"
       "td:first-child,th:first-child{text-align:left}.reproduced{color:#070}.partly{color:#a60}"
       ".not{color:#b00}img{max-width:100%}</style></head><body>\n"
    << "<h1>Reproduction of Ossadnik &amp; Haddadin, “Cross-coupling stiffness for natural goal-directed robot "
       "motion”</h1>\n<table><tr><th>figure</th><th>scenario</th><th>verdict</th><th>expectations</th><th>paper-layout figure</th></tr>\n";
  auto css = [](Verdict v) {
    return v == Verdict::kReproduced ? "reproduced" : v == Verdict::kPartly ? "partly" : "not";
  };
  for (const Section& s : sections) {
    h << "<tr><td>" << Figures(s.file->report) << "</td><td><a href=\"#" << s.file->name << "\">" << s.file->name
      << "</a></td><td class=\"" << css(s.verdict) << "\">" << VerdictName(s.verdict) << "</td><td>" << s.passed
      << " passed, " << s.failed << " failed</td><td>"
      << (s.paper_svg.empty() ? "—" : "<a href=\"#" + s.file->name + "\">" + fs::path(s.paper_svg).filename().string() + "</a>") << "</td></tr>\n";
  }
  h << "</table>\n";
  for (const Section& s : sections) {
    const ReportSpec& r = s.file->report;
    h << "<h2 id=\"" << s.file->name << "\">" << Figures(r) << " — " << Escape(r.title.empty() ? s.file->name : r.title)
      << "</h2>\n";
    h << "<p class=\"" << css(s.verdict) << "\"><b>Verdict: " << VerdictName(s.verdict) << ".</b></p>\n";
    if (r.summary) h << "<p>" << Escape(FillResultsLine(*r.summary, *s.outcomes, s.points)) << "</p>\n";
    if (!s.paper_svg.empty()) {
      h << "<figure><a href=\"" << s.paper_svg << "\"><img src=\"" << s.paper_svg << "\" alt=\"" << s.paper_svg
        << "\"></a>";
      if (!s.paper_caption.empty()) h << "<figcaption>" << Escape(s.paper_caption) << "</figcaption>";
      h << "</figure>\n";
    }
    h << "<ul>\n";
    for (size_t k = 0; k < s.claims.size(); ++k) {
      const ClaimResult& c = s.claims[k];
      h << "<li><i>" << Escape(c.claim->text) << "</i> — <b>" << ClaimLabel(c) << "</b><ul>";
      if (!s.claim_points[k].empty()) h << "<li>by grid point: " << Escape(s.claim_points[k]) << "</li>";
      for (const std::string& e : c.evidence) h << "<li>" << Escape(e) << "</li>";
      h << "</ul></li>\n";
    }
    h << "</ul>\n";
    if (!r.note.empty()) h << "<p>" << Escape(r.note) << "</p>\n";
    h << MetricTableHtml(s);
    for (const std::string& image : s.images) h << "<p><img src=\"" << image << "\" alt=\"" << image << "\"></p>\n";
    if (!s.run_images.empty()) {
      h << "<details><summary>Each run's own figures (" << s.run_images.size() << ")</summary>\n";
      for (const std::string& image : s.run_images) {
        h << "<p><img loading=\"lazy\" src=\"" << image << "\" alt=\"" << image << "\"></p>\n";
      }
      h << "</details>\n";
    }
  }
  h << "<hr><p>xstiff " << XSTIFF_VERSION << ", MuJoCo " << mj_versionString() << ", " << CpuArchitecture()
    << ".</p></body></html>\n";
  return h.str();
}

}  // namespace

void WriteReproductionReport(const OutputLayout& out, const std::vector<ScenarioFile>& files,
                             const std::vector<std::vector<VariantOutcome>>& outcomes) {
  std::vector<Section> sections;
  for (size_t f = 0; f < files.size(); ++f) sections.push_back(Build(out, files[f], outcomes[f]));
  // paper order: by first figure, files without figures last
  std::stable_sort(sections.begin(), sections.end(), [](const Section& a, const Section& b) {
    const int fa = a.file->report.figures.empty() ? 1000 : a.file->report.figures.front();
    const int fb = b.file->report.figures.empty() ? 1000 : b.file->report.figures.front();
    return fa < fb;
  });
  std::vector<ResultsTableRow> rows;
  for (const Section& s : sections) {
    if (const auto& row = s.file->report.readme) {
      rows.push_back({row->label, VerdictName(s.verdict), FillResultsLine(*row, *s.outcomes, s.points)});
    }
  }
  WriteFileAtomic(out.ResultsTableMd(), ResultsTableMarkdown(rows));
  WriteFileAtomic(out.ReportMd(), Markdown(sections));
  WriteFileAtomic(out.ReportHtml(), Html(sections));
}

}  // namespace xstiff
