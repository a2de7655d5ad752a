// Spong's motor side of an elastic joint, Eq. (9):  B θ̈ + K(θ − q) = τ,
// with the motor torque τ from its control: free (τ = 0), torque (τ given), or the motor
// velocity loop of Eq. (11), τ = K_P (θ̇_d − θ̇), with a finite diagonal K_P. The limit
// ε = K_P⁻¹ → 0 of that loop is the ideal motor θ̇ = θ̇_d (Eq. 12), which has no motor side:
// MotorControl::kIdeal is today's model, θ integrated from u, and no MotorSide exists for it.
//
// θ and θ̇ live in mjData.act, as activations of two zero-gain actuators per joint with
// dyntype "user" (scenario_model.h PreparedModel): MuJoCo's integrator (RK4) advances them
// with qpos and qvel, so every stage sees one consistent state of the 2n-DoF system. Their
// derivatives come from mjcb_act_dyn (passive_dispatch.h: the bound set's ActDot), which
// MuJoCo calls after mj_passive in each stage (mj_fwdVelocity before mj_fwdActuation): this
// force computes θ̈ in Add(), right after the spring's Add() has computed the stage's link
// torque K(θ − q), and hands it out in ActDot(). It adds nothing to qfrc_passive: the springs
// are the only coupling between motors and links (Spong's assumption: no gyroscopic coupling).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "common/enum_names.h"
#include "stiffness/passive_dispatch.h"
#include "stiffness/spring_force.h"

namespace xstiff {

enum class MotorControl { kIdeal, kFree, kTorque, kVelocityLoop };
inline constexpr EnumName<MotorControl> kMotorControlNames[] = {{MotorControl::kIdeal, "ideal"},
                                                                {MotorControl::kFree, "free"},
                                                                {MotorControl::kTorque, "torque"},
                                                                {MotorControl::kVelocityLoop, "velocity_loop"}};

// Where one motor's state and command sit in MuJoCo's arrays, per spring joint (the law's order).
struct MotorSlots {
  std::vector<int> theta_act;       // act address of θ_i
  std::vector<int> rate_act;        // act address of θ̇_i
  std::vector<int> theta_actuator;  // actuator id whose activation is θ_i
  std::vector<int> rate_actuator;   // actuator id whose activation is θ̇_i; its ctrl is the command
                                    // (τ_i for torque, θ̇_d,i for velocity_loop)
  int work_act = -1;                // act address of W = ∫ θ̇ᵀτ dt, the motors' work, integrated
  int work_actuator = -1;           // with the state (the energy balance to the integrator's accuracy)
};

struct MotorSideParams {
  Eigen::MatrixXd B;   // (n x n) motor inertia, kg·m² (kg for a slide), symmetric positive definite
  MotorControl control = MotorControl::kFree;  // never kIdeal here
  Eigen::VectorXd kp;  // (n) N·m·s/rad, the diagonal K_P of Eq. (11) (velocity_loop only)
  MotorSlots slots;
};

class MotorSide : public PassiveForce {
 public:
  // stage_link_torque: the torque K(θ − q) the springs put on the links this stage, per joint
  // (SpringForce::last_torque(), or a variable stiffness's: ocp/vsa_spring.h), held by a force
  // anchored at slots.theta_act and pushed before this one in the same set
  MotorSide(MotorSideParams params, const Eigen::VectorXd& stage_link_torque);

  // θ̈ = B⁻¹(τ − K(θ − q)) at this stage (Eq. 9); no allocation
  void Add(const mjModel* m, mjData* d) override;
  // act_dot of θ_i is θ̇_i; of θ̇_i the θ̈_i of this stage
  bool ActDot(const mjModel* m, const mjData* d, int actuator, mjtNum* act_dot) const override;

  // diagnostics at the state held in d (they may allocate)
  Eigen::VectorXd Theta(const mjData* d) const;
  Eigen::VectorXd ThetaRate(const mjData* d) const;
  Eigen::VectorXd Torque(const mjData* d) const;  // τ (n), N·m, from the control and the command
  double KineticEnergy(const mjData* d) const;    // ½ θ̇ᵀ B θ̇, J
  double Power(const mjData* d) const;            // θ̇ᵀ τ, W: the work rate of the motor torques
  double Work(const mjData* d) const;             // J, ∫₀ᵗ θ̇ᵀτ dt as integrated (slots.work_act)

  const MotorSideParams& params() const { return params_; }

 private:
  void TorqueInto(const mjData* d, Eigen::VectorXd& tau) const;

  MotorSideParams params_;
  const Eigen::VectorXd& link_torque_;
  Eigen::MatrixXd B_inverse_;
  int n_ = 0;
  // scratch and the stage's result, sized once
  Eigen::VectorXd tau_, theta_acc_;
  double power_ = 0;  // θ̇ᵀτ this stage
};

}  // namespace xstiff
