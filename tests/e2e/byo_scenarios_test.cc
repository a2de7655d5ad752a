// Bring your own arm (docs/byo.md): the four Menagerie arms' scenarios in scenarios/byo/ pass
// `xstiff check` — coupled K = 50·M(q0) one frequency, diag(50) several.
#include <gtest/gtest.h>

#include "test_support.h"

namespace xstiff {
namespace {

TEST(ByoScenarios, EveryMenagerieArmPassesCheck) {
  const auto out = test::TempDir("byo_check");
  const test::CliResult r =
      test::RunCli("check " + test::SourcePath("scenarios/byo") + " --out " + out.string() + " --jobs 2");
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

}  // namespace
}  // namespace xstiff
