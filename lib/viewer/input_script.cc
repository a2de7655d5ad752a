#include "viewer/input_script.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "common/errors.h"
#include "common/input_file.h"
#include "common/join.h"

namespace xstiff {
namespace {

struct Word {
  std::string text;
  size_t column = 0;  // 1-based
};

std::vector<Word> Words(const std::string& line) {
  std::vector<Word> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i >= line.size()) break;
    const size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    words.push_back({line.substr(start, i - start), start + 1});
  }
  return words;
}

[[noreturn]] void Fail(const std::string& file, int line, size_t column, const std::string& what) {
  throw InputError(file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": script: " + what);
}

double Number(const Word& w, const std::string& file, int line, const char* what) {
  char* end = nullptr;
  const double v = std::strtod(w.text.c_str(), &end);
  if (end != w.text.c_str() + w.text.size() || !std::isfinite(v)) {
    Fail(file, line, w.column, std::string("expected ") + what + ", got '" + w.text + "'");
  }
  return v;
}

}  // namespace

const std::vector<std::string>& ScriptKeyNames() {
  static const std::vector<std::string> names = {"space", "s", "r", "v", "h", "p", "n", "q", "escape",
                                                 "1", "2", "3", "4", "5", "6", "7", "8", "9"};
  return names;
}

std::vector<ScriptEvent> ParseInputScript(const std::string& text, const std::string& file) {
  const std::string dir = std::filesystem::path(file).parent_path().string();
  std::vector<ScriptEvent> events;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  const std::vector<std::string> actions = {"press", "move", "release", "rpress", "rrelease", "key", "screenshot", "quit"};
  while (std::getline(in, line)) {
    ++number;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    const std::vector<Word> w = Words(line);
    if (w.empty()) continue;
    ScriptEvent e;
    e.line = number;
    e.time = Number(w[0], file, number, "a time (s)");
    if (e.time < 0) Fail(file, number, w[0].column, "expected a time >= 0 s");
    if (!events.empty() && e.time < events.back().time) Fail(file, number, w[0].column, "times must not decrease");
    if (w.size() < 2) Fail(file, number, w[0].column + w[0].text.size(), "expected an action: " + Join(actions, ", "));
    const std::string& a = w[1].text;
    size_t arguments = 0;
    if (a == "press" || a == "move" || a == "rpress") {
      e.action = a == "press" ? ScriptAction::kPress : a == "move" ? ScriptAction::kMove : ScriptAction::kRightPress;
      arguments = 2;
    } else if (a == "release" || a == "rrelease" || a == "quit") {
      e.action = a == "release" ? ScriptAction::kRelease : a == "rrelease" ? ScriptAction::kRightRelease : ScriptAction::kQuit;
    } else if (a == "key" || a == "screenshot") {
      e.action = a == "key" ? ScriptAction::kKey : ScriptAction::kScreenshot;
      arguments = 1;
    } else {
      Fail(file, number, w[1].column, "unknown action '" + a + "'; expected one of: " + Join(actions, ", "));
    }
    if (w.size() != 2 + arguments) {
      const size_t column = w.size() > 2 + arguments ? w[2 + arguments].column : line.size() + 1;
      Fail(file, number, column, "'" + a + "' takes " + std::to_string(arguments) + " argument(s)" +
                                     (arguments == 2 ? ": X Y (pixels)" : arguments == 1 ? (a == "key" ? ": a key name" : ": a PNG file") : ""));
    }
    if (arguments == 2) {
      e.x = Number(w[2], file, number, "a pixel x");
      e.y = Number(w[3], file, number, "a pixel y");
    }
    if (e.action == ScriptAction::kKey) {
      e.text = w[2].text;
      bool known = false;
      for (const std::string& k : ScriptKeyNames()) known |= k == e.text;
      if (!known) Fail(file, number, w[2].column, "unknown key '" + e.text + "'; expected one of: " + Join(ScriptKeyNames(), ", "));
    }
    if (e.action == ScriptAction::kScreenshot) {
      const std::filesystem::path p(w[2].text);
      e.text = p.is_absolute() || dir.empty() ? p.string() : (std::filesystem::path(dir) / p).string();
    }
    events.push_back(e);
  }
  return events;
}

std::vector<ScriptEvent> ReadInputScript(const std::string& path) {
  CheckInputPath(path, "input script");
  return ParseInputScript(ReadInputFile({path, "input script"}), path);
}

}  // namespace xstiff
