// xstiff report DIR [--scenarios FILES|DIRS...]: the reproduction report from a batch's outputs.
#include <iostream>

#include "batch/batch_runner.h"
#include "commands.h"
#include "path_checks.h"
#include "common/errors.h"
#include "report/reproduction_report.h"

namespace xstiff::cli {

Command AddReport(CLI::App& app) {
  auto* cmd = app.add_subcommand("report", "write DIR/report.md and report.html: every paper figure, claim and verdict");
  auto dir = std::make_shared<std::string>();
  auto scenarios = std::make_shared<std::vector<std::string>>(std::vector<std::string>{"scenarios"});
  cmd->add_option("dir", *dir, "a batch's output folder")->required()->check(kExistingFolder);
  cmd->add_option("--scenarios", *scenarios, "the scenario files or folders that were run (default scenarios/)");
  return [=] {
    const std::vector<ScenarioFile> files = LoadScenarioFiles(*scenarios, "");
    const OutputLayout out(*dir);
    std::vector<std::vector<VariantOutcome>> outcomes(files.size());
    int found = 0, missing = 0;
    for (size_t f = 0; f < files.size(); ++f) {
      for (const Scenario& s : files[f].variants) {
        if (auto recorded = LoadRecordedOutcome(out.VariantDir(s), s)) {
          outcomes[f].push_back(std::move(*recorded));
          ++found;
        } else {
          ++missing;
          std::cerr << "report: no complete outputs for " << s.name << "/" << s.variant << " in " << *dir
                    << " made from the current scenario, model files and xstiff version\n";
        }
      }
    }
    if (found == 0) throw InputError(*dir + ": no run outputs for these scenarios; run `xstiff batch` first");
    WriteReproductionReport(out, files, outcomes);
    std::cout << "report: " << out.ReportMd() << " and report.html (" << found << " runs, " << missing
              << " missing)\n";
    return missing == 0 ? 0 : 1;
  };
}

}  // namespace xstiff::cli
