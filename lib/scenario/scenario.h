// A scenario: one plain struct with in-class defaults and units, parsed and validated in one
// place, lib/scenario: scenario_loader.cc reads the file (variants, sweep), variant_parser.cc
// and one file per section turn each run's document into a Scenario. One YAML file holds a
// base and named variants; each variant resolves to a complete Scenario. Nothing downstream
// touches YAML. Closed sets of choices are enums with one name table each (common/enum_names.h).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "common/enum_names.h"
#include "scenario/motors_spec.h"
#include "scenario/optimal_control_spec.h"
#include "scenario/virtual_coupling_spec.h"
#include "scenario/report_spec.h"
#include "scenario/render_spec.h"
#include "scenario/sweep_spec.h"
#include "stiffness/stiffness_spec.h"

namespace xstiff {

enum class Integrator { kEuler, kRK4, kImplicit };
inline constexpr EnumName<Integrator> kIntegratorNames[] = {
    {Integrator::kRK4, "RK4"}, {Integrator::kEuler, "Euler"}, {Integrator::kImplicit, "implicit"}};

// Whether the model's own actuators act (scenario_model.h: a testbed starts clean).
enum class ModelActuators { kOff, kKeep };
inline constexpr EnumName<ModelActuators> kModelActuatorsNames[] = {
    {ModelActuators::kOff, "off"}, {ModelActuators::kKeep, "keep"}};

// The most steps one run may take (duration or T over timestep): a few minutes of stepping;
// beyond that a timestep or a duration is a typo, and the recording would not fit in memory.
inline constexpr double kMaxRunSteps = 2e8;

struct InitialState {
  std::vector<double> q;   // rad, one per model joint, model order (default: model's qpos0)
  std::vector<double> qd;  // rad/s, one per model joint (default: 0)
  // a start on or beyond a joint limit is refused (the limit's constraint force would act from
  // the first step, silently); `allow_at_limit: true` says the scenario means it
  bool allow_at_limit = false;
};

struct RecordSpec {
  double rate = 1000;      // Hz of simulated time; must divide 1/timestep into whole steps
  std::string site = "ee"; // site recorded as ee:x, ee:y, ee:z
};

struct MetricsSpec {
  double omega_nominal = 0;  // rad/s for orbit closure; 0 = √lambda of the stiffness law (or √k)
  double skip = 0;           // s of the start left out of the metrics
};

// When a free simulation counts as diverged besides a non-finite state or MuJoCo's bad-qacc
// warning. Only for runs without motors: optimal_control replays and robot runs are driven by
// actuators that add energy legitimately, so the loader rejects `divergence:` there.
struct DivergenceSpec {
  // stop when E(t) − E(0) > energy_growth · S, checked at every recorded sample, with the energy
  // scale S = E_kin(0) + |E_spring(0)| + m_total·|g|·2·extent (J; extent = MuJoCo's model size,
  // so the last term bounds any fall under gravity). A passive run never gains energy; 10 × S
  // leaves room for integrator drift and configuration-dependent K. 0 = off.
  double energy_growth = 10;
};

// The closed set of run kinds. A scenario is a free simulation unless it has an
// `optimal_control:` section (a throw solved with Ipopt and replayed in MuJoCo, lib/ocp) or a
// `virtual:` section (the Panda running the virtual system of Eq. (6)-(7), lib/virtual).
struct FreeSimulationSpec {};  // the model stepping under its stiffness law (lib/sim)
using RunKindSpec = std::variant<FreeSimulationSpec, OptimalControlSpec, VirtualCouplingSpec>;

struct Expectation {
  std::string metric;          // a name from docs/metrics.md
  std::optional<double> min;   // inclusive
  std::optional<double> max;   // inclusive
  std::string location;        // file:line of the expectation, for reports
};

struct PreparedModel;  // scenario_model.h

struct Scenario {
  std::string name;            // file stem unless `name:` is given
  std::string variant = "default";
  std::string base_variant = "default";  // the variant before `sweep:` expansion (= variant without one)
  std::vector<SweepCoordinate> sweep;    // where this run sits on the file's sweep grid; empty = none
  std::string description;
  std::string source_file;     // the YAML file
  std::string source_hash;     // FNV-1a 64 of the file's bytes, hex

