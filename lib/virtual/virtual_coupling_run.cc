#include "virtual/virtual_coupling_run.h"

#include <cmath>
#include <sstream>

#include "common/cancellation.h"
#include "common/errors.h"
#include "interaction/interaction.h"
#include "robot/velocity_interface.h"
#include "scenario/scenario_model.h"
#include "sim/constraint_log.h"
#include "sim/recording_row.h"
#include "sim/simulation.h"
#include "stiffness/stiffness_builder.h"
#include "virtual/torque_estimate.h"
#include "virtual/virtual_metrics.h"
#include "virtual/virtual_system.h"

namespace xstiff {
namespace {

std::string EventText(double time, const std::string& what) {
  std::ostringstream s;
  s << "event t = " << time << " s: " << what;
  return s.str();
}

std::vector<std::string> Columns(const std::vector<ScalarJoint>& joints, const std::vector<ScalarJoint>& active) {
  std::vector<std::string> columns = RecordingColumns(joints);
  for (const ScalarJoint& j : active) columns.push_back("qhat:" + j.name);
  for (const ScalarJoint& j : active) columns.push_back("qhatd:" + j.name);
  for (const ScalarJoint& j : joints) columns.push_back("qd_des:" + j.name);
  for (const ScalarJoint& j : joints) columns.push_back("tau_ext:" + j.name);
  for (const char* c : {"f_ext:x", "f_ext:y", "f_ext:z"}) columns.push_back(c);
  // each active joint's own energy, ½M_ii q̇_i² + ½K_ii (q_i − q̂0_i)² (virtual_metrics.h,
  // distal_share): what Fig. 8 shows moving from q2 to q4
  for (const ScalarJoint& j : active) columns.push_back("E_joint:" + j.name);
  return columns;
}

// m = J_a M_a⁻¹ J_aᵀ d: the end-effector motion the active joints' mobility gives a push along
// d (measured.md: the coupled robot's path runs along it, not along d itself).
Eigen::Vector3d MobilityDirection(const mjModel* m, const mjData* d, int site, const std::vector<ScalarJoint>& active,
                                  const Eigen::MatrixXd& M_a, const Eigen::Vector3d& direction) {
  std::vector<mjtNum> jacp(3 * m->nv);
  mj_jacSite(m, d, jacp.data(), nullptr, site);
  Eigen::MatrixXd J_a(3, active.size());
  for (size_t c = 0; c < active.size(); ++c) {
    for (int r = 0; r < 3; ++r) J_a(r, c) = jacp[r * m->nv + active[c].dof_adr];
  }
  return J_a * M_a.ldlt().solve(J_a.transpose() * direction);
}

}  // namespace

// Everything one run holds between steps.
struct VirtualCouplingLoop::State {
  explicit State(const Scenario& scenario) : s(scenario) {}
  Scenario s;
  // a copy of the run's prepared model (scenario_model.h), not a compile: the robot interface
  // adds its joint damping D to it (robot/joint_velocity_interface.h)
  ModelPtr model;
  DataPtr data;
  mjModel* m = nullptr;
  mjData* d = nullptr;
  int nv = 0, n = 0, site = -1;
  std::vector<ScalarJoint> joints, active;
  Eigen::VectorXd q_initial, q_equilibrium;
  RunResult result;
  ConstraintLog constraints;  // what the model's limits, contacts and equalities did (metrics.json)
  VirtualRunFacts facts;
  std::unique_ptr<JointVelocityInterface> robot;
  long steps_per_tick = 1, steps_per_sample = 1, steps = 0, k = 0;
  double tick_dt = 0;
  std::unique_ptr<VirtualSystem> virtual_system;
  std::unique_ptr<ExternalTorqueEstimate> estimate;
  std::vector<std::unique_ptr<Interaction>> interactions;
  std::vector<double> row;
  InteractionOutput human;
  Eigen::VectorXd tau_meas, tau_a, qd_des, tau_ctrl;
  Eigen::MatrixXd M_full, M_a;
  std::vector<mjtNum> M_rowmajor;
  InteractionContext context;
  bool open_ended = false, ended = false;
};

VirtualCouplingLoop::VirtualCouplingLoop(const Scenario& scenario, bool open_ended) : st_(std::make_unique<State>(scenario)) {
  State& x = *st_;
  const Scenario& s = x.s;
  XSTIFF_CHECK(s.virtual_coupling() != nullptr);
  const VirtualCouplingSpec& vc = *s.virtual_coupling();
  x.open_ended = open_ended;
  x.model = ModelPtr(mj_copyModel(nullptr, PreparedModelOf(s)->get()));
  x.m = x.model.get();
  x.data = MakeData(x.m);
  x.d = x.data.get();
  mjModel* m = x.m;
  mjData* d = x.d;
  x.nv = m->nv;
  const int nv = x.nv;
  x.joints = ScalarJoints(m);
  x.q_initial = Eigen::Map<const Eigen::VectorXd>(s.initial.q.data(), m->nq);
  mju_copy(d->qpos, s.initial.q.data(), m->nq);
  mju_copy(d->qvel, s.initial.qd.data(), nv);

  BuiltStiffness built = BuildStiffness(m, s.stiffness, s.initial.q);  // K of the virtual system
  x.result.warnings = built.warnings;
  x.active = built.joints;
  x.n = static_cast<int>(x.active.size());
  const int n = x.n;
  for (const ScalarJoint& j : x.active) x.facts.active.push_back(j.name);
  x.facts.q_hat0 = built.q_ref;
  x.facts.M_diag = built.M_ref.diagonal();
  x.facts.K_diag = built.K_ref.diagonal();
  x.facts.omega_nominal = s.metrics.omega_nominal;

  x.robot = std::make_unique<JointVelocityInterface>(m, vc.robot, x.q_initial);  // adds its damping D to m
  x.steps_per_tick = std::max(1L, std::lround(x.robot->dt() / s.timestep));
  x.steps_per_sample = std::max(1L, std::lround(1.0 / (s.record.rate * s.timestep)));
  x.steps = std::lround(s.duration / s.timestep);
  x.tick_dt = x.steps_per_tick * s.timestep;

  Eigen::VectorXd q_hat_initial(n);
  x.q_equilibrium = x.q_initial;  // q̂0 on the active joints, q(0) elsewhere
  for (int i = 0; i < n; ++i) {
    q_hat_initial[i] = x.q_initial[x.active[i].qpos_adr];
    x.q_equilibrium[x.active[i].dof_adr] = built.q_ref[i];
  }
  x.virtual_system = std::make_unique<VirtualSystem>(std::move(built), q_hat_initial);
  x.estimate = std::make_unique<ExternalTorqueEstimate>(vc.virtual_system, nv, x.tick_dt);
  for (const InteractionSpec& spec : vc.interactions) x.interactions.push_back(MakeInteraction(m, spec));

  x.site = RequireSite(m, s.record.site);
  x.result.recording = Recording(Columns(x.joints, x.active));
  if (!open_ended) x.result.recording.Reserve(static_cast<size_t>(x.steps / x.steps_per_sample + 1));
  x.row.resize(x.result.recording.columns().size());

  x.human.tau.setZero(nv);
  x.human.force.setZero();
  x.tau_meas = Eigen::VectorXd::Zero(nv);
  x.tau_a.resize(n);
  x.qd_des = Eigen::VectorXd::Zero(nv);
  x.tau_ctrl.resize(nv);
  x.M_full.resize(nv, nv);
  x.M_a.resize(n, n);
  x.M_rowmajor.resize(nv * nv);
  x.context = InteractionContext{m, d, &x.q_equilibrium};
}

VirtualCouplingLoop::~VirtualCouplingLoop() = default;

void VirtualCouplingLoop::AddInteraction(std::unique_ptr<Interaction> interaction) {
  st_->interactions.push_back(std::move(interaction));
}

const mjModel* VirtualCouplingLoop::model() const { return st_->m; }
const mjData* VirtualCouplingLoop::data() const { return st_->d; }
const Scenario& VirtualCouplingLoop::scenario() const { return st_->s; }
long VirtualCouplingLoop::step_index() const { return st_->k; }
bool VirtualCouplingLoop::ended() const { return st_->ended; }
const std::string& VirtualCouplingLoop::end_reason() const { return st_->result.reason; }
const Recording& VirtualCouplingLoop::recording() const { return st_->result.recording; }
const std::vector<ScalarJoint>& VirtualCouplingLoop::active_joints() const { return st_->active; }
const Eigen::VectorXd& VirtualCouplingLoop::q_hat0() const { return st_->facts.q_hat0; }

// One pass of the loop at step k: mj_step1, the control tick (every steps_per_tick), the sample
// (every steps_per_sample); then, unless this is the last pass, mj_step2 and the checks.
bool VirtualCouplingLoop::Step() { return Pass(false); }

bool VirtualCouplingLoop::Pass(bool last) {
  State& x = *st_;
  if (x.ended) return false;
  const Scenario& s = x.s;
  const VirtualCouplingSpec& vc = *s.virtual_coupling();
  const mjModel* m = x.m;
  mjData* d = x.d;
  const int nv = x.nv, n = x.n;
  const long k = x.k;
  RunResult& result = x.result;
  VirtualRunFacts& facts = x.facts;
  const std::vector<ScalarJoint>& active = x.active;
  VirtualSystem& virtual_system = *x.virtual_system;
  InteractionOutput& human = x.human;
  Eigen::VectorXd &tau_meas = x.tau_meas, &tau_a = x.tau_a, &qd_des = x.qd_des, &tau_ctrl = x.tau_ctrl;
  Eigen::MatrixXd &M_full = x.M_full, &M_a = x.M_a;
  std::vector<double>& row = x.row;

  mj_step1(m, d);  // positions, velocities, M(q), bias at the current state
  if (k % x.steps_per_tick == 0) {
    human.Clear();
    human.events.clear();
    for (auto& interaction : x.interactions) interaction->Apply(x.context, human);
    for (const InteractionEvent& e : human.events) result.warnings.push_back(EventText(e.time, e.what));
    tau_meas = x.estimate->Update(human.tau);

    // M_a: the active block of the rigid-body mass matrix at the measured q (armature is
    // the motors' inertia, not the links': franka::Model::mass has none either)
    mj_fullM(m, x.M_rowmajor.data(), d->qM);
    M_full = Eigen::Map<Eigen::Matrix<mjtNum, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(x.M_rowmajor.data(), nv, nv);
    for (int r = 0; r < n; ++r) {
      tau_a[r] = tau_meas[active[r].dof_adr];
      for (int c = 0; c < n; ++c) M_a(r, c) = M_full(active[r].dof_adr, active[c].dof_adr);
      M_a(r, r) -= m->dof_armature[active[r].dof_adr];
    }
    if (k == 0) {
      for (const InteractionSpec& spec : vc.interactions) {
        if (const PushSpec* push = std::get_if<PushSpec>(&spec); push && !facts.push_direction && push->body.empty()) {
          facts.push_direction = Eigen::Vector3d(push->direction.data()).normalized();
          facts.mobility_direction =
              MobilityDirection(m, d, RequireSite(m, push->site), active, M_a, *facts.push_direction);
          const Eigen::Vector3d u = facts.mobility_direction->normalized();
          std::ostringstream note;
          note << "note: mobility direction J_a M_a⁻¹ J_aᵀ d of the push = (" << u[0] << ", " << u[1] << ", " << u[2] << ")";
          result.warnings.push_back(note.str());
        }
      }
    }
    virtual_system.Step(M_a, tau_a, x.tick_dt);  // Eq. (6)-(7)
    for (int i = 0; i < n; ++i) qd_des[active[i].dof_adr] = virtual_system.qd_hat()[i];

    if (std::optional<LimitViolation> v = x.robot->Command(qd_des, d->time)) {
      ++facts.limit_violations;
      result.warnings.push_back("limit violation: " + v->Describe());
      if (vc.robot.abort_on_limit) {
        facts.aborted = true;
        result.ending = RunEnding::kAborted;
        result.reason = "motion aborted (like libfranka's reflex): " + v->Describe();
      }
    }
    x.robot->Torque(m, d, tau_ctrl);
    for (int i = 0; i < nv; ++i) d->qfrc_applied[i] = tau_ctrl[i] + human.tau[i];
  }

  if (k % x.steps_per_sample == 0) {
    const RunEnergies energies = ComputeRunEnergies(m, d, virtual_system.SpringEnergy());
    size_t c = FillRecordingRow(d, x.joints, x.site, energies, row.data());
    for (int i = 0; i < n; ++i) row[c++] = virtual_system.q_hat()[i];
    for (int i = 0; i < n; ++i) row[c++] = virtual_system.qd_hat()[i];
    for (int i = 0; i < nv; ++i) row[c++] = qd_des[i];
    for (int i = 0; i < nv; ++i) row[c++] = tau_meas[i];
    for (int a = 0; a < 3; ++a) row[c++] = human.force[a];
    for (int i = 0; i < n; ++i) {
      const double qd = d->qvel[active[i].dof_adr], dq = d->qpos[active[i].qpos_adr] - facts.q_hat0[i];
      row[c++] = 0.5 * facts.M_diag[i] * qd * qd + 0.5 * facts.K_diag[i] * dq * dq;
    }
    result.recording.Append(row.data());
  }
  if (facts.aborted || last || (!x.open_ended && k == x.steps)) {
    x.ended = true;
    return false;
  }
  mj_step2(m, d);
  ThrowIfInterrupted(d->time);
  x.constraints.Observe(d, d->time);

  result.reason = DivergenceReason(m, d);
  if (!result.reason.empty()) {
    result.reason = x.constraints.WithActingBefore(m, result.reason, d->time, 10 * m->opt.timestep);
    result.ending = RunEnding::kDiverged;
    x.ended = true;
    return false;
  }
  ++x.k;
  return true;
}

RunResult VirtualCouplingLoop::Finish(const std::vector<InteractionSpec>& added) {
  State& x = *st_;
  if (!x.ended) Pass(true);  // an open-ended run ends at its current step, as a run of that duration does
  VirtualCouplingSpec vc = *x.s.virtual_coupling();
  vc.interactions.insert(vc.interactions.end(), added.begin(), added.end());
  XSTIFF_CHECK(vc.interactions.size() == x.interactions.size());
  RunResult& result = x.result;
  VirtualRunFacts& facts = x.facts;
  const std::vector<std::unique_ptr<Interaction>>& interactions = x.interactions;
  result.stop_time = x.d->time;
  result.constraints = x.constraints.Activity(x.m);

  // the free-motion window starts when the last interaction let go
  facts.free_from = vc.virtual_system.free_from;
  double last_release = 0;
  for (const auto& interaction : interactions) {
    if (std::isnan(interaction->began())) result.warnings.push_back(interaction->Name() + " never acted");
    if (!std::isnan(interaction->ended())) last_release = std::max(last_release, interaction->ended());
  }
  if (facts.free_from < 0) facts.free_from = last_release;
  for (size_t i = 0; i < vc.interactions.size(); ++i) {
    if (std::holds_alternative<HoldSpec>(vc.interactions[i]) && !facts.hold_begin && !std::isnan(interactions[i]->ended())) {
      facts.hold_begin = interactions[i]->began();
      facts.hold_end = interactions[i]->ended();
    }
    if (const GuideSpec* g = std::get_if<GuideSpec>(&vc.interactions[i]); g && g->path == GuidePath::kEllipse) facts.ellipse = true;
    // the first line guide that let go: the slingshot's draw, hold and release
    if (const GuideSpec* g = std::get_if<GuideSpec>(&vc.interactions[i]);
        g && g->path == GuidePath::kLine && !facts.draw_direction && !std::isnan(interactions[i]->ended())) {
      facts.draw_direction = Eigen::Vector3d(g->offset.data()).normalized();
      facts.draw_begin = interactions[i]->began();
      facts.hold_begin_line = facts.draw_begin + g->draw;
      facts.draw_release = interactions[i]->ended();
    }
  }
  facts.torque_saturations = x.robot->torque_saturations();
  if (!result.diverged()) result.extra_metrics = VirtualCouplingMetrics(result.recording, facts);
  return std::move(result);
}

RunResult RunVirtualCoupling(const Scenario& s) {
  VirtualCouplingLoop loop(s);
  while (loop.Step()) {
  }
  return loop.Finish();
}

}  // namespace xstiff
