// Documented means tested (issue 25, 4): every fenced code block of README.md and docs/*.md
// (found at run time, so a new page or block is never left out) is run, checked against the
// file it quotes, or carries a marker with its reason (tests/support/markdown_blocks.h):
//
//   ```yaml with a top-level `model:`  a complete scenario: loaded in process, then run through
//                                      `xstiff check` as a file of scenarios/ in a temporary tree
//                                      (models/ beside it): it loads and its expectations hold
//   ```yaml without one                 a fragment: its top-level keys replace those of a small
//                                      double-pendulum scenario (kFragmentBase, 1 s), or of the
//                                      file a `base:` marker names; loaded, then `xstiff run`
//   any other block                     its lines are commands: `build/bin/xstiff ...` and
//                                      `xstiff ...` run with the built CLI and must exit 0;
//                                      every other line (ctest, cmake, `bash scripts/...`, whose
//                                      scripts install, build or run for minutes, and are not
//                                      run here) must be covered by a `not run` marker
// A YAML block with an optimal-control or robot run (Ipopt solves, seconds each) is loaded only,
// and counted so.
//
// The commands of one page run in order in one temporary working folder, so a command may read
// what an earlier one wrote (`batch --out X`, then `report X`). How a documented command is
// changed to run here, and nothing else:
//   - a relative path that names nothing in the working folder is read from the repository root
//   - outputs (`--out X`, `--record X`, adapt's OUT, `2> F`) go to the working folder: relative
//     ones as written, absolute ones under it (/tmp/x -> WORK/tmp/x, and so where later read)
//   - `xstiff run` without --out gets `--out renders` (its default, but in the working folder)
//   - ~/mujoco_menagerie/ (docs/byo.md's checkout) is tests/menagerie/, the published files
//     in the same layout
// A line with ; | & $ ( ) or backticks is refused: run it as separate lines or mark it. An
// xstiff command in an indented (unfenced) code block fails the test: fence it.
// Tier: e2e (it starts the CLI and writes files; docs/testing.md): 16-29 s on two cores (alone,
// and inside `ctest -L 'unit|e2e' -j2` beside other builds; 2026-12-24). What would take
// minutes is marked in the docs, not run here: the whole paper set (check or batch of
// scenarios/: the paper tier's Cli.ShippedPaperScenariosPassCheck), --render (software GL,
// 2-3 min a scenario), bench, and view (a display and a person).
#include <glob.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "markdown_blocks.h"
#include "scenario/scenario.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

// the scenario a YAML fragment is merged into: Fig. 2's setup, 1 s
constexpr const char* kFragmentBase = R"(name: doc_fragment
model: ../models/double_pendulum.xml
duration: 1.0
gravity: false
cancel_bias: true
initial: {q: [0, 0], qd: [3, -2]}
variants:
  coupled:
    stiffness: {law: scaled_inertia, lambda: 50, mode: configuration}
  uncoupled:
    stiffness: {law: diagonal, k: 50}
)";

constexpr int kCommandSeconds = 180;  // a guard against a hang, not a measurement

struct Tally {
  int blocks_run = 0, blocks_loaded_only = 0, blocks_same_as = 0, blocks_marked = 0;
  int commands_run = 0, lines_marked = 0;
  std::vector<std::string> marked;  // where and why, for the summary
};

bool Matches(const std::string& pattern) {
  glob_t g;
  const bool found = ::glob(pattern.c_str(), 0, nullptr, &g) == 0 && g.gl_pathc > 0;
  ::globfree(&g);
  return found;
}

// Splits at unquoted blanks; quotes stay in the tokens (the shell removes them).
std::vector<std::string> Tokenize(const std::string& line) {
  std::vector<std::string> tokens;
  std::string token;
  char quote = 0;
  for (char c : line) {
    if (quote) {
      quote = c == quote ? 0 : quote;
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == ' ' || c == '\t') {
      if (!token.empty()) tokens.push_back(token);
      token.clear();
      continue;
    }
    token += c;
  }
  if (!token.empty()) tokens.push_back(token);
  return tokens;
}

// A line without its shell comment (an unquoted # at the start or after a blank).
std::string WithoutComment(const std::string& line) {
  char quote = 0;
  for (size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quote) {
      quote = c == quote ? 0 : quote;
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
      return test::Trim(line.substr(0, i));
    }
  }
  return test::Trim(line);
}

