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

struct ReportSpec {
  std::vector<int> figures;            // paper figure numbers
  FigureWidth figure_width = FigureWidth::kColumn;  // `figure_width: column | text`
  std::string title;
  std::vector<std::string> variants;   // table columns; empty = all
  std::vector<std::string> metrics;    // table rows; empty = all
  std::vector<Claim> claims;
  std::string note;                    // what the numbers mean beyond the claims
  std::optional<ResultsRow> readme;    // this file's row of the README's results table
};

}  // namespace xstiff
