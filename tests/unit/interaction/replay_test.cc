// The replay interaction (interaction/replay.cc, scenario/replay_file.h): a hand recorded row
// by row acts as the scripted one did, bit for bit; a bad replay file fails located. Here the
// rows in memory; the replay file and its scenario key on disk: tests/e2e/replay_test.cc.
#include <gtest/gtest.h>

#include "common/errors.h"
#include "record/csv_writer.h"
#include "scenario/replay_file.h"
#include "scenario/scenario.h"
#include "scenario_runs.h"
#include "test_support.h"
#include "virtual/virtual_coupling_run.h"

namespace xstiff {
namespace {

using test::PushScenario;

TEST(Replay, AnOpenEndedLoopFinishedAtStepKIsTheRunOfDurationK) {
  // the viewer steps open-ended and stops anywhere: that must be a run of that duration
  const Scenario s = PushScenario(8.0);
  VirtualCouplingLoop open(s, true);
  for (int k = 0; k < 437; ++k) ASSERT_TRUE(open.Step());
  Scenario cut = s;
  cut.duration = open.step_index() * s.timestep;
  const RunResult live = open.Finish();
  EXPECT_EQ(RecordingCsv(live.recording), RecordingCsv(RunVirtualCoupling(cut).recording));
}

std::string RowError(const std::string& text) {
  try {
    ParseReplayRows(text, "hand.csv", nullptr);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Replay, BadRowsFailAtTheirLineAndColumn) {
  const std::string header = std::string(kReplayHeader) + "\n";
  EXPECT_EQ(RowError(header + "0,link7,0,0,0,1,2,3\n"), "");
  EXPECT_NE(RowError("time,body\n").find("hand.csv:1:1: replay row: expected the header"), std::string::npos);
  EXPECT_NE(RowError(header + "0,link7,0,0,0,1,2\n").find("hand.csv:2:1: replay row: expected 8 fields"), std::string::npos);
  EXPECT_NE(RowError(header + "0,link7,0,0,0,1,x,3\n").find("hand.csv:2:17: replay row: f_ext:y: expected a finite number, got 'x'"),
            std::string::npos);
  EXPECT_NE(RowError(header + "0.1,a,0,0,0,0,0,0\n0.1,a,0,0,0,0,0,0\n").find("hand.csv:3:1: replay row: time: expected times to increase"),
            std::string::npos);
  EXPECT_NE(RowError(header + "0,,0,0,0,0,0,0\n").find("hand.csv:2:3: replay row: body"), std::string::npos);
  EXPECT_NE(RowError("").find("hand.csv:1:1: replay row: the file is empty"), std::string::npos);
}

}  // namespace
}  // namespace xstiff
