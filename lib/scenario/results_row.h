// A scenario file's row of the README's results table (report.readme): a label and a line of
// text whose numbers are placeholders filled from the runs' metrics by `xstiff report`
// (report/results_table.h), so no number in the README is typed by hand (issue 25, 6).
//
//   {RUN.METRIC}       one run's metric        {coupled.freq_spread}, {u_lambda=50_T=1.0.ee_speed_final}
//   {max VAR.METRIC}   the largest over the runs VAR names (a variant, or with a sweep, the
//   {min VAR.METRIC}   variant at every grid point)
//   {holds N}          claim N (1-based) of a sweep: "12 of 12" grid points it holds at
//   {upto N}           the last grid point up to which claim N holds at every point ("noise=0.05")
// A number is printed with 2 significant digits; `|P` asks for P (1-6): {coupled.omega_common|3}.
// RUN splits from METRIC at the last '.' (run names of a sweep hold dots, metric names do not).
#pragma once

#include <string>
#include <vector>

namespace xstiff {

struct ResultsField {
  enum class Kind { kText, kValue, kMax, kMin, kHolds, kUpTo };
  Kind kind = Kind::kText;
  std::string text;            // kText: the literal text
  std::string run, metric;     // kValue: one run; kMax/kMin: the variant as written
  int claim = 0;               // kHolds/kUpTo: 0-based claim index
  int digits = 2;
};

struct ResultsRow {
  std::string label;                 // the table's first column: "Fig. 2, Eq. (1)"
  std::vector<ResultsField> numbers; // the parsed line
  std::string source;                // the line as written
};

// Splits `line` into text and fields; "" on success, else what is wrong (the field as written).
std::string ParseResultsLine(const std::string& line, std::vector<ResultsField>& out);

}  // namespace xstiff
