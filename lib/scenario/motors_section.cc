// Parsing and writing of `motors:`; the only place its YAML is read.
#include "scenario/motors_section.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include "dynamics/motor_modes.h"
#include "dynamics/rigid_body.h"
#include "stiffness/stiffness_builder.h"
#include "model/model.h"

namespace xstiff {
namespace {

const std::vector<std::string> kKeys = {"control", "joints", "inertia", "kp", "profile", "theta_rate", "loop_sweep", "torque_limit"};

std::string Str(double v) {
  std::ostringstream out;
  out << std::setprecision(6) << v;
  return out.str();
}

class MotorsParser {
 public:
  MotorsParser(const YamlReader& r, const std::string& label, std::vector<std::string> law_joints, const mjModel* m)
      : r_(r), label_(label), s_joints_(std::move(law_joints)), m_(m) {}

  MotorsSpec Parse(const YAML::Node& node, const Scenario& s) {
    r_.RequireMap(node, Path(""));
    r_.RejectUnknownKeys(node, Path(""), kKeys);
    MotorsSpec spec;
    if (node["control"]) spec.control = r_.Enum(node["control"], Path(".control"), kMotorControlNames);
    spec.joints = s_joints_;
    if (node["joints"]) {
      // a motor drives its link through the spring: only the law's joints can have one
      const std::vector<std::string> named = r_.DistinctNames(node["joints"], Path(".joints"));
      for (const std::string& j : named) {
        if (std::find(s_joints_.begin(), s_joints_.end(), j) == s_joints_.end()) {
          r_.Fail(node["joints"], Path(".joints"),
                  "joint '" + j + "' has no stiffness (the law acts on " + Join(s_joints_, ", ") +
                      "): a motor drives its link through the spring, so motors go on the law's joints");
        }
      }
      if (named != s_joints_) {
        r_.Fail(node["joints"], Path(".joints"),
                "expected every joint the stiffness law acts on, in its order (" + Join(s_joints_, ", ") +
                    "): each spring is between one motor and one link (Eq. 8-9)");
      }
    }
    const int n = static_cast<int>(spec.joints.size());
    if (node["inertia"]) spec.inertia = node["inertia"].IsMap() ? ScaledMass(node["inertia"], s) : Inertia(node["inertia"], n);
    if (node["kp"]) {
      spec.kp = r_.Numbers(node["kp"], Path(".kp"));
      if (spec.kp.size() == 1) spec.kp.assign(n, spec.kp[0]);
      if (static_cast<int>(spec.kp.size()) != n) {
        r_.Fail(node["kp"], Path(".kp"), "expected one value or one per motor (" + std::to_string(n) + ": " +
                                             Join(spec.joints, ", ") + ")");
      }
      for (double k : spec.kp) {
        if (!(k > 0)) r_.Fail(node["kp"], Path(".kp"), "expected K_P > 0 (N·m·s/rad): Eq. (11) τ = K_P(θ̇_d − θ̇), got " + Str(k));
      }
    }
    if (node["profile"]) spec.profile = Profile(node["profile"], n);
    if (node["theta_rate"]) {
      spec.theta_rate = r_.Numbers(node["theta_rate"], Path(".theta_rate"));
      if (spec.theta_rate.size() == 1) spec.theta_rate.assign(n, spec.theta_rate[0]);
      if (static_cast<int>(spec.theta_rate.size()) != n) {
        r_.Fail(node["theta_rate"], Path(".theta_rate"), "expected one value or one per motor (" + std::to_string(n) + ")");
      }
    }
    if (node["loop_sweep"]) {
      spec.loop_sweep = r_.Numbers(node["loop_sweep"], Path(".loop_sweep"));
      for (double k : spec.loop_sweep) {
        if (!(k > 0)) r_.Fail(node["loop_sweep"], Path(".loop_sweep"), "expected K_P values > 0 (N·m·s/rad), got " + Str(k));
      }
      if (spec.loop_sweep.size() > 100) {  // each is a replay of the whole throw
        r_.Fail(node["loop_sweep"], Path(".loop_sweep"), "expected at most 100 values");
      }
      if (!s.optimal_control() || spec.control != MotorControl::kVelocityLoop) {
        r_.Fail(node["loop_sweep"], Path(".loop_sweep"),
                "loop_sweep replays a throw's optimum through the velocity loop: only on a throw with control: velocity_loop");
      }
    }
    if (node["torque_limit"]) spec.torque_limit = TorqueLimit(node["torque_limit"], n);
    CheckAgainstControl(node, s, spec);
    if (s.optimal_control() && spec.control == MotorControl::kVelocityLoop) CheckLoopReplaySteps(node, s, spec);
    return spec;
  }

