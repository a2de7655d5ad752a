#include "scenario/replay_file.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "common/errors.h"
#include "common/input_file.h"
#include "scenario/yaml_reader.h"

namespace xstiff {
namespace {

constexpr std::size_t kMaxReplayBytes = 64u << 20;  // a 10-minute drag at 1 kHz is ≈ 60 MiB

[[noreturn]] void FailAt(const std::string& file, size_t line, size_t column, const std::string& what) {
  throw InputError(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": replay row: " + what);
}

// fields of one line split at commas, with the column (1-based) where each starts
std::vector<std::pair<std::string, size_t>> Fields(const std::string& line) {
  std::vector<std::pair<std::string, size_t>> fields;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    fields.emplace_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start), start + 1);
    if (comma == std::string::npos) return fields;
    start = comma + 1;
  }
}

double FiniteNumber(const std::pair<std::string, size_t>& field, const std::string& file, size_t line, const char* name) {
  const char* begin = field.first.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (field.first.empty() || end != begin + field.first.size() || !std::isfinite(v)) {
    FailAt(file, line, field.second, std::string(name) + ": expected a finite number, got '" + field.first + "'");
  }
  return v;
}

}  // namespace

std::vector<ReplayRow> ParseReplayRows(const std::string& text, const std::string& file, const mjModel* m) {
  // a byte-order mark (a spreadsheet's "CSV UTF-8") is invisible in an editor: named as such,
  // not as a header that looks right but does not match
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) {
    FailAt(file, 1, 1, "the file starts with a UTF-8 byte-order mark (bytes EF BB BF) before the header; save it as "
                       "plain UTF-8 without a BOM");
  }
  if (text.compare(0, 2, "\xFF\xFE") == 0 || text.compare(0, 2, "\xFE\xFF") == 0) {
    FailAt(file, 1, 1, "the file starts with a UTF-16 byte-order mark; save it as plain UTF-8 without a BOM");
  }
  std::vector<ReplayRow> rows;
  std::istringstream in(text);
  std::string line;
  size_t number = 0;
  bool header = false;
  static const char* kNames[] = {"time", "body", "point:x", "point:y", "point:z", "f_ext:x", "f_ext:y", "f_ext:z"};
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line != kReplayHeader) FailAt(file, number, 1, std::string("expected the header ") + kReplayHeader);
      header = true;
      continue;
    }
    const auto fields = Fields(line);
    if (fields.size() != 8) {
      FailAt(file, number, 1, "expected 8 fields (" + std::string(kReplayHeader) + "), got " + std::to_string(fields.size()));
    }
    ReplayRow row;
    row.time = FiniteNumber(fields[0], file, number, kNames[0]);
    if (row.time < 0) FailAt(file, number, fields[0].second, "time: expected a time >= 0 s");
    if (!rows.empty() && !(row.time > rows.back().time)) {
      FailAt(file, number, fields[0].second, "time: expected times to increase row by row");
    }
    row.body = fields[1].first;
    if (row.body.empty()) FailAt(file, number, fields[1].second, "body: expected a body name");
    if (m && mj_name2id(m, mjOBJ_BODY, row.body.c_str()) < 0) {
      FailAt(file, number, fields[1].second, "body: unknown body '" + row.body + "'");
    }
    for (int a = 0; a < 3; ++a) row.point[a] = FiniteNumber(fields[2 + a], file, number, kNames[2 + a]);
    for (int a = 0; a < 3; ++a) row.force[a] = FiniteNumber(fields[5 + a], file, number, kNames[5 + a]);
    rows.push_back(row);
  }
  if (!header) FailAt(file, number + 1, 1, std::string("the file is empty; expected the header ") + kReplayHeader);
  return rows;
}

std::string ReplayFileText(const std::vector<ReplayRow>& rows) {
  std::string text = std::string(kReplayHeader) + "\n";
  char buffer[64];
  auto number = [&](double v) {
    std::snprintf(buffer, sizeof buffer, ",%.17g", v);
    text += buffer;
  };
  for (const ReplayRow& row : rows) {
    std::snprintf(buffer, sizeof buffer, "%.17g", row.time);
    text += buffer;
    text += "," + row.body;
    for (double v : row.point) number(v);
    for (double v : row.force) number(v);
    text += "\n";
  }
  return text;
}

std::string ReplayFileName(size_t index) { return index == 0 ? "hand.csv" : "hand" + std::to_string(index + 1) + ".csv"; }

// `- replay: {file}` (interactions_section.cc): n the replay's map; dir the folder a relative
// file name resolves from ("" = the working folder)
ReplaySpec ParseReplay(const YamlReader& r, const YAML::Node& n, const std::string& path, const mjModel* m,
                       const std::string& dir) {
  r.RejectUnknownKeys(n, path, {"file"});
  if (!n["file"]) r.Fail(n, path + ".file", "missing required key: the replay file (CSV: " + std::string(kReplayHeader) + ")");
  const std::string name = r.Name(n["file"], path + ".file");
  namespace fs = std::filesystem;
  ReplaySpec spec;
  spec.file = fs::path(name).is_absolute() || dir.empty() ? name : (fs::path(dir) / name).lexically_normal().string();
  const std::string text = r.Located(n["file"], path + ".file", [&] {
    CheckInputPath(spec.file, "replay file");
    return ReadInputFile({spec.file, "replay file", kMaxReplayBytes});
  });
  spec.rows = ParseReplayRows(text, spec.file, m);
  return spec;
}

}  // namespace xstiff
