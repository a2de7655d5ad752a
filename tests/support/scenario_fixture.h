// A test fixture that loads scenario text written after a double-pendulum `model:` line, for
// the loader's tests (scenario_test.cc, sweep_test.cc).
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "common/errors.h"
#include "scenario/scenario.h"
#include "test_support.h"

namespace xstiff::test {

class DoublePendulumScenario : public ::testing::Test {
 protected:
  explicit DoublePendulumScenario(const std::string& name) : dir(TempDir(name)) {}

  std::filesystem::path dir;
  // Writes a scenario beside a model reference and loads it.
  ScenarioFile Load(const std::string& yaml) {
    const auto path = dir / "s.yaml";
    WriteText(path, "model: " + SourcePath("models/double_pendulum.xml") + "\n" + yaml);
    return LoadScenarioFile(path.string());
  }
  // The InputError message of loading yaml ("" if it loads).
  std::string Error(const std::string& yaml) {
    try {
      Load(yaml);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

}  // namespace xstiff::test