 private:
  std::string Path(const std::string& key) const { return "motors" + key + label_; }

  // {beta: β}: B = β·M(q_ref) on the law's joints, the case whose 2n modes have the closed form
  // ω² = λ(1 + 1/β) for K = λ·M(q_ref) (xstiff modes --motor-inertia); q_ref as the law's
  Eigen::MatrixXd ScaledMass(const YAML::Node& node, const Scenario& s) const {
    const std::string path = Path(".inertia");
    r_.RejectUnknownKeys(node, path, {"beta"});
    if (!node["beta"]) r_.Fail(node, path, "expected {beta: β}, B = β·M(q_ref), or numbers");
    const double beta = r_.PositiveNumber(node["beta"], path + ".beta");
    Eigen::VectorXd q = Eigen::VectorXd::Map(s.initial.q.data(), static_cast<int>(s.initial.q.size()));
    std::vector<int> dofs;
    for (size_t i = 0; i < s_joints_.size(); ++i) {
      const int j = mj_name2id(m_, mjOBJ_JOINT, s_joints_[i].c_str());
      dofs.push_back(m_->jnt_dofadr[j]);
      if (i < s.stiffness.q_ref.size()) q[m_->jnt_qposadr[j]] = s.stiffness.q_ref[i];  // the law's own q_ref
    }
    const DataPtr data = MakeData(m_);
    const Eigen::MatrixXd M = MassMatrix(m_, data.get(), q);
    const int n = static_cast<int>(dofs.size());
    Eigen::MatrixXd B(n, n);
    for (int i = 0; i < n; ++i) {
      for (int k = 0; k < n; ++k) B(i, k) = beta * M(dofs[i], dofs[k]);
    }
    return B;
  }

  // b (all motors), [b1, …] (diagonal) or [[…], …] (n x n, symmetric positive definite)
  Eigen::MatrixXd Inertia(const YAML::Node& node, int n) const {
    const std::string path = Path(".inertia");
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, n);
    const bool matrix = node.IsSequence() && node.size() > 0 && node[0].IsSequence();
    if (matrix) {
      if (static_cast<int>(node.size()) != n) r_.Fail(node, path, "expected " + std::to_string(n) + " rows (one per motor)");
      for (int i = 0; i < n; ++i) {
        const std::vector<double> row = r_.Numbers(node[i], path + "[" + std::to_string(i) + "]");
        if (static_cast<int>(row.size()) != n) {
          r_.Fail(node[i], path + "[" + std::to_string(i) + "]", "expected " + std::to_string(n) + " numbers");
        }
        for (int j = 0; j < n; ++j) B(i, j) = row[j];
      }
      // symmetric to round-off of the written digits
      const double scale = B.cwiseAbs().maxCoeff();
      if ((B - B.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale) r_.Fail(node, path, "expected a symmetric matrix B");
    } else {
      std::vector<double> values = r_.Numbers(node, path);
      if (values.size() == 1) values.assign(n, values[0]);
      if (static_cast<int>(values.size()) != n) {
        r_.Fail(node, path, "expected one value, one per motor (" + std::to_string(n) + ": " + Join(s_joints_, ", ") +
                                "), or an n x n matrix");
      }
      for (int i = 0; i < n; ++i) B(i, i) = values[i];
    }
    // positive definite: a motor with no or negative inertia has no Eq. (9)
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(B);
    const double smallest = eig.eigenvalues().minCoeff();
    if (!(smallest > 0)) {
      r_.Fail(node, path, "the motor inertia B must be positive definite (kg·m²; kg for a slide): its smallest eigenvalue is " +
                              Str(smallest) + "; for ideal motors (θ̇ = u) write control: ideal without inertia");
    }
    return B;
  }

