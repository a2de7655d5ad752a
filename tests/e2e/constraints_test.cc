// Constraints are part of the result (issue 25, 3): a limit, a contact or an equality that acts
// during a run is listed in metrics.json "constraints" with its steps and peak force; in a free
// simulation a limit or contact makes the motion metrics not decidable, so `check` fails the
// claim; a divergence names the constraints acting just before it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

// one link on a hinge limited to ±0.3 rad (radians: angle="radian"), an end site
std::string LimitedArm(const std::string& joint_extra = "") {
  return R"(<mujoco><compiler angle="radian"/><option timestep="0.001" integrator="RK4"/><worldbody><body name="l1">
  <joint name="j1" type="hinge" axis="0 1 0" limited="true" range="-0.3 0.3" )" + joint_extra + R"(/>
  <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.02" mass="1" contype="0" conaffinity="0"/><site name="ee" pos="0.3 0 0"/></body></worldbody></mujoco>)";
}

nlohmann::json Metrics(const fs::path& out, const std::string& scenario, const std::string& variant = "default") {
  return nlohmann::json::parse(test::ReadText(out / scenario / variant / "metrics.json"));
}

TEST(Constraints, ALimitReachedInAFreeRunIsListedAndItsClaimIsNotDecidable) {
  const fs::path dir = test::TempDir("constraints_limit");
  test::WriteText(dir / "arm.xml", LimitedArm());
  // k = 10 on about 0.03 kg·m²: ω ≈ 18 rad/s. From q = 0 at q̇ = 1 rad/s the free amplitude would
  // be q̇/ω ≈ 0.055 rad: inside the range. At q̇ = 8 rad/s it is ≈ 0.44 rad, beyond 0.3.
  const std::string base = "model: arm.xml\nduration: 1\nstiffness: {law: diagonal, k: [10]}\nrecord: {site: ee}\n"
                           "expect: {fit_min: {min: 0.99}}\n";
  test::WriteText(dir / "inside.yaml", base + "initial: {q: [0], qd: [1]}\n");
  test::WriteText(dir / "hits.yaml", base + "initial: {q: [0], qd: [8]}\n");

  const test::CliResult inside = test::RunCli("check " + (dir / "inside.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(inside.exit_code, 0) << inside.output;
  const nlohmann::json free = Metrics(dir / "out", "inside");
  ASSERT_TRUE(free.contains("constraints"));
  EXPECT_TRUE(free["constraints"].empty()) << free["constraints"];  // watched, and nothing acted
  EXPECT_FALSE(free.contains("undecidable_metrics"));

  const test::CliResult hits = test::RunCli("check " + (dir / "hits.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(hits.exit_code, 1) << hits.output;
  EXPECT_NE(hits.output.find("NOT DECIDABLE fit_min"), std::string::npos) << hits.output;
  EXPECT_NE(hits.output.find("joint limit 'j1'"), std::string::npos) << hits.output;
  const nlohmann::json j = Metrics(dir / "out", "hits");
  ASSERT_EQ(j["constraints"].size(), 1u) << j["constraints"];
  const nlohmann::json& c = j["constraints"][0];
  EXPECT_EQ(c["kind"], "joint_limit");
  EXPECT_EQ(c["name"], "j1");
  EXPECT_GT(c["steps"].get<long>(), 0);
  // the limit is first reached a little before a quarter period (π/2ω ≈ 0.087 s): the link
  // reaches 0.3 rad of its 0.44 rad amplitude at asin(0.3/0.44)/ω ≈ 0.04 s
  EXPECT_GT(c["first_time"].get<double>(), 0.02);
  EXPECT_LT(c["first_time"].get<double>(), 0.08);
  // it stops the link from about q̇ = 6 rad/s within a few ms: far more than the spring's 3 N·m
  EXPECT_GT(c["peak_force"].get<double>(), 3.0);
  EXPECT_EQ(j["status"], "ok");  // the run itself ran to its end: the claim is what cannot be judged
  const auto& undecidable = j["undecidable_metrics"];
  EXPECT_NE(std::find(undecidable.begin(), undecidable.end(), "fit_min"), undecidable.end()) << undecidable;
  EXPECT_EQ(j["expectations"][0]["decidable"], false);
  bool warned = false;
  for (const auto& w : j["warnings"]) warned |= w.get<std::string>().find("constraints acted: joint limit 'j1'") == 0;
  EXPECT_TRUE(warned) << j["warnings"];
}

// A throw's q box holds at the collocation points; replay_constraint_steps says whether the
// model's own limit acted between them in the MuJoCo replay. With the box lifted (±1e20) the
// optimum swings far beyond the ±0.3 rad range (θ̇_max = 2 rad/s for 1 s moves θ up to 2 rad),
// so the replay runs into the limit: the metric counts those steps, as "constraints" lists them.
TEST(Constraints, AThrowsReplayCountsTheStepsALimitActed) {
  const fs::path dir = test::TempDir("constraints_throw");
  test::WriteText(dir / "arm.xml", LimitedArm());
  test::WriteText(dir / "throw.yaml",
                  "model: arm.xml\ntimestep: 0.001\nintegrator: RK4\ngravity: false\ninitial: {q: [0]}\n"
                  "record: {site: ee}\nstiffness: {law: diagonal, k: [10]}\n"
                  "optimal_control: {T: 1.0, N: 20, theta_dot_max: 2.0, guess: random, seed: 1, q_min: [-1.0e20], q_max: [1.0e20]}\n");
  const test::CliResult r = test::RunCli("run " + (dir / "throw.yaml").string() + " --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = Metrics(dir / "out", "throw");
  ASSERT_EQ(j["constraints"].size(), 1u) << j["constraints"];
  EXPECT_EQ(j["constraints"][0]["kind"], "joint_limit");
  const long steps = j["constraints"][0]["steps"].get<long>();
  EXPECT_GT(steps, 0);
  EXPECT_EQ(j["metrics"]["replay_constraint_steps"].get<double>(), static_cast<double>(steps));
}

TEST(Constraints, AContactAndAnEqualityAreListedByName) {
  const fs::path dir = test::TempDir("constraints_contact");
  // a link that swings into a floor box, and a second joint tied to the first by an equality
  test::WriteText(dir / "arm.xml", R"(<mujoco><compiler angle="radian"/><option timestep="0.001"/><worldbody>
  <geom name="floor" type="box" pos="0.2 0 -0.15" size="0.5 0.5 0.05"/>
  <body name="l1"><joint name="j1" type="hinge" axis="0 1 0"/>
  <geom name="link" type="capsule" fromto="0 0 0 0.3 0 0" size="0.02" mass="1"/><site name="ee" pos="0.3 0 0"/>
  <body name="l2" pos="0.3 0 0"><joint name="j2" type="hinge" axis="0 1 0"/>
  <geom type="capsule" fromto="0 0 0 0.1 0 0" size="0.01" mass="0.1" contype="0" conaffinity="0"/></body></body></worldbody>
  <equality><joint name="tie" joint1="j2" joint2="j1"/></equality></mujoco>)");
  // swinging down (positive angle about y lowers +x) by q̇ = 6 rad/s: the link's end reaches the
  // floor's top at z = −0.1 after about 0.34 rad
  test::WriteText(dir / "s.yaml", "model: arm.xml\nduration: 0.5\nstiffness: {law: diagonal, k: [5, 5]}\n"
                                  "record: {site: ee}\ninitial: {q: [0, 0], qd: [6, 6]}\n");
  const test::CliResult r = test::RunCli("run " + (dir / "s.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = Metrics(dir / "out", "s");
  std::set<std::string> seen;
  for (const auto& c : j["constraints"]) seen.insert(c["kind"].get<std::string>() + " " + c["name"].get<std::string>());
  EXPECT_TRUE(seen.count("contact floor/link") || seen.count("contact link/floor")) << j["constraints"];
  EXPECT_TRUE(seen.count("equality tie")) << j["constraints"];
  EXPECT_TRUE(j.contains("undecidable_metrics"));  // the contact is a hit
}

TEST(Constraints, ADivergenceNamesTheConstraintsActingJustBeforeIt) {
  const fs::path dir = test::TempDir("constraints_divergence");
  // a limit with a direct stiffness of 1e12 N·m/rad (solref's negative form): at a 1 ms step
  // its ω·h ≈ 1e5, far past any integrator's stability
  test::WriteText(dir / "arm.xml", LimitedArm(R"(solreflimit="-1e12 0")"));
  test::WriteText(dir / "s.yaml", "model: arm.xml\nduration: 1\nstiffness: {law: diagonal, k: [10]}\n"
                                  "record: {site: ee}\ninitial: {q: [0], qd: [8]}\n");
  const test::CliResult r = test::RunCli("run " + (dir / "s.yaml").string() + " --out " + (dir / "out").string());
  const nlohmann::json j = Metrics(dir / "out", "s");
  ASSERT_EQ(j["status"], "diverged") << r.output;
  EXPECT_NE(j["reason"].get<std::string>().find("constraints acting just before: joint limit 'j1'"), std::string::npos)
      << j["reason"];
}

}  // namespace
}  // namespace xstiff
