// What a scenario file tells the reproduction report: which paper figures it reproduces, the
// paper's claims as checks on the variants' metrics, and which metrics the table shows.
// Claims are judged, not gated: a claim that does not reproduce is a finding shown in the
// report; `expect` is what `xstiff check` gates on.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scenario/results_row.h"

namespace xstiff {

// One comparison on a variant's metric: value within [min, max], and/or value below (above)
// factor × the same metric of another variant.
struct ClaimCheck {
  std::string variant;
  std::string metric;
  std::optional<double> min, max;
  std::string below, above;  // another variant's name
  double factor = 1;
};

struct Claim {
  std::string text;                 // the paper's claim in one sentence
  std::vector<ClaimCheck> checks;   // all must hold for the claim to be reproduced
};

// The printed width of the paper-layout figures (docs/figures.md): IEEE's one column
// (3.5 in) or the text width across both columns (7.16 in). Text is 8 pt at that width.
enum class FigureWidth { kColumn, kText };

// A paper-layout figure the file asks for (docs/figures.md): an entry of `report: figures:`
// that is a map, not a number, e.g.
//   {paper: [3, 4], layout: joint_phases, file: fig03_04, parts: [fig03, fig04], variants: [coupled, uncoupled]}
struct PaperFigureDecl {
  std::vector<int> paper;              // the paper's figure numbers it shows (also in figures)
  std::string layout;                  // phase_plots | joint_phases | energy_transfer | throw | slingshot
  std::string file;                    // its file name without extension: fig03_04
  std::vector<std::string> parts;      // a file of its own per paper figure: [fig03, fig04]
  std::vector<std::string> variants;   // side by side, as written (a sweep's: at every grid point)
};

struct ReportSpec {
  std::vector<int> figures;            // paper figure numbers
  std::vector<PaperFigureDecl> paper_figures;  // the paper-layout figures it gets (none: none)
  FigureWidth figure_width = FigureWidth::kColumn;  // `figure_width: column | text`
  std::string title;
  std::vector<std::string> variants;   // table columns; empty = all
  std::vector<std::string> metrics;    // table rows; empty = all
  std::vector<Claim> claims;
  std::string note;                    // what the numbers mean beyond the claims
  std::optional<ResultsRow> readme;    // this file's row of the README's results table
  // a results paragraph, its numbers filled from the runs like readme's ({run.metric|P}), shown
  // under the verdict: the findings in words, with no number typed by hand
  std::optional<ResultsRow> summary;
};

}  // namespace xstiff
