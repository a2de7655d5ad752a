// The replay interaction (interaction/replay.cc, scenario/replay_file.h): a hand recorded row
// by row acts as the scripted one did, bit for bit; a bad replay file fails located. Here the
// replay file written and read back; the rows in memory: tests/unit/interaction/replay_test.cc.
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

// The push of the scenario as replay rows: at every recorded sample (1 kHz, the control rate)
// the f_ext the push applied, at the push site's point in its body's frame.
std::vector<ReplayRow> RowsOfPush(const Recording& rec, const mjModel* m, const std::string& site) {
  const int site_id = mj_name2id(m, mjOBJ_SITE, site.c_str());
  const char* body = mj_id2name(m, mjOBJ_BODY, m->site_bodyid[site_id]);
  const int t = rec.Find("time"), fx = rec.Find("f_ext:x");
  std::vector<ReplayRow> rows;
  for (size_t r = 0; r < rec.rows(); ++r) {
    ReplayRow row;
    row.time = rec.at(r, t);
    row.body = body;
    for (int a = 0; a < 3; ++a) row.point[a] = m->site_pos[3 * site_id + a];
    for (int a = 0; a < 3; ++a) row.force[a] = rec.at(r, fx + a);
    if (!rows.empty() && rows.back().force == row.force) continue;  // only the changes
    rows.push_back(row);
  }
  return rows;
}

TEST(Replay, ARecordedPushReplaysToTheSameCsvBitForBit) {
  const Scenario pushed = PushScenario(0.6);
  VirtualCouplingLoop loop(pushed);
  while (loop.Step()) {
  }
  const std::vector<ReplayRow> rows = RowsOfPush(loop.recording(), loop.model(), "ee");
  const RunResult scripted = loop.Finish();
  ASSERT_GT(rows.size(), 150u);  // the 0.2 s half-sine, one row per tick, and the let-go

  // the same scenario with the push replaced by its replay file, written and loaded again
  const auto dir = test::TempDir("replay_push");
  // the resolved scenario names its replay by the name a run's folder keeps it under, beside it
  test::WriteText(dir / ReplayFileName(0), ReplayFileText(rows));
  Scenario replayed = pushed;
  auto& vc = std::get<VirtualCouplingSpec>(replayed.kind);
  vc.interactions = {ReplaySpec{(dir / ReplayFileName(0)).string(), {}}};
  test::WriteText(dir / "replayed.yaml", ResolvedScenarioYaml(replayed));
  const ScenarioFile loaded = LoadScenarioFile((dir / "replayed.yaml").string());
  ASSERT_EQ(loaded.variants.size(), 1u);
  const auto& spec = std::get<ReplaySpec>(loaded.variants[0].virtual_coupling()->interactions.at(0));
  EXPECT_EQ(spec.rows.size(), rows.size());

  const RunResult replay = RunVirtualCoupling(loaded.variants[0]);
  EXPECT_EQ(RecordingCsv(replay.recording), RecordingCsv(scripted.recording));
  // the hand was seen taking hold at the push's first non-zero tick and letting go at its end
  bool took_hold = false;
  for (const std::string& w : replay.warnings) took_hold |= w.find("hand takes hold") != std::string::npos;
  EXPECT_TRUE(took_hold);
}

TEST(Replay, TheScenarioKeyIsStrictAndTheFileIsReadSafely) {
  const auto dir = test::TempDir("replay_keys");
  const std::string head = "model: " + test::SourcePath("models/panda.xml") +
                           "\nintegrator: Euler\ninitial: {q: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]}\nvirtual: {}\n"
                           "stiffness: {law: scaled_inertia, lambda: 10, joints: [joint1, joint2, joint4]}\n";
  auto error = [&](const std::string& yaml) {
    test::WriteText(dir / "s.yaml", head + yaml);
    try {
      LoadScenarioFile((dir / "s.yaml").string());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  test::WriteText(dir / "hand.csv", std::string(kReplayHeader) + "\n0.5,link7,0,0,0.1,0,5,0\n0.7,link7,0,0,0.1,0,0,0\n");
  EXPECT_EQ(error("interactions:\n  - replay: {file: hand.csv}\n"), "");  // relative to the scenario's folder
  EXPECT_NE(error("interactions:\n  - replay: {file: hand.csv, peak: 3}\n").find("peak"), std::string::npos);
  EXPECT_NE(error("interactions:\n  - replay: {}\n").find("interactions[0].replay.file: missing required key"), std::string::npos);
  EXPECT_NE(error("interactions:\n  - replay: {file: nothere.csv}\n").find("s.yaml:7:20: interactions[0].replay.file"),
            std::string::npos);
  EXPECT_NE(error("interactions:\n  - replay: {file: .}\n").find("replay file"), std::string::npos);  // a folder
  test::WriteText(dir / "bad.csv", std::string(kReplayHeader) + "\n0.5,nobody,0,0,0.1,0,5,0\n");
  EXPECT_NE(error("interactions:\n  - replay: {file: bad.csv}\n").find("bad.csv:2:5: replay row: body: unknown body 'nobody'"),
            std::string::npos);
}

}  // namespace
}  // namespace xstiff
