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

void WriteVariantOutputs(const VariantFolder& folder, const VariantOutcome& o) {
  const std::string csv = VariantFolder::TimeseriesName(o.run.diverged);
  // an earlier run's metrics.json (the completion marker, written last) and its time series of
  // the other name go first: if a write below fails (full disk), no marker vouches for a mix of
  // old and new files. Failures to remove are left to the writes, which name the reason.
  std::error_code ignored;
  fs::remove(folder.Metrics(), ignored);
  fs::remove(folder.Timeseries(!o.run.diverged), ignored);
  WriteFileAtomic(folder.Timeseries(o.run.diverged), RecordingCsv(o.run.recording));
  WriteFileAtomic(folder.ScenarioYaml(), ResolvedScenarioYaml(o.scenario));

  Json j;
  j["scenario"] = o.scenario.name;
  j["variant"] = o.scenario.variant;
  j["status"] = RunStatusText(o.run);
  j["passed"] = o.passed();
  j["stop_time"] = o.run.stop_time;
  if (HasReason(o.run)) j["reason"] = o.run.reason;
  j["timeseries"] = csv;
  j["warnings"] = o.run.warnings;
  j["model_settings"] = o.model_settings;
  j["metrics"] = MetricsJson(o.metrics);
  j["expectations"] = ChecksJson(o.checks);
  j["provenance"] = Provenance(o.scenario);
  WriteFileAtomic(folder.Metrics(), j.dump(2) + "\n");
}

std::optional<VariantOutcome> LoadRecordedOutcome(const VariantFolder& folder, const Scenario& s) {
  std::ifstream in(folder.Metrics());
  if (!in) return std::nullopt;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  // made from the same resolved scenario, model files and tool version: else stale
  if (j.is_discarded() || j.value("/provenance/resolved_hash"_json_pointer, "") != ResolvedHash(s) ||
      j.value("/provenance/inputs_hash"_json_pointer, "") != InputsHash(s)) {
    return std::nullopt;
  }
  VariantOutcome o;
  o.scenario = s;
  SetRunEnding(j.value("status", ""), o.run);
  // the time series this status is written under, and that metrics.json names
  if (j.value("timeseries", "") != VariantFolder::TimeseriesName(o.run.diverged) ||
      !fs::exists(folder.Timeseries(o.run.diverged))) {
    return std::nullopt;
  }
  o.run.reason = j.value("reason", "");
  o.run.stop_time = j.value("stop_time", 0.0);
  for (const auto& [name, value] : j["metrics"].items()) {
    o.metrics[name] = value.is_number() ? value.get<double>() : std::numeric_limits<double>::quiet_NaN();
  }
  o.checks = EvaluateExpectations(s.expect, o.metrics);
  return o;
}

}  // namespace xstiff
