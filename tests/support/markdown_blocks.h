// The fenced code blocks of a markdown file and the markers written above them, for the test
// that runs every documented example (tests/e2e/docs_examples_test.cc).
//
// A marker is an HTML comment on the line(s) directly above a fence (no blank line between):
//   <!-- not run: REASON -->            the whole block is not run
//   <!-- not run `PREFIX`: REASON -->   the block's command lines that start with PREFIX are not
//                                       run (`build/bin/` is ignored on both sides)
//   <!-- same as: PATH -->              the block is the text of PATH (from the repository root),
//                                       checked instead of run
//   <!-- base: PATH -->                 a YAML fragment of the scenario file PATH: merged into it
// A marker without a reason is an error, as is a `not run` prefix that matches no line.
#pragma once

#include <algorithm>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace xstiff::test {

struct NotRunMarker {
  std::string prefix;  // empty: the whole block
  std::string reason;
  int matched = 0;     // lines it covered (the runner counts them)
};

struct MarkdownBlock {
  std::string file;
  int line = 0;      // of the opening fence, 1-based
  std::string lang;  // the fence's info string: "", "sh", "yaml", ...
  std::vector<std::string> lines;
  std::vector<NotRunMarker> not_run;
  std::string same_as;
  std::string base;  // a YAML fragment's scenario file
  std::vector<std::string> errors;  // malformed markers, an unclosed fence

  bool WholeBlockNotRun() const {
    for (const NotRunMarker& m : not_run) {
      if (m.prefix.empty()) return true;
    }
    return false;
  }
  std::string Where() const { return file + ":" + std::to_string(line); }
};

// `build/bin/xstiff run x` and `xstiff run x` compare equal
inline std::string WithoutBuildDir(const std::string& text) {
  return text.rfind("build/bin/", 0) == 0 ? text.substr(10) : text;
}

inline std::string Trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// Parses one HTML comment line above a fence into `block`; other comments are left alone.
inline void ParseMarker(const std::string& comment, MarkdownBlock& block) {
  static const std::regex not_run(R"(^not run(?: `([^`]+)`)?:\s*(.*)$)");
  static const std::regex same_as(R"(^same as:\s*(\S*)\s*$)");
  static const std::regex base(R"(^base:\s*(\S*)\s*$)");
  std::smatch m;
  if (std::regex_match(comment, m, not_run)) {
    if (Trim(m[2]).empty()) block.errors.push_back("a `not run` marker without a reason");
    block.not_run.push_back({WithoutBuildDir(Trim(m[1])), Trim(m[2])});
  } else if (std::regex_match(comment, m, same_as)) {
    if (m[1].str().empty()) block.errors.push_back("a `same as` marker without a path");
    block.same_as = m[1];
  } else if (std::regex_match(comment, m, base)) {
    if (m[1].str().empty()) block.errors.push_back("a `base` marker without a path");
    block.base = m[1];
  } else if (comment.rfind("not run", 0) == 0 || comment.rfind("same as", 0) == 0 || comment.rfind("base", 0) == 0) {
    block.errors.push_back("malformed marker <!-- " + comment + " -->");
  }
}

// `unfenced`, if given, gets the line numbers of commands in indented code blocks (four spaces
// or a tab, outside any fence), which would otherwise escape the test: fence them.
inline std::vector<MarkdownBlock> ParseMarkdownBlocks(const std::string& file, const std::string& text,
                                                      std::vector<int>* unfenced = nullptr) {
  static const std::regex open(R"(^\s*```\s*([A-Za-z0-9_+-]*)\s*$)");
  static const std::regex indented_command(R"(^(    |\t)\s*(build/bin/)?xstiff\s.*)");
  static const std::regex comment(R"(^\s*<!--\s*(.*?)\s*-->\s*$)");
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);

  std::vector<MarkdownBlock> blocks;
  for (size_t i = 0; i < lines.size(); ++i) {
    std::smatch m;
    if (unfenced && std::regex_match(lines[i], indented_command)) unfenced->push_back(static_cast<int>(i) + 1);
    if (!std::regex_match(lines[i], m, open)) continue;
    MarkdownBlock block;
    block.file = file;
    block.line = static_cast<int>(i) + 1;
    block.lang = m[1];
    // the markers: the comment lines directly above, nearest last
    for (size_t j = i; j > 0 && std::regex_match(lines[j - 1], m, comment); --j) ParseMarker(m[1], block);
    std::reverse(block.not_run.begin(), block.not_run.end());  // in the page's order
    size_t k = i + 1;
    for (; k < lines.size() && Trim(lines[k]) != "```"; ++k) block.lines.push_back(lines[k]);
    if (k == lines.size()) block.errors.push_back("the fence is never closed");
    blocks.push_back(block);
    i = k;
  }
  return blocks;
}

}  // namespace xstiff::test