  // |τ_i| ≤ torque_limit_i of a torque-controlled throw: one value or one per motor, each > 0
  std::vector<double> TorqueLimit(const YAML::Node& node, int n) const {
    const std::string path = Path(".torque_limit");
    std::vector<double> limit = r_.Numbers(node, path);
    if (limit.size() == 1) limit.assign(n, limit[0]);
    if (static_cast<int>(limit.size()) != n) {
      r_.Fail(node, path, "expected one value or one per motor (" + std::to_string(n) + ": " + Join(s_joints_, ", ") + ")");
    }
    for (double t : limit) {
      if (!(t > 0)) r_.Fail(node, path, "expected a torque limit > 0 (N·m): |τ_i| ≤ torque_limit_i, got " + Str(t));
    }
    return limit;
  }

  std::vector<std::vector<double>> Profile(const YAML::Node& node, int n) const {
    const std::string path = Path(".profile");
    if (!node.IsSequence() || node.size() == 0) r_.Fail(node, path, "expected rows [t, c_1, …, c_n] (s, then one command per motor)");
    std::vector<std::vector<double>> rows;
    for (size_t k = 0; k < node.size(); ++k) {
      const std::string row_path = path + "[" + std::to_string(k) + "]";
      std::vector<double> row = r_.Numbers(node[k], row_path);
      if (static_cast<int>(row.size()) != n + 1) {
        r_.Fail(node[k], row_path, "expected " + std::to_string(n + 1) + " numbers: t, then one command per motor (" +
                                       Join(s_joints_, ", ") + ")");
      }
      if (row[0] < 0 || (!rows.empty() && !(row[0] > rows.back()[0]))) {
        r_.Fail(node[k], row_path, "expected times ≥ 0 and strictly rising, got t = " + Str(row[0]));
      }
      rows.push_back(std::move(row));
    }
    return rows;
  }

  // A throw's loop replays split each step until the loop's pole p = max eig(B⁻¹K_P) gives
  // p·h ≤ 0.25 (ocp/mujoco_replay.h LoopSubsteps): a K_P or a B that would need more steps than
  // a run may take (kMaxRunSteps) is a typo, refused here rather than found minutes into a run.
  void CheckLoopReplaySteps(const YAML::Node& node, const Scenario& s, const MotorsSpec& spec) const {
    const int n = static_cast<int>(spec.joints.size());
    const double steps = std::round(s.optimal_control()->T / s.timestep);
    auto fastest = [&](const Eigen::VectorXd& kp) {
      const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> loop(Eigen::MatrixXd(kp.asDiagonal()), spec.inertia);
      return loop.info() == Eigen::Success ? loop.eigenvalues().maxCoeff() : std::numeric_limits<double>::infinity();
    };
    auto check = [&](const Eigen::VectorXd& kp, const YAML::Node& at, const std::string& path) {
      const double p = fastest(kp);
      const double substeps = std::max(1.0, std::ceil(s.timestep * p / 0.25));
      if (!(steps * substeps <= kMaxRunSteps)) {
        std::ostringstream msg;
        msg << std::setprecision(3) << "the loop's pole max eig(B⁻¹K_P) = " << p << " 1/s needs steps of " << 0.25 / p
            << " s (p·h ≤ 0.25) for its replay: " << steps * substeps << " steps over T, more than "
            << kMaxRunSteps << "; lower K_P or raise B";
        r_.Fail(at, path, msg.str());
      }
    };
    check(Eigen::VectorXd::Map(spec.kp.data(), n), node["kp"], Path(".kp"));
    for (double k : spec.loop_sweep) check(Eigen::VectorXd::Constant(n, k), node["loop_sweep"], Path(".loop_sweep"));
  }

