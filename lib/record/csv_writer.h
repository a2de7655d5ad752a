// CSV of a recording: a header row of column names, then one row per sample. Numbers are
// printed shortest round-trip (std::to_chars), so parsing them back gives the same doubles and
// the bytes do not depend on locale or thread count.
#pragma once

#include <string>

#include "record/recording.h"

namespace xstiff {

std::string RecordingCsv(const Recording& rec);

// Shortest round-trip text of a double ("nan", "inf", "-inf" for non-finite values).
std::string FormatDouble(double value);

}  // namespace xstiff
