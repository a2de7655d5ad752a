#include "record/csv_writer.h"

#include <charconv>
#include <cmath>

#include "common/cancellation.h"

namespace xstiff {

std::string FormatDouble(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string RecordingCsv(const Recording& rec) {
  std::string out;
  const size_t cols = rec.columns().size();
  out.reserve((rec.rows() + 1) * cols * 20);
  for (size_t c = 0; c < cols; ++c) out += (c ? "," : "") + rec.columns()[c];
  out += '\n';
  char buffer[32];
  for (size_t r = 0; r < rec.rows(); ++r) {
    // millions of rows take seconds: a signal must not wait for the whole file
    if (r % 4096 == 0) ThrowIfInterrupted(" while formatting a time series; nothing written for this run");
    for (size_t c = 0; c < cols; ++c) {
      if (c) out += ',';
      const double v = rec.at(r, c);
      if (std::isfinite(v)) {
        const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
        out.append(buffer, result.ptr);
      } else {
        out += FormatDouble(v);
      }
    }
    out += '\n';
  }
  return out;
}

}  // namespace xstiff
