// The scenario loader: variants, defaults, and errors that name file, line, column and key.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "common/errors.h"
#include "scenario/scenario.h"
#include "stiffness/diagonal_law.h"
#include "stiffness/law_registry.h"
#include "stiffness/scaled_inertia_law.h"
#include "scenario_fixture.h"
#include "test_support.h"

namespace xstiff {
namespace {

class ScenarioLoader : public test::DoublePendulumScenario {
 protected:
  ScenarioLoader() : DoublePendulumScenario("loader") {}
};

TEST_F(ScenarioLoader, VariantsMergeOverTheBaseAndALawReplacesTheWholeMapping) {
  const ScenarioFile f = Load(R"(
duration: 2
gravity: false
initial: {q: [0.1, 0.2], qd: {joint2: -1}}
stiffness: {law: scaled_inertia, lambda: 50, mode: configuration}
variants:
  coupled: {}
  uncoupled:
    stiffness: {law: diagonal, k: [40, 60]}
  slow:
    duration: 1
    stiffness: {lambda: 10}
)");
  ASSERT_EQ(f.variants.size(), 3u);
  const Scenario& c = f.variants[0];
  EXPECT_EQ(c.variant, "coupled");
  EXPECT_EQ(c.duration, 2);
  EXPECT_FALSE(c.gravity);
  EXPECT_EQ(c.initial.q, (std::vector<double>{0.1, 0.2}));
  EXPECT_EQ(c.initial.qd, (std::vector<double>{0, -1}));
  EXPECT_EQ(ParamsOf<ScaledInertiaParams>(c.stiffness).mode, StiffnessMode::kConfiguration);
  EXPECT_NEAR(c.metrics.omega_nominal, std::sqrt(50), 1e-12);
  const Scenario& u = f.variants[1];
  EXPECT_EQ(u.stiffness.law, "diagonal");
  EXPECT_EQ(ParamsOf<DiagonalParams>(u.stiffness).k, (std::vector<double>{40, 60}));
  const Scenario& slow = f.variants[2];
  EXPECT_EQ(slow.duration, 1);
  EXPECT_EQ(ParamsOf<ScaledInertiaParams>(slow.stiffness).lambda, 10);
  EXPECT_EQ(ParamsOf<ScaledInertiaParams>(slow.stiffness).mode,
            StiffnessMode::kConfiguration);  // merged, not replaced: no `law` given
  EXPECT_EQ(f.name, "s");
  EXPECT_EQ(f.hash.size(), 16u);
}

TEST_F(ScenarioLoader, ResolvedScenarioWritesEveryDefault) {
  const ScenarioFile f = Load("stiffness: {law: diagonal, k: 50}\n");
  const std::string yaml = ResolvedScenarioYaml(f.variants[0]);
  for (const char* key : {"duration: 10", "timestep: 0.001", "integrator: RK4", "gravity: true", "cancel_bias: false",
                          "rate: 1000", "site: ee", "law: diagonal"}) {
    EXPECT_NE(yaml.find(key), std::string::npos) << key << "\n" << yaml;
  }
}

TEST_F(ScenarioLoader, DivergenceEnergyGrowthIsParsedWrittenAndRejectedWhereMotorsAddEnergy) {
  const ScenarioFile plain = Load("stiffness: {law: diagonal, k: 50}\n");
  EXPECT_EQ(plain.variants[0].divergence.energy_growth, 10);
  EXPECT_NE(ResolvedScenarioYaml(plain.variants[0]).find("divergence:\n  energy_growth: 10\n"), std::string::npos)
      << ResolvedScenarioYaml(plain.variants[0]);
  const ScenarioFile set = Load("stiffness: {law: diagonal, k: 50}\ndivergence: {energy_growth: 0}\n");
  EXPECT_EQ(set.variants[0].divergence.energy_growth, 0);
  EXPECT_NE(ResolvedScenarioYaml(set.variants[0]).find("energy_growth: 0\n"), std::string::npos);
  EXPECT_TRUE(std::regex_search(Error("stiffness: {law: none}\ndivergence: {energy_growth: -1}\n"),
                                std::regex(R"(3:29: divergence\.energy_growth: expected a number >= 0)")))
      << Error("stiffness: {law: none}\ndivergence: {energy_growth: -1}\n");
  EXPECT_TRUE(std::regex_search(Error("stiffness: {law: none}\ndivergence: {energy: 5}\n"),
                                std::regex(R"(3:14: divergence\.energy: unknown key; expected one of: energy_growth)")));
  const std::string ocp = "initial: {q: [0, 0]}\nstiffness: {law: scaled_inertia, lambda: 50, mode: fixed}\n"
                          "optimal_control: {T: 0.5}\ndivergence: {energy_growth: 5}\n";
  EXPECT_TRUE(std::regex_search(Error(ocp), std::regex(R"(5:13: divergence: only for free simulations)"))) << Error(ocp);
  EXPECT_EQ(ResolvedScenarioYaml(Load(ocp.substr(0, ocp.find("divergence"))).variants[0]).find("divergence"),
            std::string::npos);
}

struct BadCase {
  const char* yaml;
  const char* message;  // regex the error must match
};

TEST_F(ScenarioLoader, BadInputNamesLineColumnKeyAndExpectation) {
  // line numbers count the `model:` line the fixture writes first
  const std::vector<BadCase> cases = {
      {"stiffness: {law: diagonal, k: 50}\ndurtion: 3\n", R"(s\.yaml:3:1: durtion: unknown key; expected one of: .*duration)"},
      {"duration: abc\nstiffness: {law: diagonal, k: 50}\n", R"(s\.yaml:2:11: duration: expected a number, got 'abc')"},
      {"duration: -1\nstiffness: {law: diagonal, k: 50}\n", R"(2:11: duration: expected a positive number)"},
      {"duration: .nan\nstiffness: {law: diagonal, k: 50}\n", R"(duration: expected a finite number)"},
      {"gravity: yes please\nstiffness: {law: diagonal, k: 50}\n", R"(2:10: gravity: expected true or false)"},
      {"stiffness: {law: springy}\n", R"(2:18: stiffness\.law: unknown law 'springy'; expected none \| diagonal)"},
      {"stiffness: {law: diagonal, lambda: 5, k: 1}\n", R"(stiffness\.lambda: unknown key)"},
      {"stiffness: {law: diagonal}\n", R"(stiffness\.k: missing required key)"},
      {"stiffness: {law: matrix, K: [[1, 2], [2, 1]]}\n", R"(2:12: stiffness: stiffness matrix K is not positive definite)"},
      {"stiffness: {law: matrix, K: [[1, 0], [0.5, 1]]}\n", R"(not symmetric)"},
      {"initial: {q: {elbow: 1}}\nstiffness: {law: none}\n", R"(2:15: initial\.q\.elbow: unknown joint; expected one of: joint1, joint2)"},
      {"initial: {q: [1, 2, 3]}\nstiffness: {law: none}\n", R"(initial\.q: expected 2 values \(joint1, joint2\), got 3)"},
      {"stiffness: {law: diagonal, k: 5, joints: [joint1, wrist]}\n", R"(stiffness\.joints: unknown joint 'wrist')"},
      {"timestep: 0.0015\nstiffness: {law: none}\n", R"(record\.rate: the sampling interval)"},
      {"timestep: 20\nstiffness: {law: none}\n", R"(timestep: timestep is longer than the duration)"},
      {"stiffness: {law: none}\nexpect: {wobble: {max: 1}}\n", R"(3:10: expect\.wobble: unknown metric)"},
      {"stiffness: {law: none}\nvariants:\n  a:\n    stiffness: {law: diagonal, k: -5}\n",
       R"(5:16: stiffness \(variant a\): stiffness matrix K is not positive definite)"},
      {"stiffness: {law: none}\nrecord: {site: hand}\n", R"(record\.site: unknown site 'hand')"},
      {"stiffness: [1, 2\n", R"(s\.yaml:\d+:\d+: YAML syntax error)"},
      {"", R"(missing required key|stiffness)"},
  };
  for (const BadCase& c : cases) {
    const std::string error = Error(c.yaml);
    EXPECT_TRUE(std::regex_search(error, std::regex(c.message))) << "yaml:\n" << c.yaml << "error: " << error;
  }
}

TEST_F(ScenarioLoader, StiffnessDefaultsToTheModelsCustomFieldsAndTheScenarioWins) {
  std::string xml = test::ReadText(test::SourcePath("models/double_pendulum.xml"));
  const std::string custom = R"(<custom><text name="xstiff_law" data="scaled_inertia"/>
    <numeric name="xstiff_lambda" data="25"/><text name="xstiff_mode" data="configuration"/></custom>
  <worldbody>)";
  xml.replace(xml.find("<worldbody>"), std::string("<worldbody>").size(), custom);
  test::WriteText(dir / "custom.xml", xml);
  test::WriteText(dir / "c.yaml", "model: custom.xml\n");
  const Scenario from_model = LoadScenarioFile((dir / "c.yaml").string()).variants[0];
  EXPECT_EQ(from_model.stiffness.law, "scaled_inertia");
  EXPECT_EQ(ParamsOf<ScaledInertiaParams>(from_model.stiffness).lambda, 25);
  EXPECT_EQ(ParamsOf<ScaledInertiaParams>(from_model.stiffness).mode, StiffnessMode::kConfiguration);
  EXPECT_NEAR(from_model.metrics.omega_nominal, 5, 1e-12);
  test::WriteText(dir / "c.yaml", "model: custom.xml\nstiffness: {law: diagonal, k: 7}\n");
  EXPECT_EQ(LoadScenarioFile((dir / "c.yaml").string()).variants[0].stiffness.law, "diagonal");
  // a bad custom law is an error that names the model's fields
  xml.replace(xml.find("data=\"scaled_inertia\""), std::string("data=\"scaled_inertia\"").size(), "data=\"wobbly\"");
  test::WriteText(dir / "custom.xml", xml);
  test::WriteText(dir / "c.yaml", "model: custom.xml\n");
  EXPECT_THROW(LoadScenarioFile((dir / "c.yaml").string()), InputError);
}

// One run kind per scenario: optimal_control and virtual together are refused at the key
// `virtual`, in the file as in a variant that adds one to a base with the other, and also when
// `virtual:` has no value (whose own mark yaml-cpp puts on the next line).
TEST_F(ScenarioLoader, AScenarioWithTwoRunKindsIsRefusedAtTheSecond) {
  const std::string ocp = "initial: {q: [0, 0]}\nstiffness: {law: scaled_inertia, lambda: 50}\noptimal_control: {T: 0.5}\n";
  const std::string message =
      "virtual: a scenario runs one kind of run: optimal_control \\(a throw\\) or virtual \\(the coupled robot\\), "
      "not both; put them in separate scenario files";
  EXPECT_TRUE(std::regex_search(Error(ocp + "virtual: {}\n"), std::regex(R"(s\.yaml:5:1: )" + message)))
      << Error(ocp + "virtual: {}\n");
  EXPECT_TRUE(std::regex_search(Error(ocp + "virtual:\nduration: 2\n"), std::regex(R"(s\.yaml:5:1: )" + message)))
      << Error(ocp + "virtual:\nduration: 2\n");
  EXPECT_TRUE(std::regex_search(Error("virtual: {tau_ext_noise: 0.1}\n" + ocp), std::regex(R"(s\.yaml:2:1: )" + message)))
      << Error("virtual: {tau_ext_noise: 0.1}\n" + ocp);
  const std::string in_variant = ocp + "variants:\n  a: {}\n  b:\n    virtual: {seed: 2}\n";
  EXPECT_TRUE(std::regex_search(Error(in_variant), std::regex(R"(s\.yaml:8:5: virtual \(variant b\): a scenario runs one)")))
      << Error(in_variant);
}

TEST_F(ScenarioLoader, MissingModelAndEmptyFileAreClearErrors) {
  const auto path = dir / "m.yaml";
  test::WriteText(path, "model: nowhere.xml\nstiffness: {law: none}\n");
  try {
    LoadScenarioFile(path.string());
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex(R"(m\.yaml:1:8: model: .*nowhere\.xml: the model file does not exist)")))
        << e.what();
  }
  test::WriteText(path, "");
  EXPECT_THROW(LoadScenarioFile(path.string()), InputError);
  EXPECT_THROW(LoadScenarioFile((dir / "absent.yaml").string()), InputError);
}

