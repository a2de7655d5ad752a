#include "scenario/results_row.h"

#include <cctype>

namespace xstiff {
namespace {

bool AllDigits(const std::string& s) {
  if (s.empty() || s.size() > 3) return false;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

// one "{...}" body into a field; "" or the error
std::string ParseField(std::string body, ResultsField& f) {
  const std::string written = "{" + body + "}";
  if (const size_t bar = body.rfind('|'); bar != std::string::npos) {
    const std::string digits = body.substr(bar + 1);
    if (!AllDigits(digits) || std::stoi(digits) < 1 || std::stoi(digits) > 6) {
      return written + ": expected |P with P the significant digits, 1 to 6";
    }
    f.digits = std::stoi(digits);
    body = body.substr(0, bar);
  }
  f.kind = ResultsField::Kind::kValue;
  for (const auto& [word, kind] : {std::pair{"max ", ResultsField::Kind::kMax}, std::pair{"min ", ResultsField::Kind::kMin},
                                   std::pair{"holds ", ResultsField::Kind::kHolds}, std::pair{"upto ", ResultsField::Kind::kUpTo}}) {
    if (body.rfind(word, 0) == 0) {
      f.kind = kind;
      body = body.substr(std::string(word).size());
    }
  }
  if (f.kind == ResultsField::Kind::kHolds || f.kind == ResultsField::Kind::kUpTo) {
    if (!AllDigits(body) || std::stoi(body) < 1) return written + ": expected a claim number, 1 for the first";
    f.claim = std::stoi(body) - 1;
    return "";
  }
  const size_t dot = body.rfind('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == body.size()) {
    return written + ": expected {RUN.METRIC}, {max VARIANT.METRIC}, {min VARIANT.METRIC}, {holds N} or {upto N}";
  }
  f.run = body.substr(0, dot);
  f.metric = body.substr(dot + 1);
  return "";
}

}  // namespace

std::string ParseResultsLine(const std::string& line, std::vector<ResultsField>& out) {
  out.clear();
  std::string text;
  for (size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '}') return "a '}' without its '{' at character " + std::to_string(i + 1);
    if (line[i] != '{') {
      text += line[i];
      continue;
    }
    const size_t end = line.find('}', i);
    if (end == std::string::npos) return "a '{' without its '}' at character " + std::to_string(i + 1);
    if (!text.empty()) out.push_back({ResultsField::Kind::kText, text, "", "", 0, 2});
    text.clear();
    ResultsField f;
    const std::string error = ParseField(line.substr(i + 1, end - i - 1), f);
    if (!error.empty()) return error;
    out.push_back(f);
    i = end;
  }
  if (!text.empty()) out.push_back({ResultsField::Kind::kText, text, "", "", 0, 2});
  return "";
}

}  // namespace xstiff
