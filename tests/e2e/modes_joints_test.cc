// `xstiff modes --joints`: what a scenario's `joints:` subset does. A free run leaves the other
// joints free without springs, so a subset sees the Schur complement of M; the run's measured
// frequency is checked against that prediction, not against the held one.
#include <cmath>
#include <regex>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "run/variant_outcome.h"
#include "scenario_runs.h"
#include "test_support.h"

namespace xstiff {
namespace {

nlohmann::json Json(const test::CliResult& r) { return nlohmann::json::parse(r.output.substr(r.output.find('{'))); }

const std::string kPendulum = test::SourcePath("models/double_pendulum.xml");

TEST(ModesJoints, ScaledInertiaOnTheDistalJointIsOneFrequencyOnlyWhenTheRestIsHeld) {
  const std::string base = "modes " + kPendulum + " --stiffness scaled_inertia --lambda 50 --at 0,0 --joints joint2";
  const test::CliResult free = test::RunCli(base + " --json");
  const test::CliResult held = test::RunCli(base + " --others held --json");
  ASSERT_EQ(free.exit_code, 0) << free.output;
  ASSERT_EQ(held.exit_code, 0) << held.output;
  const nlohmann::json f = Json(free), h = Json(held);
  EXPECT_EQ(f["others"], "free");
  EXPECT_EQ(f["joints"], nlohmann::json::array({"joint2"}));
  EXPECT_EQ(f["other_joints"], nlohmann::json::array({"joint1"}));
  ASSERT_EQ(f["modes"].size(), 1u);
  EXPECT_NEAR(h["modes"][0]["omega_rad_s"].get<double>(), std::sqrt(50), 1e-9);
  // closed form at q = 0 (Table 1): M11 = 1.43546, M12 = 0.44802, M22 = 0.18214 kg·m²
  const double M11 = 1.43546, M12 = 0.44802, M22 = 0.18214;
  const double omega_free = std::sqrt(50 * M22 / (M22 - M12 * M12 / M11));
  EXPECT_NEAR(f["modes"][0]["omega_rad_s"].get<double>(), omega_free, 1e-6 * omega_free);
  EXPECT_NEAR(f["inertial_coupling"]["max_relative_mass_entry"].get<double>(), M12 / std::sqrt(M11 * M22), 1e-6);
  EXPECT_EQ(f["inertial_coupling"]["other_joint"], "joint1");
  EXPECT_NEAR(f["inertial_coupling"]["omega_held_rad_s"][0].get<double>(), std::sqrt(50), 1e-9);
  // one joint, one mode: single-frequency in both cases; two joints of three would not be
  EXPECT_TRUE(f["single_frequency"].get<bool>());

  const test::CliResult text = test::RunCli(base);
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("other joints: joint1, free without springs"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("inertial coupling to them"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("others held: 7.071068"), std::string::npos) << text.output;
  EXPECT_NE(text.output.find("free/held ω ratio, modes paired in ascending order: 2.07"), std::string::npos) << text.output;
}

// A 3-link chain: K = λ·M_aa on two joints coupled to a free third is not single-frequency;
// held, it is.
TEST(ModesJoints, TwoJointsOfThreeSplitWhenTheThirdIsFree) {
  const std::filesystem::path dir = test::TempDir("modes_joints_3link");
  test::WriteText(dir / "three.xml", R"(<mujoco>
  <option gravity="0 0 0"/>
  <worldbody>
    <body name="l1"><joint name="a" type="hinge" axis="0 1 0"/><inertial pos="0 0 -0.2" mass="2" diaginertia="0.02 0.02 0.002"/>
      <body name="l2" pos="0 0 -0.4"><joint name="b" type="hinge" axis="0 1 0"/><inertial pos="0 0 -0.15" mass="1.5" diaginertia="0.01 0.01 0.001"/>
        <body name="l3" pos="0 0 -0.3"><joint name="c" type="hinge" axis="0 1 0"/><inertial pos="0 0 -0.1" mass="1" diaginertia="0.005 0.005 0.001"/></body>
      </body>
    </body>
  </worldbody>
</mujoco>
)");
  const std::string base = "modes " + (dir / "three.xml").string() + " --stiffness scaled_inertia --lambda 50 --at 0,0.3,0.2 --joints a,c --json";
  const nlohmann::json f = Json(test::RunCli(base)), h = Json(test::RunCli(base + " --others held"));
  EXPECT_FALSE(f["single_frequency"].get<bool>());
  EXPECT_GT(f["freq_spread"].get<double>(), 1e-3);
  EXPECT_TRUE(h["single_frequency"].get<bool>());
  EXPECT_LT(h["freq_spread"].get<double>(), 1e-9);
  EXPECT_EQ(f["other_joints"], nlohmann::json::array({"b"}));
}

TEST(ModesJoints, BadJointListsAreRefusedNamingTheFlag) {
  const std::string base = "modes " + kPendulum + " --stiffness diagonal --k 50 ";
  const test::CliResult unknown = test::RunCli(base + "--joints joint3");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.output.find("--joints: unknown joint 'joint3'"), std::string::npos) << unknown.output;
  EXPECT_NE(unknown.output.find("joint1, joint2"), std::string::npos) << unknown.output;
  const test::CliResult twice = test::RunCli(base + "--joints joint2,joint2");
  EXPECT_EQ(twice.exit_code, 2);
  EXPECT_NE(twice.output.find("--joints: joint 'joint2' given twice"), std::string::npos) << twice.output;
  for (const char* empty : {"''", ",", "joint1,"}) {
    const test::CliResult r = test::RunCli(base + "--joints " + empty);
    EXPECT_EQ(r.exit_code, 2) << empty;
    EXPECT_NE(r.output.find("--joints:"), std::string::npos) << r.output;
  }
  const test::CliResult others = test::RunCli(base + "--others held");
  EXPECT_EQ(others.exit_code, 2);
  EXPECT_NE(others.output.find("--others: only with --joints"), std::string::npos) << others.output;
  EXPECT_EQ(test::RunCli(base + "--joints joint1 --others loose").exit_code, 2);
  // a per-joint k counts the subset's joints
  EXPECT_EQ(test::RunCli("modes " + kPendulum + " --stiffness diagonal --k 50,20 --joints joint1").exit_code, 2);
}

// The prediction is the run's: a free run with `joints: [joint2]` oscillates at the free
// (Schur) frequency, not at √λ.
TEST(ModesJoints, AFreeRunOfTheSubsetOscillatesAtThePredictedFreeFrequency) {
  const test::CliResult predicted =
      test::RunCli("modes " + kPendulum + " --stiffness scaled_inertia --lambda 50 --at 0,0 --joints joint2 --json");
  ASSERT_EQ(predicted.exit_code, 0) << predicted.output;
  const double omega = Json(predicted)["modes"][0]["omega_rad_s"].get<double>();
  const Scenario s = test::Load("model: ../models/double_pendulum.xml\nduration: 3\ngravity: false\n"
                                "joints: [joint2]\ninitial: {q: [0, 0.01]}\n"
                                "stiffness: {law: scaled_inertia, lambda: 50, q_ref: [0]}\n");
  const VariantOutcome o = RunVariant(s);
  ASSERT_FALSE(o.run.diverged()) << o.run.reason;
  EXPECT_NEAR(test::Metric(o, "omega:joint2"), omega, 2e-3 * omega);
  EXPECT_GT(std::abs(test::Metric(o, "omega:joint2") - std::sqrt(50)), 5);
}

}  // namespace
}  // namespace xstiff
