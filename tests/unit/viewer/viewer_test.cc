// xstiff view (lib/viewer, docs/viewer.md): the input script's lines are checked with their
// place. The session, the window under Xvfb and the CLI: tests/e2e/viewer_test.cc.
#include <gtest/gtest.h>

#include <string>

#include "common/errors.h"
#include "viewer/input_script.h"

namespace xstiff {
namespace {

TEST(Viewer, ScriptLinesAreCheckedWithTheirPlace) {
  auto error = [](const std::string& text) {
    try {
      ParseInputScript(text, "s.txt");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("# a comment\n0.1 press 10 20\n0.2 move 11 20\n0.3 release\n0.3 key v\n1 screenshot a.png\n2 quit\n"), "");
  EXPECT_EQ(error("0.5 kick 1 2\n"), "s.txt:1:5: script: unknown action 'kick'; expected one of: press, move, release, rpress, "
                                     "rrelease, key, screenshot, quit");
  EXPECT_EQ(error("1 press 10\n"), "s.txt:1:11: script: 'press' takes 2 argument(s): X Y (pixels)");
  EXPECT_EQ(error("1 key w\n"), "s.txt:1:7: script: unknown key 'w'; expected one of: space, s, r, v, h, p, n, q, escape, "
                                "1, 2, 3, 4, 5, 6, 7, 8, 9");
  EXPECT_EQ(error("1 quit\n0.5 quit\n"), "s.txt:2:1: script: times must not decrease");
  EXPECT_EQ(error("x quit\n"), "s.txt:1:1: script: expected a time (s), got 'x'");
}

}  // namespace
}  // namespace xstiff
