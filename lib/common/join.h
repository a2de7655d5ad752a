// "a, b, c": names joined for messages.
#pragma once

#include <string>
#include <vector>

namespace xstiff {

inline std::string Join(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : separator) + item;
  return out;
}

}  // namespace xstiff
