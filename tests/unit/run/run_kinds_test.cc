// Every registered run kind runs (run/run_kinds.h), as MJPC runs every task: each kind's first
// shipped paper scenario, cut short, ends ok with the metrics of every run and its kind's own.
// A kind added without a shipped scenario fails here.
#include <gtest/gtest.h>

#include "batch/run_list.h"
#include "run/run_kinds.h"
#include "run/variant_outcome.h"
#include "scenario/run_kind_sections.h"
#include "test_support.h"

namespace xstiff {
namespace {

// The first shipped scenario of each kind, made short: a few hundred steps, a small throw.
std::optional<Scenario> ShortRunOf(const RunKind& kind) {
  for (const std::string& path : ExpandScenarioPaths({test::SourcePath("scenarios")})) {
    for (Scenario s : LoadScenarioFile(path).variants) {
      if (&KindOf(s) != &kind) continue;
      if (OptimalControlSpec* oc = std::get_if<OptimalControlSpec>(&s.kind)) {
        oc->N = 10;
        oc->multistart = 1;
      } else {
        s.duration = std::min(s.duration, 300 * s.timestep);
        s.metrics.skip = 0;
      }
      s.expect.clear();  // the paper's expectations hold for the full runs (Cli.ShippedPaperScenariosPassCheck)
      return s;
    }
  }
  return std::nullopt;
}

TEST(RunKinds, EveryRegisteredKindRunsBriefly) {
  for (const RunKind& kind : RunKinds()) {
    SCOPED_TRACE(kind.name);
    const std::optional<Scenario> s = ShortRunOf(kind);
    ASSERT_TRUE(s) << "no shipped scenario in scenarios/ runs the kind " << kind.name;
    const VariantOutcome o = RunVariant(*s);
    EXPECT_EQ(o.run.ending, RunEnding::kOk) << o.run.reason;
    EXPECT_GT(o.run.recording.rows(), 10u);
    EXPECT_TRUE(o.metrics.count("energy_drift"));  // a metric of every run (metrics/run_metrics.cc)
    EXPECT_GT(kind.cost(*s), 0);
    EXPECT_EQ(kind.PartCount(*s) > 0, kind.parts.solve != nullptr);  // parts declared whole or not at all
  }
}

// docs/architecture.md's count for a new kind, held against the code: each registered kind has
// its entry file in run/, and its scenario section a row in the one section table.
TEST(RunKinds, EveryKindHasItsEntryFileAndSectionRow) {
  for (const RunKind& kind : RunKinds()) {
    EXPECT_TRUE(std::filesystem::is_regular_file(test::SourcePath("lib/run/" + std::string(kind.name) + "_kind.cc")))
        << kind.name;
    if (*kind.section == '\0') continue;  // the default kind has no section
    const auto& sections = RunKindSections();
    EXPECT_TRUE(std::any_of(sections.begin(), sections.end(),
                            [&](const RunKindSection& row) { return std::string(row.key) == kind.section; }))
        << kind.section;
  }
  EXPECT_EQ(RunKindSections().size() + 1, RunKinds().size());  // every kind but the default has a section
}

}  // namespace
}  // namespace xstiff