  void CheckAgainstControl(const YAML::Node& node, const Scenario& s, const MotorsSpec& spec) const {
    const bool throw_run = s.optimal_control() != nullptr;
    const YAML::Node control = node["control"] ? node["control"] : node;
    if (spec.has_motor_side() && spec.inertia.size() == 0) {
      r_.Fail(node, Path(""), "control: " + std::string(NameOf(kMotorControlNames, spec.control)) +
                                  " gives each motor a state θ, θ̇ (Eq. 9): set inertia (kg·m²) too");
    }
    if (spec.control == MotorControl::kVelocityLoop && spec.kp.empty()) {
      r_.Fail(node, Path(""), "control: velocity_loop needs kp, the loop gain K_P of Eq. (11) (N·m·s/rad per motor)");
    }
    if (spec.control != MotorControl::kVelocityLoop && !spec.kp.empty()) {
      r_.Fail(node["kp"], Path(".kp"), "kp is the velocity loop's gain: only with control: velocity_loop");
    }
    if (!spec.driven() && !spec.profile.empty()) {
      r_.Fail(node["profile"], Path(".profile"), "a profile is the command of control: torque or velocity_loop");
    }
    if (!spec.has_motor_side() && !spec.theta_rate.empty()) {
      r_.Fail(node["theta_rate"], Path(".theta_rate"), "ideal motors have no state of their own (θ̇ = u)");
    }
    if (!spec.torque_limit.empty() && !(throw_run && spec.control == MotorControl::kTorque)) {
      r_.Fail(node["torque_limit"], Path(".torque_limit"),
              "torque_limit bounds the optimised τ of a throw with control: torque; " +
                  std::string(throw_run ? "this throw's motors are not torque-controlled"
                                        : "a free run's torque is its profile, not optimised"));
    }
    if (throw_run) {
      // a variable stiffness (optimal_control.vsa) is optimised with ideal motors (θ̇ = u) and may be
      // replayed through a velocity loop (K(s(t)) on both sides of the spring, ocp/vsa_spring.h);
      // torque control would put Eq. (9)'s row K(s)(θ − q), bilinear in s, into the transcription,
      // which the torque-controlled throw (ocp/motor_dynamics.h) does not have
      if (s.optimal_control()->vsa && spec.control == MotorControl::kTorque) {
        r_.Fail(control, Path(".control"), "optimal_control.vsa is optimised with ideal motors: control ideal, or "
                                           "velocity_loop to replay it through a finite loop; torque is not available with vsa");
      }
      // the refinement interpolates [θ, q, q̇] (and s), the ideal-motor state (ocp/refine_throw.h)
      if (s.optimal_control()->refine > 0 && spec.control == MotorControl::kTorque) {
        r_.Fail(control, Path(".control"), "optimal_control.refine refines throws with ideal motors (θ̇ = u); not with torque control");
      }
      if (spec.control == MotorControl::kFree) {
        r_.Fail(control, Path(".control"), "a throw drives its motors: control ideal (θ̇ = u, Eq. 12), velocity_loop "
                                           "(Eq. 11, tracking the optimal u) or torque (τ optimised, Eq. 8-9)");
      }
      // torque control: the Eq. 13-14 problem on the full Eq. 8-9 dynamics, τ the control (ocp/motor_dynamics.h)
      if (spec.control == MotorControl::kTorque && spec.torque_limit.empty()) {
        r_.Fail(control, Path(".control"), "a throw with torque-controlled motors optimises τ within |τ_i| ≤ torque_limit_i: "
                                           "set torque_limit (N·m, one value or one per motor)");
      }
      if (!spec.profile.empty()) {
        r_.Fail(node["profile"], Path(".profile"), "a throw's velocity loop tracks the optimal u: no profile");
      }
      if (spec.control == MotorControl::kTorque && !spec.theta_rate.empty()) {
        r_.Fail(node["theta_rate"], Path(".theta_rate"),
                "a torque-controlled throw starts at rest, x(0) = [θ0, q0, 0, 0]: no theta_rate");
      }
    }
  }

