// Numbers that cannot be wrong without saying so, end to end: a frequency the recording does
// not resolve fails `check` as not decidable; `damping: model` keeps the model's damping.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "common/errors.h"
#include "scenario/scenario.h"
#include "scenario/scenario_model.h"
#include "test_support.h"

namespace xstiff {
namespace {

namespace fs = std::filesystem;

TEST(Trust, AFrequencyTheRecordingCannotResolveIsNotAPass) {
  const fs::path dir = test::TempDir("trust_alias");
  // joint1's spring sets a mode near 240 rad/s; 100 Hz resolves up to 157 rad/s
  const std::string base = "model: " + test::SourcePath("models/double_pendulum.xml") +
                           "\nduration: 1\ninitial: {q: [0.3, -0.2]}\nstiffness: {law: diagonal, k: [20000, 50]}\n"
                           "expect: {freq_spread: {max: 10}}\n";
  test::WriteText(dir / "slow.yaml", base + "record: {rate: 100}\n");
  const test::CliResult slow = test::RunCli("check " + (dir / "slow.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(slow.exit_code, 1) << slow.output;
  EXPECT_NE(slow.output.find("NOT DECIDABLE freq_spread"), std::string::npos) << slow.output;
  EXPECT_NE(slow.output.find("record.rate >= 160 Hz"), std::string::npos) << slow.output;
  const nlohmann::json j = nlohmann::json::parse(test::ReadText(dir / "out" / "slow" / "default" / "metrics.json"));
  EXPECT_EQ(j["undecidable_metrics"].size(), 6u);  // omega:, fit: of both joints, fit_min, freq_spread
  EXPECT_EQ(j["expectations"][0]["decidable"], false);
  EXPECT_EQ(j["expectations"][0]["pass"], false);

  test::WriteText(dir / "fast.yaml", base + "record: {rate: 1000}\n");  // resolved: the same bound is decided
  const test::CliResult fast = test::RunCli("check " + (dir / "fast.yaml").string() + " --out " + (dir / "out").string());
  EXPECT_EQ(fast.exit_code, 0) << fast.output;
  EXPECT_FALSE(nlohmann::json::parse(test::ReadText(dir / "out" / "fast" / "default" / "metrics.json"))
                   .contains("undecidable_metrics"));
}

TEST(Trust, DampingModelKeepsTheModelsOwnDamping) {
  const fs::path dir = test::TempDir("trust_damping_model");
  test::WriteText(dir / "arm.xml", R"(<mujoco><worldbody><body name="l1"><joint name="j1" type="hinge" axis="0 1 0" damping="0.7"/>
  <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.02" mass="1"/><site name="ee" pos="0.3 0 0"/></body></worldbody></mujoco>)");
  test::WriteText(dir / "s.yaml", "model: arm.xml\nduration: 0.2\ndamping: model\ninitial: {q: [0.3]}\n"
                                  "stiffness: {law: diagonal, k: [10]}\nrecord: {site: ee}\n");
  const Scenario s = LoadScenarioFile((dir / "s.yaml").string()).variants[0];  // loads (was refused: "got 0")
  EXPECT_TRUE(s.damping_model);
  EXPECT_DOUBLE_EQ(PreparedModelOf(s)->get()->dof_damping[0], 0.7);
}

// A start on or beyond a joint limit is refused, located, unless the scenario says it means it:
// the limit's constraint force would shape the run from its first step without a word.
TEST(Trust, AStartOnOrBeyondAJointLimitIsRefusedUnlessAllowed) {
  const fs::path dir = test::TempDir("trust_limits");
  test::WriteText(dir / "arm.xml", R"(<mujoco><worldbody><body name="l1">
  <joint name="j1" type="hinge" axis="0 1 0" limited="true" range="0 90"/>  <!-- degrees, MJCF's default -->
  <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.02" mass="1"/><site name="ee" pos="0.3 0 0"/></body></worldbody></mujoco>)");
  const std::string base = "model: arm.xml\nduration: 0.2\nstiffness: {law: diagonal, k: [10]}\nrecord: {site: ee}\n";
  auto refusal = [&](const std::string& name, const std::string& yaml) {
    test::WriteText(dir / (name + ".yaml"), yaml);
    const test::CliResult r = test::RunCli("run " + (dir / (name + ".yaml")).string() + " --out " + (dir / "out").string());
    return r.exit_code == 2 ? r.output : std::string();
  };
  // qpos0 = 0 sits on the lower limit: refused at `model`, saying the start is the model's qpos0
  const std::string at_qpos0 = refusal("qpos0", base);
  EXPECT_NE(at_qpos0.find("qpos0.yaml:1:8: model: joint j1 starts at q = 0, on its limit [0, 1.5708]"), std::string::npos)
      << at_qpos0;
  EXPECT_NE(at_qpos0.find("the model's qpos0"), std::string::npos) << at_qpos0;
  const std::string beyond = refusal("beyond", base + "initial: {q: [2]}\n");
  EXPECT_NE(beyond.find("beyond.yaml:5:14: initial.q: joint j1 starts at q = 2, beyond its limit"), std::string::npos)
      << beyond;
  EXPECT_EQ(refusal("inside", base + "initial: {q: [0.5]}\n"), "");
  EXPECT_EQ(refusal("allowed", base + "initial: {q: [0], allow_at_limit: true}\n"), "");
  EXPECT_FALSE(fs::exists(dir / "out" / "qpos0"));  // nothing written for a refused scenario
}

// YAML allows UTF-16: a file with a byte-order mark (Windows editors write one) loads as its
// UTF-8 twin, either byte order; a broken one is named, located.
TEST(Trust, AUtf16ScenarioLoadsAsItsUtf8Twin) {
  const fs::path dir = test::TempDir("trust_utf16");
  const std::string text = "model: " + test::SourcePath("models/double_pendulum.xml") +
                           "\nduration: 0.1\ndescription: \"λ · M(q) — 𝜆\"\nstiffness: {law: none}\n";
  auto utf16 = [](const std::string& utf8, bool little) {
    std::string out = little ? std::string("\xFF\xFE") : std::string("\xFE\xFF");
    std::u32string code;  // decode UTF-8 (the test's own text: valid)
    for (size_t i = 0; i < utf8.size();) {
      const unsigned char c = utf8[i];
      const int n = c < 0x80 ? 1 : c < 0xE0 ? 2 : c < 0xF0 ? 3 : 4;
      char32_t v = n == 1 ? c : c & (0x3F >> (n - 1));
      for (int k = 1; k < n; ++k) v = v << 6 | (utf8[i + k] & 0x3F);
      code += v;
      i += n;
    }
    for (char32_t v : code) {
      std::vector<unsigned> units;
      if (v < 0x10000) {
        units = {static_cast<unsigned>(v)};
      } else {
        units = {0xD800 + ((v - 0x10000) >> 10), 0xDC00 + ((v - 0x10000) & 0x3FF)};
      }
      for (unsigned u : units) {
        const char lo = static_cast<char>(u & 0xFF), hi = static_cast<char>(u >> 8);
        out += little ? std::string{lo, hi} : std::string{hi, lo};
      }
    }
    return out;
  };
  test::WriteText(dir / "utf8.yaml", text);
  test::WriteText(dir / "le.yaml", utf16(text, true));
  test::WriteText(dir / "be.yaml", utf16(text, false));
  const Scenario a = LoadScenarioFile((dir / "utf8.yaml").string()).variants[0];
  for (const char* name : {"le.yaml", "be.yaml"}) {
    const Scenario b = LoadScenarioFile((dir / name).string()).variants[0];
    EXPECT_EQ(b.description, a.description) << name;
    EXPECT_EQ(b.duration, a.duration) << name;
  }
  std::string broken = utf16(text, true);
  broken.replace(2, 2, std::string("\x00\xD8", 2));  // a lone high surrogate where 'm' was
  test::WriteText(dir / "broken.yaml", broken);
  try {
    LoadScenarioFile((dir / "broken.yaml").string());
    ADD_FAILURE() << "a lone surrogate loaded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.yaml:1:1: an unpaired UTF-16 surrogate"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace xstiff