  std::string model;           // MJCF path, resolved relative to the scenario file
  double duration = 10;        // s
  double timestep = 0.001;     // s
  Integrator integrator = Integrator::kRK4;
  bool gravity = true;         // false: model gravity set to zero
  bool cancel_bias = false;    // true: Coriolis/centrifugal terms cancelled (Eq. 1)
  std::vector<double> damping; // N·m·s/rad per joint (one value = all); empty = none, or the model's own
  bool damping_model = false;  // `damping: model`: keep the model's own damping and frictionloss
  ModelActuators model_actuators = ModelActuators::kOff;  // the model's actuators: off (no force) or keep

  // The joints that take part (`joints:`): the metrics, phase panels, plots and comparisons use
  // only these, and the stiffness law acts on them unless stiffness.joints says otherwise (a
  // throw's law acts on every joint: Eq. 12). Resolved at load: `joints:`, else the law's
  // joints, else empty = every hinge and slide joint of the model.
  std::vector<std::string> joints;

  InitialState initial;
  StiffnessSpec stiffness;
  RecordSpec record;
  MetricsSpec metrics;
  DivergenceSpec divergence;
  std::vector<Expectation> expect;
  // `motors:`: the motor side of the elastic joints (Eq. 9); none = ideal motors, θ̇ = u (Eq. 12)
  std::optional<MotorsSpec> motors;
  RunKindSpec kind;  // which run this is (lib/run/run_kinds.h runs it); one section at most
  std::optional<RenderSpec> render;  // render: frames for --render (lib/render); none = defaults

  // The model as the loader prepared it, shared by the variants of a file that prepare it alike
  // (scenario_model.h PreparedModelOf: used only while the scenario still matches it); not
  // part of the resolved scenario.
  std::shared_ptr<const PreparedModel> prepared;

  // the kind's section, or nullptr for another kind
  const OptimalControlSpec* optimal_control() const { return std::get_if<OptimalControlSpec>(&kind); }
  const VirtualCouplingSpec* virtual_coupling() const { return std::get_if<VirtualCouplingSpec>(&kind); }
  // the motors have a state of their own (θ, θ̇ in mjData.act): `motors:` with a control other than ideal
  bool motor_side() const { return motors && motors->has_motor_side(); }
};

struct ScenarioFile {
  std::string path;
  std::string name;
  std::string hash;
  std::vector<Scenario> variants;  // in file order; one "default" if the file has none; with a
                                   // sweep, every variant at every grid point (first axis slowest)
  std::vector<std::string> base_variants;  // the variants as written, before sweep expansion
  std::vector<SweepAxis> sweep;    // top-level `sweep:` axes; empty = none
  ReportSpec report;               // top-level `report:`: figures and claims for the report
};

// Parses, validates against the model, and resolves every variant. Throws InputError with
// file:line:column, the key path and what was expected.
ScenarioFile LoadScenarioFile(const std::string& path);

// The same from bytes already in memory, as if they were the file at `path`: errors name
// `path`, the default name is its stem, and model paths resolve relative to its folder. The
// file itself is never read (the fuzzer's entry point, fuzz/scenario_loader_fuzzer.cc).
ScenarioFile LoadScenarioText(const std::string& bytes, const std::string& path);

// The scenario with every default written out, as YAML (saved beside every run's output).
std::string ResolvedScenarioYaml(const Scenario& s);

// FNV-1a 64-bit of a byte string, 16 hex digits (identifies inputs; not cryptographic).
std::string HashHex(const std::string& bytes);

}  // namespace xstiff
