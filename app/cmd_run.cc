// xstiff run FILE... [--out DIR] [--variant NAME]: simulate and write CSV, metrics, comparison.
#include <filesystem>
#include <iostream>

#include "commands.h"
#include "common/errors.h"
#include "report/scenario_run.h"

namespace xstiff::cli {

RunSummary RunScenarioFiles(const std::vector<std::string>& files, const std::optional<std::string>& out_dir,
                      const std::string& only_variant) {
  namespace fs = std::filesystem;
  std::vector<ScenarioFile> loaded;
  for (const std::string& path : files) loaded.push_back(LoadScenarioFile(path));
  if (!only_variant.empty()) {
    for (ScenarioFile& file : loaded) {
      std::vector<Scenario> kept;
      for (const Scenario& s : file.variants) {
        if (s.variant == only_variant) kept.push_back(s);
      }
      if (kept.empty()) throw InputError(file.path + ": no variant named '" + only_variant + "'");
      file.variants = kept;
    }
  }

  RunSummary summary;
  for (const ScenarioFile& file : loaded) {
    std::vector<VariantOutcome> outcomes;
    for (const Scenario& s : file.variants) {
      outcomes.push_back(RunVariant(s));
      for (const std::string& w : outcomes.back().run.warnings) {
        std::cerr << "warning: " << file.name << "/" << s.variant << ": " << w << "\n";
      }
    }
    if (out_dir) {
      const fs::path scenario_dir = fs::path(*out_dir) / file.name;
      for (const VariantOutcome& o : outcomes) WriteVariantOutputs((scenario_dir / o.scenario.variant).string(), o);
      WriteComparison(scenario_dir.string(), file, outcomes);
    }
    std::cout << ComparisonTable(file, outcomes) << std::flush;
    for (const VariantOutcome& o : outcomes) {
      ++summary.variants;
      summary.failed += o.passed() ? 0 : 1;
      summary.diverged += o.run.diverged ? 1 : 0;
    }
  }
  return summary;
}

Command AddRun(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "simulate scenario files and write timeseries.csv, metrics.json, comparison");
  auto files = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>("renders");
  auto variant = std::make_shared<std::string>();
  cmd->add_option("files", *files, "scenario YAML files")->required();
  cmd->add_option("--out", *out, "output folder (default renders/)");
  cmd->add_option("--variant", *variant, "run only this variant");
  return [=] {
    const RunSummary summary = RunScenarioFiles(*files, *out, *variant);
    std::cout << "outputs in " << *out << "/\n";
    // `run` reports expectations, `check` gates on them; a diverged run is a failed run
    if (summary.diverged > 0) std::cerr << "error: " << summary.diverged << " run(s) diverged\n";
    return summary.diverged > 0 ? 1 : 0;
  };
}

Command AddCheck(CLI::App& app) {
  auto* cmd = app.add_subcommand("check", "run scenario files and exit 0 only if every expectation holds");
  auto files = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  cmd->add_option("files", *files, "scenario YAML files")->required();
  cmd->add_option("--out", *out, "also write outputs to this folder");
  return [=] {
    const RunSummary summary =
        RunScenarioFiles(*files, out->empty() ? std::nullopt : std::optional<std::string>(*out), "");
    std::cout << "check: " << summary.variants - summary.failed << " passed, " << summary.failed << " failed ("
              << summary.diverged << " diverged)\n";
    return summary.failed == 0 ? 0 : 1;
  };
}

}  // namespace xstiff::cli
