// Numbers as `xstiff modes` reads them from its flags and writes them in its tables.
#pragma once

#include <string>
#include <vector>

namespace xstiff::cli {

// Comma-separated numbers, strictly: every item a whole finite number (strtod, nothing left
// over), no empty item anywhere, so "50," and ",50" and "50,,20" are refused, not read as 50.
// Throws InputError starting with `option`.
std::vector<double> ParseList(const std::string& text, const std::string& option);

// v fixed with `precision` digits, or scientific beyond 1e9 so that it keeps a table's
// 16-character column (a 7-DoF diag(K) with λ above 1e8 (1/s²) must not run into the next).
std::string ColumnNumber(double v, int precision);

// A predicted freq_spread this small is round-off: one frequency.
constexpr double kSingleFrequencyTolerance = 1e-6;

}  // namespace xstiff::cli
