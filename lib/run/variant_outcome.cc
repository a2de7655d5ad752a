#include "run/variant_outcome.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "dynamics/motor_modes.h"
#include "run/run_kinds.h"
#include "metrics/frequency_resolution.h"
#include "sim/constraint_log.h"
#include "scenario/scenario_model.h"
#include "sim/timestep_advice.h"
#include "stiffness/stiffness_builder.h"

namespace xstiff {
namespace {

constexpr std::pair<RunEnding, const char*> kRunEndingNames[] = {
    {RunEnding::kOk, "ok"},
    {RunEnding::kDiverged, "diverged"},
    {RunEnding::kSolverFailed, "solver_failed"},
    {RunEnding::kAborted, "aborted"},
};

// The scenario's law built at its start (Eq. 3 linearised there), for ω_max and the modal
// projection; nothing when it cannot be built here (the run itself reports that).
std::optional<BuiltStiffness> LawAtStart(const Scenario& s) {
  try {
    return BuildStiffness(PreparedModelOf(s)->get(), s.stiffness, s.initial.q, s.initial.qd);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

// A limit or contact that acted is a warning in every kind; in a free simulation, whose metrics
// describe the springs' free oscillation, it makes every motion metric not decidable: the
// motion was not the springs' alone (issue 25: arm26 and pusher start on a limit and read
// fit_min 0.05 with status ok). Equalities and friction loss are the model's structure: listed
// in "constraints", not a hit.
void NoteConstraints(const Scenario& s, VariantOutcome& o) {
  if (!o.run.constraints) return;
  const std::string hits = ConstraintWarning(*o.run.constraints);
  if (hits.empty()) return;
  const bool free_run = std::holds_alternative<FreeSimulationSpec>(s.kind);
  std::string warning = "constraints acted: " + hits;
  if (free_run && !o.metrics.empty()) {
    for (const auto& [name, value] : o.metrics) {
      if (std::find(o.undecidable.begin(), o.undecidable.end(), name) == o.undecidable.end()) o.undecidable.push_back(name);
    }
    std::sort(o.undecidable.begin(), o.undecidable.end());
    warning += "; the free-oscillation metrics are not decidable (the motion is not the springs' alone: start "
               "further inside the range or with less velocity, or see metrics.json \"constraints\")";
  }
  o.run.warnings.push_back(warning);
  o.run.notes.push_back(s.name + "/" + s.variant + ": " + warning);
}

}  // namespace

bool VariantOutcome::passed() const {
  if (run.ending != RunEnding::kOk) return false;
  for (const ExpectationResult& c : checks) {
    if (!c.pass) return false;
  }
  return true;
}

VariantOutcome RunVariant(const Scenario& s, const PartStore& parts) {
  const auto start = std::chrono::steady_clock::now();
  // the run's model, prepared once (the loader's, else now): the run, the metrics and the
  // figures drawn from the outcome all use it (scenario_model.h)
  Scenario run = s;
  run.prepared = PreparedModelOf(s);
  VariantOutcome o = OutcomeOfRun(run, RunScenario(run, parts));
  o.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return o;
}

namespace {

// The 2n modes of links and motors at q_ref (dynamics/motor_modes.h; gravity's stiffness on the
// links when the run has gravity): the lowest and highest non-zero ω and their spread, what the
// free run's measured fit and spread are set against.
void AddMotorModeMetrics(const Scenario& s, const BuiltStiffness& law, std::map<std::string, double>& metrics) {
  try {
    const MotorModes modes = SolveMotorModes(law.K_ref, law.M_ref, s.motors->inertia,
                                             s.gravity ? law.G_ref : Eigen::MatrixXd());
    double low = std::numeric_limits<double>::infinity(), high = 0;
    for (int i = 0; i < modes.omega.size(); ++i) {
      if (modes.zero[i] || !std::isfinite(modes.omega[i])) continue;
      low = std::min(low, modes.omega[i]);
      high = std::max(high, modes.omega[i]);
    }
    if (high > 0) {
      metrics["motor_mode_omega_low"] = low;
      metrics["motor_mode_omega_high"] = high;
    }
    metrics["motor_mode_spread"] = NonZeroFrequencySpread(modes);
  } catch (const InputError&) {
    // K or M unusable for an eigen-solve: the builder has said why; no prediction
  }
}

}  // namespace

VariantOutcome OutcomeOfRun(const Scenario& s, RunResult run) {
  VariantOutcome o;
  o.scenario = s;
  o.run = std::move(run);
  o.model_settings = ModelSettingsLeftOn(s, PreparedModelOf(s)->get());
  MetricInputs in;
  in.joints = s.joints;  // the joints that take part, else every recorded joint
  if (in.joints.empty()) {
    for (const std::string& column : o.run.recording.columns()) {
      if (column.rfind("q:", 0) == 0) in.joints.push_back(column.substr(2));
    }
  }
  in.omega_nominal = s.metrics.omega_nominal;
  in.skip = s.metrics.skip;
  const std::optional<BuiltStiffness> law = LawAtStart(s);
  // mode_energy_share: a free run's motion is its springs' (and gravity's) alone; a throw is
  // driven by its motors, a virtual-coupling run by the robot and the human
  // (with a motor side the modes are the 2n of dynamics/motor_modes.h, motor_mode_*, not Eq. (3)'s)
  if (law && std::holds_alternative<FreeSimulationSpec>(s.kind) && !law->joints.empty() && !s.motor_side()) {
    for (const ScalarJoint& j : law->joints) in.modal_joints.push_back(j.name);
    in.M = law->M_ref;
    in.K = s.gravity ? Eigen::MatrixXd(law->K_ref + law->G_ref) : law->K_ref;  // gravity's stiffness in the linearisation
    in.q_ref = law->q_ref;
  }
  if (!o.run.diverged()) o.metrics = ComputeMetrics(o.run.recording, in);
  for (const auto& [name, value] : o.run.extra_metrics) o.metrics[name] = value;
  if (law && std::holds_alternative<FreeSimulationSpec>(s.kind) && s.motor_side()) AddMotorModeMetrics(s, *law, o.metrics);
  // what the recording cannot resolve is not evidence (metrics/frequency_resolution.h)
  if (o.run.recording.rows() >= 2) {
    const double dt = o.run.recording.at(1, 0) - o.run.recording.at(0, 0);
    const FrequencyResolution resolution = CheckFrequencyResolution(
        o.metrics, dt, !law ? 0 : s.motor_side() ? HighestMotorModeFrequency(*law, *s.motors) : HighestModeFrequency(*law));
    o.undecidable = resolution.undecidable;
    if (!resolution.warning.empty()) {
      o.run.warnings.push_back(resolution.warning);
      o.run.notes.push_back(s.name + "/" + s.variant + ": " + resolution.warning);
    }
  }
  NoteConstraints(s, o);
  if (s.motors && s.motors->driven() && std::holds_alternative<FreeSimulationSpec>(s.kind) && o.metrics.count("energy_drift")) {
    o.run.not_applicable["energy_drift"] = "the motor torques do work (motors.control: " +
                                           std::string(NameOf(kMotorControlNames, s.motors->control)) + ")";
  }
  if (std::holds_alternative<VirtualCouplingSpec>(s.kind) && o.metrics.count("energy_drift")) {
    // the robot's motors and the human add and take energy: its change is no conservation check
    o.run.not_applicable["energy_drift"] = "the robot's motors and the human do work on a virtual-coupling run";
  }
  o.windows = MetricWindows(s, o.metrics, o.run.stop_time);
  o.checks = EvaluateExpectations(s.expect, o.metrics, o.undecidable);
  return o;
}

std::string ModelSettingsNotice(const std::vector<ScenarioFile>& files) {
  std::string notice;
  std::vector<std::string> seen;
  for (const ScenarioFile& file : files) {
    for (const Scenario& s : file.variants) {
      std::string lines;
      for (const std::string& line : ModelSettingsLeftOn(s, PreparedModelOf(s)->get())) lines += "  " + line + "\n";
      if (lines.empty() || std::find(seen.begin(), seen.end(), s.model + lines) != seen.end()) continue;
      seen.push_back(s.model + lines);
      notice += "model settings left on (" + s.name + "/" + s.variant + ", " + s.model + "):\n" + lines;
    }
  }
  return notice;
}

const char* RunStatusName(RunStatus status) {
  switch (status) {
    case RunStatus::kPassed: return "passed";
    case RunStatus::kFailed: return "failed";
    case RunStatus::kDiverged: return "diverged";
    case RunStatus::kSolverFailed: return "solver_failed";
    case RunStatus::kAborted: return "aborted";
    case RunStatus::kError: return "error";
    case RunStatus::kSkipped: return "skipped";
    case RunStatus::kNotRun: return "not run";
  }
  return "?";
}

RunStatus StatusOf(const VariantOutcome& o) {
  switch (o.run.ending) {
    case RunEnding::kSolverFailed: return RunStatus::kSolverFailed;  // not a divergence: the optimiser gave up
    case RunEnding::kDiverged: return RunStatus::kDiverged;
    case RunEnding::kAborted: return RunStatus::kAborted;
    case RunEnding::kOk: break;
  }
  return o.passed() ? RunStatus::kPassed : RunStatus::kFailed;
}

std::string StatusDetail(const VariantOutcome& o) {
  switch (StatusOf(o)) {
    case RunStatus::kSolverFailed: return o.run.reason;  // Ipopt's status is in the reason
    case RunStatus::kDiverged:
    case RunStatus::kAborted: return "t = " + std::to_string(o.run.stop_time) + " s: " + o.run.reason;
    case RunStatus::kFailed: {
      std::string detail;
      for (const ExpectationResult& c : o.checks) {
        if (c.pass) continue;
        detail += (detail.empty() ? "" : "; ") + std::string(c.decidable ? "" : "not decidable: ") + DescribeBound(c.expectation);
      }
      return detail;
    }
    default: return "";
  }
}

const char* RunEndingName(RunEnding ending) {
  for (const auto& [value, name] : kRunEndingNames) {
    if (value == ending) return name;
  }
  return "?";
}

std::optional<RunEnding> RunEndingNamed(const std::string& name) {
  for (const auto& [value, text] : kRunEndingNames) {
    if (name == text) return value;
  }
  return std::nullopt;
}

const char* RunStatusText(const RunResult& run) { return RunEndingName(run.ending); }

bool HasReason(const RunResult& run) { return run.ending != RunEnding::kOk; }

}  // namespace xstiff