TEST_F(ScenarioLoader, TextLoadsAsTheFileItPosesAsWithoutReadingIt) {
  // a shipped scenario from memory: the same variants, name and hash as from its file
  const std::string shipped = test::SourcePath("scenarios/fig02_free_oscillation.yaml");
  const ScenarioFile from_file = LoadScenarioFile(shipped);
  const ScenarioFile from_text = LoadScenarioText(test::ReadText(shipped), shipped);
  EXPECT_EQ(from_text.name, from_file.name);
  EXPECT_EQ(from_text.hash, from_file.hash);
  ASSERT_EQ(from_text.variants.size(), from_file.variants.size());
  for (size_t i = 0; i < from_file.variants.size(); ++i) {
    EXPECT_EQ(ResolvedScenarioYaml(from_text.variants[i]), ResolvedScenarioYaml(from_file.variants[i]));
  }

  // a path that does not exist: models resolve from its folder, and render.compare checks the
  // variants of the text itself (it once read the file again)
  const std::string absent = test::SourcePath("scenarios/no_such_file.yaml");
  const ScenarioFile f = LoadScenarioText(
      "model: ../models/double_pendulum.xml\nstiffness: {law: none}\nrender: {layout: compare}\n"
      "variants: {a: {}, b: {}}\n",
      absent);
  EXPECT_EQ(f.name, "no_such_file");
  EXPECT_EQ(f.variants[0].model, test::SourcePath("models/double_pendulum.xml"));
  EXPECT_EQ(f.variants[0].render->compare, (std::vector<std::string>{"a", "b"}));

  // the 1 MiB limit holds for text as for files
  try {
    LoadScenarioText("description: \"" + std::string(2 << 20, 'x') + "\"\n", absent);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex(R"(no_such_file\.yaml: the scenario file is 2097\d+ bytes; the limit is 1 MiB)")))
        << e.what();
  }
}

}  // namespace
}  // namespace xstiff