bool HasShellOperator(const std::string& line) {
  char quote = 0;
  for (char c : line) {
    if (quote) {
      quote = c == quote ? 0 : quote;
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (std::string(";|&$()`").find(c) != std::string::npos) {
      return true;
    }
  }
  return false;
}

bool IsQuoted(const std::string& token) { return token.find_first_of("'\"") != std::string::npos; }

// Runs one page's commands in its working folder, rewriting paths as the header says.
class CommandRunner {
 public:
  explicit CommandRunner(fs::path work) : work_(std::move(work)) {}

  // The shell line for a documented xstiff command, or an empty string and `error`.
  std::string Rewrite(const std::vector<std::string>& tokens, std::string& error) {
    std::string line = std::string(XSTIFF_CLI);
    const std::string verb = tokens.size() > 1 ? tokens[1] : "";
    bool has_out = false;
    int positional = 0;
    for (size_t i = 1; i < tokens.size() && error.empty(); ++i) {
      const std::string& t = tokens[i];
      const bool takes_output = t == "--out" || t == "--record" || t == "2>" || t == ">";
      if (takes_output && i + 1 < tokens.size()) {
        has_out |= t == "--out";
        line += " " + t + " " + Output(tokens[++i], error);
      } else if (i == 1 || t[0] == '-') {
        line += " " + t;
      } else {
        ++positional;
        line += " " + (verb == "adapt" && positional == 2 ? Output(t, error) : Input(t));
      }
    }
    if (verb == "run" && !has_out) line += " --out renders";
    return error.empty() ? line : "";
  }

  test::CliResult Run(const std::string& line) {
    return test::RunShell("cd '" + work_.string() + "' && timeout -k 5 " + std::to_string(kCommandSeconds) + " " +
                          line + " 2>&1 </dev/null");
  }

 private:
  std::string Output(const std::string& t, std::string& error) {
    if (IsQuoted(t) || t[0] == '~' || t.find("..") != std::string::npos) {
      error = "output path " + t + " cannot be moved into the working folder";
      return "";
    }
    std::string local = t;
    if (t[0] == '/') {
      local = (work_ / t.substr(1)).string();
      std::string key = t;
      while (key.size() > 1 && key.back() == '/') key.pop_back();
      moved_[key] = local;
    }
    fs::create_directories((work_ / local).parent_path());
    return local;
  }

  std::string Input(const std::string& t) const {
    if (IsQuoted(t)) return t;
    const std::string menagerie = "~/mujoco_menagerie/";
    if (t.rfind(menagerie, 0) == 0) return test::SourcePath("tests/menagerie/" + t.substr(menagerie.size()));
    if (t[0] == '/') {
      for (const auto& [from, to] : moved_) {
        if (t == from || t.rfind(from + "/", 0) == 0) return to + t.substr(from.size());
      }
      return t;
    }
    if (Matches((work_ / t).string())) return t;
    if (Matches(test::SourcePath(t))) return test::SourcePath(t);
    return t;
  }

  fs::path work_;
  std::map<std::string, std::string> moved_;  // absolute output path -> where it went
};

// A block's logical lines (continuations joined), without comments and blank lines.
std::vector<std::string> LogicalLines(const test::MarkdownBlock& block) {
  std::vector<std::string> lines;
  std::string pending;
  for (const std::string& raw : block.lines) {
    std::string l = test::Trim(raw);
    const bool continues = !l.empty() && l.back() == '\\';
    if (continues) l.pop_back();
    pending += (pending.empty() ? "" : " ") + l;
    if (continues) continue;
    const std::string command = WithoutComment(pending);
    if (!command.empty()) lines.push_back(command);
    pending.clear();
  }
  if (!pending.empty()) lines.push_back(WithoutComment(pending));
  return lines;
}

std::string JoinLines(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  return text;
}

// The fragment's top-level keys replace the base's.
std::string MergeInto(const std::string& base_text, const std::string& fragment) {
  static const std::regex key(R"(^([A-Za-z_][A-Za-z0-9_.]*)\s*:.*)");
  std::set<std::string> replaced;
  std::istringstream in(fragment);
  std::smatch m;
  for (std::string l; std::getline(in, l);) {
    if (std::regex_match(l, m, key)) replaced.insert(m[1]);
  }
  std::string merged;
  bool keep = true;
  std::istringstream base(base_text);
  for (std::string l; std::getline(base, l);) {
    if (std::regex_match(l, m, key)) keep = !replaced.count(m[1]);
    if (keep) merged += l + "\n";
  }
  return merged + fragment;
}

class DocsExamples : public ::testing::Test {
 protected:
  void SetUp() override {
    yaml_dir_ = test::TempDir("docs_yaml");
    fs::create_directories(yaml_dir_ / "scenarios");
    fs::create_directory_symlink(test::SourcePath("models"), yaml_dir_ / "models");
  }

  // Loads the block in process (every check the loader makes, the model's included), then runs
  // it with the CLI if every run is a free simulation; an optimal-control or virtual-coupling
  // run (Ipopt solves, a robot) is loaded only, and counted so.
  void RunYaml(const test::MarkdownBlock& block) {
    const std::string text = JoinLines(block.lines);
    const bool complete = std::regex_search(text, std::regex(R"((^|\n)model\s*:)"));
    const std::vector<std::string> lines = LogicalLines(block);
    if (!complete && !lines.empty() && lines.front().rfind("- ", 0) == 0) {
      ADD_FAILURE() << block.Where() << ": a YAML list cannot be merged into a scenario: mark it "
                    << "<!-- not run: reason -->";
      return;
    }
    const std::string base = block.base.empty() ? kFragmentBase : test::ReadText(test::SourcePath(block.base));
    EXPECT_FALSE(base.empty()) << block.Where() << ": base " << block.base << ": no such file";
    const std::string scenario = complete ? text : MergeInto(base, text);
    // as if it were a file of scenarios/ (where the page's model paths point from)
    const std::string name = fs::path(block.file).stem().string() + "_L" + std::to_string(block.line);
    bool free_simulation = true;
    try {
      for (const Scenario& s : LoadScenarioText(scenario, test::SourcePath("scenarios/" + name + ".yaml")).variants) {
        free_simulation &= !s.optimal_control() && !s.virtual_coupling();
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << block.Where() << ": the " << (complete ? "scenario" : "fragment, merged,")
                    << " does not load: " << e.what() << "\n" << scenario;
      return;
    }
    ++tally_.blocks_run;
    if (!free_simulation) {
      ++tally_.blocks_loaded_only;
      tally_.marked.push_back(block.Where() + ": loaded, not run: an optimal-control or robot run");
      return;
    }
    const fs::path file = yaml_dir_ / "scenarios" / (name + ".yaml");
    test::WriteText(file, scenario);
    const std::string verb = complete ? "check " : "run ";
    const test::CliResult r = test::RunCliBounded(
        verb + file.string() + " --out " + (yaml_dir_ / "out").string() + " --jobs 2", kCommandSeconds);
    EXPECT_EQ(r.exit_code, 0) << block.Where() << ": fails `xstiff " << verb << "`:\n" << scenario << r.output;
  }

  void RunCommands(test::MarkdownBlock block, CommandRunner& runner) {  // a copy: it counts the markers' lines
    int run = 0;
    for (const std::string& line : LogicalLines(block)) {
      test::NotRunMarker* marker = nullptr;
      for (test::NotRunMarker& m : block.not_run) {
        if (test::WithoutBuildDir(line).rfind(m.prefix, 0) == 0) marker = &m;
      }
      if (marker) {
        ++marker->matched;
        ++tally_.lines_marked;
        continue;
      }
      const std::vector<std::string> tokens = Tokenize(line);
      if (tokens[0] != "build/bin/xstiff" && tokens[0] != "xstiff") {
        ADD_FAILURE() << block.Where() << ": `" << line << "` is not an xstiff command: mark it "
                      << "<!-- not run `" << tokens[0] << "`: reason --> or the block <!-- not run: reason -->";
        continue;
      }
      if (HasShellOperator(line)) {
        ADD_FAILURE() << block.Where() << ": `" << line << "` is a compound shell line: split it or mark it";
        continue;
      }
      std::string error;
      const std::string shell = runner.Rewrite(tokens, error);
      if (!error.empty()) {
        ADD_FAILURE() << block.Where() << ": `" << line << "`: " << error;
        continue;
      }
      const auto start = std::chrono::steady_clock::now();
      const test::CliResult r = runner.Run(shell);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      std::cout << "  " << block.Where() << "  " << line << "  (" << seconds << " s, exit " << r.exit_code << ")\n";
      EXPECT_EQ(r.exit_code, 0) << block.Where() << ": `" << line << "` ran as\n  " << shell << "\n" << r.output;
      ++run;
    }
    for (const test::NotRunMarker& m : block.not_run) {
      EXPECT_GT(m.matched, 0) << block.Where() << ": the marker `not run `" << m.prefix
                              << "`` matches no line of the block";
      if (m.matched > 0) tally_.marked.push_back(block.Where() + " `" + m.prefix + "`: " + m.reason);
    }
    if (run == 0) {
      ADD_FAILURE() << block.Where() << ": nothing in this block runs: mark it <!-- not run: reason -->";
      return;
    }
    tally_.commands_run += run;
    ++tally_.blocks_run;
  }

  void CheckSameAs(const test::MarkdownBlock& block) {
    const std::string file = test::ReadText(test::SourcePath(block.same_as));
    EXPECT_FALSE(file.empty()) << block.Where() << ": same as " << block.same_as << ": no such file";
    EXPECT_NE(file.find(JoinLines(block.lines)), std::string::npos)
        << block.Where() << ": the block is no longer the text of " << block.same_as;
    ++tally_.blocks_same_as;
  }

  fs::path yaml_dir_;
  Tally tally_;
};

TEST_F(DocsExamples, EveryBlockRunsOrIsMarked) {
  std::vector<std::string> pages = {"README.md"};
  for (const auto& entry : fs::directory_iterator(test::SourcePath("docs"))) {
    if (entry.path().extension() == ".md") pages.push_back("docs/" + entry.path().filename().string());
  }
  std::sort(pages.begin() + 1, pages.end());
  ASSERT_GT(pages.size(), 10u) << "docs/*.md not found";

  int blocks = 0;
  for (const std::string& page : pages) {
    const fs::path work = test::TempDir("docs_" + fs::path(page).stem().string());
    CommandRunner runner(work);
    std::vector<int> unfenced;
    for (const test::MarkdownBlock& block :
         test::ParseMarkdownBlocks(page, test::ReadText(test::SourcePath(page)), &unfenced)) {
      ++blocks;
      for (const std::string& e : block.errors) ADD_FAILURE() << block.Where() << ": " << e;
      if (block.WholeBlockNotRun()) {
        ++tally_.blocks_marked;
        for (const test::NotRunMarker& m : block.not_run) tally_.marked.push_back(block.Where() + ": " + m.reason);
      } else if (!block.same_as.empty()) {
        CheckSameAs(block);
      } else if (block.lang == "yaml") {
        RunYaml(block);
      } else {
        RunCommands(block, runner);
      }
    }
    for (int line : unfenced) {
      ADD_FAILURE() << page << ":" << line << ": a command in an indented code block is not run: put it in a fence";
    }
    fs::remove_all(work);
  }
  ASSERT_GT(blocks, 20) << "the pages' code blocks were not found";

  std::cout << "docs examples: " << blocks << " blocks in " << pages.size() << " pages: " << tally_.blocks_run
            << " run (" << tally_.commands_run << " commands, and YAML blocks of which " << tally_.blocks_loaded_only
            << " loaded only), " << tally_.blocks_same_as
            << " checked against the file they quote, " << tally_.blocks_marked << " marked not run, "
            << tally_.lines_marked << " more lines marked not run:\n";
  for (const std::string& m : tally_.marked) std::cout << "  not run: " << m << "\n";
  EXPECT_EQ(tally_.blocks_run + tally_.blocks_same_as + tally_.blocks_marked, blocks);
  fs::remove_all(yaml_dir_);
}

// The scenario files under docs/ that the pages point to (docs/render_examples/) run too; the
// shell scripts beside them (docs/examples/) need GNU parallel or Slurm and are not run here
// (CI's cluster stage runs them: scripts/slurm_check.sh).
TEST(DocsExampleFiles, EveryScenarioUnderDocsRuns) {
  const fs::path out = test::TempDir("docs_files");
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(test::SourcePath("docs"))) {
    if (entry.path().extension() != ".yaml") continue;
    const test::CliResult r =
        test::RunCliBounded("run " + entry.path().string() + " --out " + out.string() + " --jobs 2", kCommandSeconds);
    EXPECT_EQ(r.exit_code, 0) << entry.path() << ":\n" << r.output;
    ++files;
  }
  std::cout << "docs examples: " << files << " scenario files under docs/ run\n";
  EXPECT_GT(files, 0);
  fs::remove_all(out);
}

}  // namespace
}  // namespace xstiff
