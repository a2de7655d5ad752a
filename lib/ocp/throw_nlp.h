// Thin Ipopt TNLP adapter over ThrowTranscription: every call is forwarded, nothing is
// computed here. Decision-vector and constraint layout: hermite_simpson.h. Constraints: the
// defects, equalities (g_l = g_u = 0), then the control-shape rows of control_shape.h,
// |2u_m − ½(u_a + u_b)| ≤ θ̇_max, which bound u(t) between the points (τ: tau_max_i), then with
// torque-controlled motors the motor-speed rows of motor_rate_shape.h; indices are C style.
#pragma once

#include <IpTNLP.hpp>
#include <Eigen/Dense>

#include "ocp/throw_transcription.h"

namespace xstiff {

class ThrowNlp : public Ipopt::TNLP {
 public:
  // transcription must outlive the adapter; z0 is the starting point (NumVariables)
  ThrowNlp(ThrowTranscription& transcription, Eigen::VectorXd z0)
      : transcription_(transcription), z0_(std::move(z0)) {}

  // the point Ipopt returned (whatever its status) and the solver's verdict
  const Eigen::VectorXd& z() const { return z_; }
  Ipopt::SolverReturn solver_return() const { return solver_return_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m,
                          bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda,
              Ipopt::Index nele_hess, Ipopt::Index* iRow, Ipopt::Index* jCol,
              Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  // called by Ipopt only with nlp_scaling_method user-scaling (optimal_control.scaling: bounds
  // with a variable stiffness, solve_throw.cc): bound_scaling.h
  bool get_scaling_parameters(Ipopt::Number& obj_scaling, bool& use_x_scaling, Ipopt::Index n,
                              Ipopt::Number* x_scaling, bool& use_g_scaling, Ipopt::Index m,
                              Ipopt::Number* g_scaling) override;
  // false once SIGINT/SIGTERM arrived (common/cancellation.h): Ipopt stops with User_Requested_Stop
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number d_norm,
                             Ipopt::Number regularization_size, Ipopt::Number alpha_du, Ipopt::Number alpha_pr,
                             Ipopt::Index ls_trials, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  ThrowTranscription& transcription_;
  Eigen::VectorXd z0_, z_;
  Ipopt::SolverReturn solver_return_ = Ipopt::INTERNAL_ERROR;
};

}  // namespace xstiff
