// A scenario file's `sweep:` grid: axes of values that expand every variant into one named
// run per grid point (docs/scenarios.md, "Sweeps"). The expanded runs are ordinary variants;
// these records let comparisons and the report lay the metrics out along the axes.
#pragma once

#include <string>
#include <vector>

namespace xstiff {

struct SweepAxis {
  std::string name;                  // label in run names and tables: "lambda", "T"
  std::vector<std::string> labels;   // one per value, in file order
  std::vector<double> values;        // the values as numbers, for plots (NaN: not a number)
};

// Where one expanded run sits on the grid.
struct SweepCoordinate {
  std::string axis;
  std::string label;
  double value = 0;  // NaN when the value is not a number
};

// "lambda=10_T=0.5": the grid point's part of a run name.
std::string SweepPointLabel(const std::vector<SweepCoordinate>& point);

// The name of variant `base` at a grid point: "c_lambda=10_T=0.5", or the point label alone
// when the file has no variants of its own.
std::string SweepRunName(const std::string& base, const std::string& point_label);

}  // namespace xstiff
