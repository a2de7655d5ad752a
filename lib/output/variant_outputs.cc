#include "output/variant_outputs.h"

#include <filesystem>
#include <fstream>
#include <limits>

#include "output/outcome_json.h"
#include "output/provenance.h"
#include "record/atomic_file.h"
#include "record/csv_writer.h"

namespace xstiff {

namespace fs = std::filesystem;

void WriteVariantOutputs(const std::string& variant_dir, const VariantOutcome& o) {
  const fs::path dir(variant_dir);
  const std::string csv = o.run.diverged ? "timeseries.diverged.csv" : "timeseries.csv";
  // an earlier run's metrics.json (the completion marker, written last) and its time series of
  // the other name go first: if a write below fails (full disk), no marker vouches for a mix of
  // old and new files. Failures to remove are left to the writes, which name the reason.
  std::error_code ignored;
  fs::remove(dir / "metrics.json", ignored);
  fs::remove(dir / (o.run.diverged ? "timeseries.csv" : "timeseries.diverged.csv"), ignored);
  WriteFileAtomic((dir / csv).string(), RecordingCsv(o.run.recording));
  WriteFileAtomic((dir / "scenario.yaml").string(), ResolvedScenarioYaml(o.scenario));

  Json j;
  j["scenario"] = o.scenario.name;
  j["variant"] = o.scenario.variant;
  j["status"] = RunStatusText(o.run);
  j["passed"] = o.passed();
  j["stop_time"] = o.run.stop_time;
  if (o.run.diverged) j["reason"] = o.run.reason;
  j["timeseries"] = csv;
  j["warnings"] = o.run.warnings;
  j["metrics"] = MetricsJson(o.metrics);
  j["expectations"] = ChecksJson(o.checks);
  j["provenance"] = Provenance(o.scenario);
  WriteFileAtomic((dir / "metrics.json").string(), j.dump(2) + "\n");
}

std::string ResolvedHash(const Scenario& s) { return HashHex(ResolvedScenarioYaml(s)); }

std::optional<VariantOutcome> LoadRecordedOutcome(const std::string& variant_dir, const Scenario& s) {
  std::ifstream in(fs::path(variant_dir) / "metrics.json");
  if (!in) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || j.value("/provenance/resolved_hash"_json_pointer, "") != ResolvedHash(s)) return std::nullopt;
  if (!fs::exists(fs::path(variant_dir) / j.value("timeseries", "timeseries.csv"))) return std::nullopt;
  VariantOutcome o;
  o.scenario = s;
  SetRunEnding(j.value("status", ""), o.run);
  o.run.reason = j.value("reason", "");
  o.run.stop_time = j.value("stop_time", 0.0);
  for (const auto& [name, value] : j["metrics"].items()) {
    o.metrics[name] = value.is_number() ? value.get<double>() : std::numeric_limits<double>::quiet_NaN();
  }
  o.checks = EvaluateExpectations(s.expect, o.metrics);
  return o;
}

}  // namespace xstiff
