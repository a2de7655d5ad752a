// xstiff report DIR [--scenarios FILES|DIRS...]: the reproduction report from a batch's outputs.
#include <filesystem>
#include <iostream>

#include "batch/batch_runner.h"
#include "batch/output_lock.h"
#include "output/no_links.h"
#include "commands.h"
#include "path_checks.h"
#include "common/errors.h"
#include "report/reproduction_report.h"

namespace xstiff::cli {

Command AddReport(CLI::App& app) {
  auto* cmd = app.add_subcommand("report", "write DIR/report.md and report.html: every paper figure, claim and verdict");
  auto dir = std::make_shared<std::string>();
  auto scenarios = std::make_shared<std::vector<std::string>>();
  cmd->add_option("dir", *dir, "a batch's output folder")->required()->check(kExistingFolder);
  cmd->add_option("--scenarios", *scenarios,
                  "the scenario files or folders that were run (default: the files DIR's runs were made from)");
  return [=] {
    // the report writes into DIR: one writer at a time, and nothing read through a link below
    // it (docs/batch.md); a batch writing into DIR now would leave it half made
    const OutputLock lock(*dir);
    RefuseLinksBelow(*dir, *dir, "output folder");
    std::vector<std::string> paths = *scenarios;
    if (paths.empty()) {
      // the files DIR's runs name in their provenance, where they still exist here
      std::vector<std::string> named = RecordedScenarioFiles(OutputLayout(*dir));
      std::error_code ec;
      for (const std::string& p : named) {
        if (std::filesystem::is_regular_file(p, ec)) paths.push_back(p);
      }
      if (paths.empty()) {
        throw InputError(*dir + ": cannot find the scenario files of its runs" +
                         (named.empty() ? std::string(" (no run's metrics.json names one)")
                                        : " (they name " + named.front() + (named.size() > 1 ? ", ..." : "") +
                                              ", not found from here)") +
                         "; name them with --scenarios FILES|FOLDERS");
      }
    }
    const std::vector<ScenarioFile> files = LoadScenarioFiles(paths, "");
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
