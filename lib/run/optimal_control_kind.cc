// `optimal_control:`: the throw of Eq. (13)-(14) (ocp/). Its parts are the solver starts of its
// multistart (ocp/solve_throw.h): each solved from its own guess in a fresh Ipopt application,
// so a start solved in another process or on another shard is the same bytes; the run given
// every start picks the best and replays it. This file is the only place outside ocp/ that
// sees a start's type: everything else handles a part as the JSON object written here.
#include <cmath>

#include "ocp/run_optimal_control.h"
#include "ocp/solve_throw.h"
#include "run/run_kinds.h"

namespace xstiff {
namespace {

// The part's JSON: the start's Ipopt stats and the point it returned (ThrowTranscription::Pack
// layout), in this key order (output/part_files.h puts its own keys before them).
PartResult StartJson(const StartSolution& solution) {
  const SolveStats& st = solution.stats;
  PartResult j;
  j["seed"] = st.seed;
  j["status"] = st.status;
  j["status_name"] = st.status_name;
  j["success"] = st.success;
  j["iterations"] = st.iterations;
  j["objective"] = st.objective;
  j["ee_speed"] = st.ee_speed;
  j["constraint_violation"] = st.constraint_violation;
  if (!st.linear_solver_note.empty()) j["linear_solver_note"] = st.linear_solver_note;
  j["z"] = std::vector<double>(solution.z.data(), solution.z.data() + solution.z.size());
  return j;
}

// nothing for a result of another shape (a key missing or of the wrong type, a NaN as null)
std::optional<StartSolution> StartOf(const PartResult& j) {
  try {
    StartSolution solution;
    SolveStats& st = solution.stats;
    st.seed = j.at("seed").get<std::uint64_t>();
    st.status = j.at("status").get<int>();
    st.status_name = j.at("status_name").get<std::string>();
    st.success = j.at("success").get<bool>();
    st.iterations = j.at("iterations").get<int>();
    st.objective = j.at("objective").get<double>();
    st.ee_speed = j.at("ee_speed").get<double>();
    st.constraint_violation = j.at("constraint_violation").get<double>();
    st.linear_solver_note = j.value("linear_solver_note", std::string());
    const std::vector<double> z = j.at("z").get<std::vector<double>>();
    solution.z = Eigen::Map<const Eigen::VectorXd>(z.data(), static_cast<Eigen::Index>(z.size()));
    return solution;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

RunResult Run(const Scenario& s, const PartStore& parts) {
  StartStore starts;
  if (parts.load) {
    starts.load = [&parts](int start) -> std::optional<StartSolution> {
      const std::optional<PartResult> j = parts.load(start);
      return j ? StartOf(*j) : std::nullopt;
    };
  }
  if (parts.save) starts.save = [&parts](int start, const StartSolution& solution) { parts.save(start, StartJson(solution)); };
  return RunOptimalControl(s, starts);
}

// By multistart × N × joints³: the Hessian of each interval's block grows about cubically
// (measured 22 s for the 3-joint shoulder against 4 s for the double pendulum at the same
// multistart × N). A batch starts these before any simulation (RunKind::child_process).
double SolveCost(const Scenario& s) {
  const OptimalControlSpec& oc = *s.optimal_control();
  const double joints = static_cast<double>(s.initial.q.size());
  return oc.multistart * oc.N * joints * joints * joints;
}

int Multistart(const Scenario& s) { return s.optimal_control()->multistart; }

SolvedPart SolveStart(const Scenario& s, int start) {
  std::string note;
  const StartSolution solution = SolveOptimalControlStart(s, start, &note);
  return {StartJson(solution), note};
}

bool Plausible(const Scenario& s, const PartResult& j) {
  const std::optional<StartSolution> start = StartOf(j);
  return start && StartLooksSolved(s, *start);
}

}  // namespace

RunKind OptimalControlKind() {
  return {"optimal_control", "optimal_control", Run, SolveCost, true, {"start", Multistart, SolveStart, Plausible}};
}

}  // namespace xstiff
