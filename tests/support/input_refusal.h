// The InputError message of reading `path` through common/input_file.h, or "" if it was read:
// shared by the two halves of the InputFile tests (tests/unit/common, tests/e2e).
#pragma once

#include <cstddef>
#include <string>

#include "common/errors.h"
#include "common/input_file.h"

namespace xstiff::test {

inline std::string Refusal(const std::string& path, std::size_t max_bytes = 1 << 20,
                           InputContent content = InputContent::kText) {
  try {
    ReadInputFile({path, "scenario file", max_bytes, content});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace xstiff::test
