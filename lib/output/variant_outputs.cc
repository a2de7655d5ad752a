#include "output/variant_outputs.h"

#include <filesystem>
#include <limits>
#include <set>

#include "common/errors.h"
#include "common/input_file.h"
#include "output/completion_marker.h"
#include "output/outcome_json.h"
#include "output/provenance.h"
#include "scenario/replay_file.h"
#include "record/atomic_file.h"
#include "record/csv_writer.h"

namespace xstiff {

namespace fs = std::filesystem;

void WriteVariantOutputs(const VariantFolder& folder, const VariantOutcome& o) {
  const std::string csv = VariantFolder::TimeseriesName(o.run.diverged());
  // an earlier run's metrics.json (the completion marker, written last) and its time series of
  // the other name go first: if a write below fails (full disk), no marker vouches for a mix of
  // old and new files. Failures to remove are left to the writes, which name the reason.
  std::error_code ignored;
  fs::remove(folder.Metrics(), ignored);
  fs::remove(folder.Timeseries(!o.run.diverged()), ignored);
  WriteFileAtomic(folder.Timeseries(o.run.diverged()), RecordingCsv(o.run.recording));
  WriteFileAtomic(folder.ScenarioYaml(), ResolvedScenarioYaml(o.scenario));
  // the run's further tables (RunResult::tables); one of an earlier run this one has not goes
  for (const char* name : {"loop_sweep"}) {
    const std::string path = (fs::path(folder.dir()) / (std::string(name) + ".csv")).string();
    const auto table = o.run.tables.find(name);
    if (table == o.run.tables.end()) {
      fs::remove(path, ignored);
    } else {
      WriteFileAtomic(path, RecordingCsv(table->second));
    }
  }
  for (const auto& [name, table] : o.run.tables) XSTIFF_CHECK(name == "loop_sweep");  // a new table: add its name above
  // the hands it replays, beside the scenario.yaml that names them: the folder runs again as it is
  if (const VirtualCouplingSpec* v = o.scenario.virtual_coupling()) {
    size_t index = 0;
    for (const InteractionSpec& spec : v->interactions) {
      if (const ReplaySpec* p = std::get_if<ReplaySpec>(&spec)) {
        WriteFileAtomic((fs::path(folder.dir()) / ReplayFileName(index++)).string(), ReplayFileText(p->rows));
      }
    }
  }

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
  if (o.run.constraints) j["constraints"] = ConstraintsJson(*o.run.constraints);
  j["metrics"] = MetricsJson(o.metrics);
  if (!o.undecidable.empty()) j["undecidable_metrics"] = o.undecidable;
  if (!o.run.not_applicable.empty()) j["not_applicable_metrics"] = o.run.not_applicable;
  Json windows = Json::array();
  for (const MetricWindow& w : o.windows) windows.push_back({{"window", w.window}, {"metrics", w.metrics}});
  j["metric_windows"] = windows;
  j["expectations"] = ChecksJson(o.checks);
  j["provenance"] = Provenance(o.scenario);
  WriteFileAtomic(folder.Metrics(), j.dump(2) + "\n");
}

namespace {

// metrics.json of an earlier run, or a discarded value if it is absent, not a regular file (a
// FIFO put in the output folder must not block --resume), over its size limit or not JSON
nlohmann::json ReadMetricsJson(const std::string& path) {
  if (!fs::exists(path)) return nlohmann::json::value_t::discarded;
  try {
    // far above any metrics.json xstiff writes (a few kB; sweeps of per-joint metrics ~100 kB)
    return nlohmann::json::parse(ReadInputFile({path, "earlier run's metrics.json", std::size_t{16} << 20}), nullptr,
                                 false);
  } catch (const InputError&) {
    return nlohmann::json::value_t::discarded;
  }
}

std::optional<VariantOutcome> ParseRecordedOutcome(const nlohmann::json& j, const VariantFolder& folder,
                                                   const Scenario& s) {
  // made from the same resolved scenario, model files and tool version: else stale
  if (!j.is_object() || j.value("/provenance/resolved_hash"_json_pointer, "") != ResolvedHash(s) ||
      j.value("/provenance/inputs_hash"_json_pointer, "") != InputsHash(s)) {
    return std::nullopt;
  }
  VariantOutcome o;
  o.scenario = s;
  const std::optional<RunEnding> ending = RunEndingNamed(j.value("status", ""));
  if (!ending) return std::nullopt;  // not a status this version writes: run again
  o.run.ending = *ending;
  // the time series this status is written under, and that metrics.json names
  if (j.value("timeseries", "") != VariantFolder::TimeseriesName(o.run.diverged()) ||
      !fs::exists(folder.Timeseries(o.run.diverged()))) {
    return std::nullopt;
  }
  o.run.reason = j.value("reason", "");
  o.run.stop_time = j.value("stop_time", 0.0);
  if (!j.contains("metrics") || !j["metrics"].is_object()) return std::nullopt;
  for (const auto& [name, value] : j["metrics"].items()) {
    o.metrics[name] = value.is_number() ? value.get<double>() : std::numeric_limits<double>::quiet_NaN();
  }
  if (j.contains("undecidable_metrics")) o.undecidable = j["undecidable_metrics"].get<std::vector<std::string>>();
  if (j.contains("not_applicable_metrics")) {
    o.run.not_applicable = j["not_applicable_metrics"].get<std::map<std::string, std::string>>();
  }
  o.checks = EvaluateExpectations(s.expect, o.metrics, o.undecidable);
  return o;
}

}  // namespace

std::vector<std::string> RecordedScenarioFiles(const OutputLayout& out) {
  std::set<std::string> files;
  std::error_code ec;
  for (const auto& scenario : fs::directory_iterator(out.root(), ec)) {
    if (!scenario.is_directory(ec)) continue;
    for (const auto& variant : fs::directory_iterator(scenario.path(), ec)) {
      if (!variant.is_directory(ec)) continue;
      const nlohmann::json j = ReadMetricsJson((variant.path() / "metrics.json").string());
      const nlohmann::json::json_pointer source("/provenance/scenario_file");
      if (j.is_object() && j.contains(source) && j[source].is_string()) files.insert(j[source].get<std::string>());
    }
  }
  return {files.begin(), files.end()};
}

std::optional<VariantOutcome> LoadRecordedOutcome(const VariantFolder& folder, const Scenario& s) {
  const nlohmann::json j = ReadMetricsJson(folder.Metrics());
  try {
    std::optional<VariantOutcome> o = ParseRecordedOutcome(j, folder, s);
    // and every file of the run as its completion marker recorded it (figures drawn, nothing cut
    // short or edited, no file of another run): else run again
    if (o && !CompletionMarkerHolds(folder)) return std::nullopt;
    return o;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // a key of the wrong type: not a marker this version wrote, so run again
  }
}

}  // namespace xstiff