  const YamlReader& r_;
  std::string label_;
  std::vector<std::string> s_joints_;  // the stiffness law's joints, the motors'
  const mjModel* m_;
};

}  // namespace

void ParseMotorsSection(const YamlReader& r, const YAML::Node& doc, const std::string& label, const mjModel* m,
                        const std::vector<std::string>& names, Scenario& s) {
  const YAML::Node node = doc["motors"];
  if (!node) return;
  const std::string path = "motors" + label;
  if (s.virtual_coupling()) {
    r.Fail(r.KeyOf(doc, "motors"), path,
           "a virtual-coupling run has no joint springs: its springs are virtual (Eq. 6-7), computed by the robot's "
           "controller, with no motor side; motors: is for free runs and throws");
  }
  if (s.stiffness.law == "none") {
    r.Fail(r.KeyOf(doc, "motors"), path,
           "the run has no springs (stiffness.law: none): a motor drives its link through the spring (Eq. 8-9)");
  }
  // the law's joints: stiffness.joints, empty = every joint (model order)
  MotorsParser parser(r, label, s.stiffness.joints.empty() ? names : s.stiffness.joints, m);
  s.motors = parser.Parse(node, s);
  // orbit_closure's ω: the law's √λ holds the motors still; with a motor side, unless the file
  // sets metrics.omega_nominal, the lowest non-zero ω of the 2n modes at q_ref (for K = λ·M(q0),
  // B = β·M(q0) every one of them, √(λ(1 + 1/β)))
  const YAML::Node metrics = doc["metrics"];
  const bool given = metrics && metrics.IsMap() && metrics["omega_nominal"] && r.Number(metrics["omega_nominal"], "metrics.omega_nominal" + label) > 0;
  if (s.motor_side() && !given) {
    const BuiltStiffness built = r.Located(node, path, [&] { return BuildStiffness(m, s.stiffness, s.initial.q, s.initial.qd); });
    try {
      const MotorModes modes = SolveMotorModes(built.K_ref, built.M_ref, s.motors->inertia);
      for (int i = 0; i < modes.omega.size(); ++i) {
        if (!modes.zero[i] && std::isfinite(modes.omega[i])) {
          s.metrics.omega_nominal = modes.omega[i];  // ascending: the first is the lowest
          break;
        }
      }
    } catch (const InputError&) {
      // no usable eigen-solve (an indefinite K the law allowed): the law's nominal ω stays
    }
  }
}

void WriteMotorsSection(YAML::Emitter& out, const Scenario& s) {
  if (!s.motors) return;
  const MotorsSpec& spec = *s.motors;
  out << YAML::Key << "motors" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "control" << YAML::Value << NameOf(kMotorControlNames, spec.control);
  out << YAML::Key << "joints" << YAML::Value << YAML::Flow << spec.joints;
  if (spec.inertia.size() > 0) {
    const Eigen::MatrixXd& B = spec.inertia;
    const bool diagonal = (B - Eigen::MatrixXd(B.diagonal().asDiagonal())).cwiseAbs().maxCoeff() == 0;
    out << YAML::Key << "inertia" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (int i = 0; i < B.rows(); ++i) {
      if (diagonal) {
        out << B(i, i);
        continue;
      }
      out << YAML::Flow << YAML::BeginSeq;
      for (int j = 0; j < B.cols(); ++j) out << B(i, j);
      out << YAML::EndSeq;
    }
    out << YAML::EndSeq;
  }
  if (!spec.kp.empty()) out << YAML::Key << "kp" << YAML::Value << YAML::Flow << spec.kp;
  if (!spec.profile.empty()) {
    out << YAML::Key << "profile" << YAML::Value << YAML::BeginSeq;
    for (const auto& row : spec.profile) out << YAML::Flow << row;
    out << YAML::EndSeq;
  }
  if (!spec.theta_rate.empty()) out << YAML::Key << "theta_rate" << YAML::Value << YAML::Flow << spec.theta_rate;
  if (!spec.loop_sweep.empty()) out << YAML::Key << "loop_sweep" << YAML::Value << YAML::Flow << spec.loop_sweep;
  if (!spec.torque_limit.empty()) out << YAML::Key << "torque_limit" << YAML::Value << YAML::Flow << spec.torque_limit;
  out << YAML::EndMap;
}

}  // namespace xstiff
