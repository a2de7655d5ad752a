#include "number_text.h"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>

#include "common/errors.h"

namespace xstiff::cli {

std::vector<double> ParseList(const std::string& text, const std::string& option) {
  std::vector<double> values;
  size_t begin = 0;
  while (true) {
    const size_t comma = text.find(',', begin);
    const std::string item = text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
    char* end = nullptr;
    const double v = item.empty() ? 0 : std::strtod(item.c_str(), &end);
    if (item.empty()) {
      throw InputError(option + ": expected comma-separated numbers with no empty item (no leading, trailing or doubled "
                       "comma), got '" + text + "'");
    }
    if (*end != '\0' || std::isspace(static_cast<unsigned char>(item.front()))) {
      throw InputError(option + ": expected comma-separated numbers, got '" + text + "' ('" + item + "' is not a number)");
    }
    if (!std::isfinite(v)) {  // 1e309 overflows to inf; "inf" and "nan" read as themselves
      throw InputError(option + ": '" + item + "' is not a finite number (|x| above 1.8e308, inf or nan); expected a finite value");
    }
    values.push_back(v);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return values;
}

std::string ColumnNumber(double v, int precision) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(precision) << v;
  if (text.str().size() > 16) {  // beyond 1e9: scientific keeps the column
    text.str("");
    text << std::scientific << std::setprecision(6) << v;
  }
  return text.str();
}

}  // namespace xstiff::cli
