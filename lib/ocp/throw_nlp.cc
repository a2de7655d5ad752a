// Forwarding of Ipopt's TNLP calls to ThrowTranscription, with the sizes checked.
#include "ocp/throw_nlp.h"

#include <algorithm>
#include <type_traits>
#include <vector>

#include "common/cancellation.h"
#include "common/errors.h"
#include "ocp/bound_scaling.h"
#include "ocp/control_shape.h"
#include "ocp/motor_rate_shape.h"
#include "ocp/stiffness_shape.h"

namespace xstiff {

using Ipopt::Index;
using Ipopt::Number;

bool ThrowNlp::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                            IndexStyleEnum& index_style) {
  const HermiteSimpsonLayout& layout = transcription_.layout();
  n = layout.NumVariables();
  // defects, then the control's shape, then (torque-controlled motors) the motor speed's shape
  // (variable stiffness) s's shape
  m = layout.NumConstraints() + ControlShapeRows(layout) + MotorRateShapeRows(layout) + StiffnessShapeRows(layout);
  nnz_jac_g = layout.JacobianNonzeros() + ControlShapeNonzeros(layout) + MotorRateShapeNonzeros(layout) +
              StiffnessShapeNonzeros(layout);
  nnz_h_lag = layout.HessianNonzeros();
  index_style = C_STYLE;
  return true;
}

bool ThrowNlp::get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                               Number* g_u) {
  XSTIFF_CHECK(n == transcription_.layout().NumVariables());
  transcription_.Bounds(x_l, x_u);
  const HermiteSimpsonLayout& layout = transcription_.layout();
  const Index defects = layout.NumConstraints();
  const Index shaped = defects + ControlShapeRows(layout);
  const Index stiffness = shaped + MotorRateShapeRows(layout);  // the s rows' start
  XSTIFF_CHECK(m == stiffness + StiffnessShapeRows(layout));
  for (Index i = 0; i < defects; ++i) g_l[i] = g_u[i] = 0;  // defects are equalities
  for (Index i = stiffness; i < m; ++i) {  // s_min ≤ s(t) ≤ s_max between the points, row k·2ns + side·ns + j
    const int j = static_cast<int>((i - stiffness) % layout.ns);
    g_l[i] = transcription_.vsa()->s_min[j];
    g_u[i] = transcription_.vsa()->s_max[j];
  }
  for (Index i = shaped; i < stiffness; ++i) {  // |θ̇(t)| ≤ θ̇_max between the points
    g_l[i] = -transcription_.theta_dot_max();
    g_u[i] = transcription_.theta_dot_max();
  }
  for (Index i = defects; i < shaped; ++i) {  // |u(t)| ≤ θ̇_max (τ: tau_max_i) between the points, row k·n + i
    const double bound = transcription_.ControlBound(static_cast<int>((i - defects) % layout.nu()));
    g_l[i] = -bound;
    g_u[i] = bound;
  }
  return true;
}

bool ThrowNlp::get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*,
                                  Number*, Index, bool init_lambda, Number*) {
  XSTIFF_CHECK(init_x && !init_z && !init_lambda);
  XSTIFF_CHECK(n == z0_.size());
  Eigen::Map<Eigen::VectorXd>(x, n) = z0_;
  return true;
}

bool ThrowNlp::eval_f(Index, const Number* x, bool, Number& obj_value) {
  obj_value = transcription_.Objective(x);
  return true;
}

bool ThrowNlp::eval_grad_f(Index, const Number* x, bool, Number* grad_f) {
  transcription_.ObjectiveGradient(x, grad_f);
  return true;
}

bool ThrowNlp::eval_g(Index, const Number* x, bool, Index, Number* g) {
  const HermiteSimpsonLayout& layout = transcription_.layout();
  transcription_.Constraints(x, g);
  ControlShapeValues(layout, x, g + layout.NumConstraints());
  if (const MotorRow* row = transcription_.motor_row()) {
    MotorRateShapeValues(layout, transcription_.h(), *row, x, g + layout.NumConstraints() + ControlShapeRows(layout));
  }
  StiffnessShapeValues(layout, transcription_.h(), x,
                       g + layout.NumConstraints() + ControlShapeRows(layout) + MotorRateShapeRows(layout));
  return true;
}

bool ThrowNlp::get_scaling_parameters(Number& obj_scaling, bool& use_x_scaling, Index n, Number* x_scaling,
                                      bool& use_g_scaling, Index m, Number* g_scaling) {
  const VsaOcp* vsa = transcription_.vsa();
  if (!vsa) return false;  // nothing to scale: Ipopt then scales nothing
  Index n_info = 0, m_info = 0, nonzeros = 0, hessian_nonzeros = 0;
  IndexStyleEnum style;
  get_nlp_info(n_info, m_info, nonzeros, hessian_nonzeros, style);
  XSTIFF_CHECK(n_info == n && m_info == m);
  std::vector<Index> rows(nonzeros), cols(nonzeros);
  std::vector<double> values(nonzeros);
  eval_jac_g(n, z0_.data(), true, m, nonzeros, rows.data(), cols.data(), nullptr);
  eval_jac_g(n, z0_.data(), true, m, nonzeros, nullptr, nullptr, values.data());
  static_assert(std::is_same_v<Index, int>, "BoundScaling takes Ipopt's triplets as they are");
  const NlpScaling scaling = BoundScaling(transcription_.layout(), *vsa, m, rows, cols, values);
  obj_scaling = 1;
  use_x_scaling = true;
  use_g_scaling = true;
  std::copy(scaling.x.begin(), scaling.x.end(), x_scaling);
  std::copy(scaling.g.begin(), scaling.g.end(), g_scaling);
  return true;
}

bool ThrowNlp::eval_jac_g(Index, const Number* x, bool, Index, Index nele_jac, Index* iRow,
                          Index* jCol, Number* values) {
  const HermiteSimpsonLayout& layout = transcription_.layout();
  const Index defect_nonzeros = layout.JacobianNonzeros();
  const Index shape_nonzeros = defect_nonzeros + ControlShapeNonzeros(layout);  // where the motor speed's start
  const int rate_row = layout.NumConstraints() + ControlShapeRows(layout);
  const Index stiffness_nonzeros = shape_nonzeros + MotorRateShapeNonzeros(layout);  // where s's shape starts
  const int stiffness_row = rate_row + MotorRateShapeRows(layout);
  XSTIFF_CHECK(nele_jac == stiffness_nonzeros + StiffnessShapeNonzeros(layout));
  const MotorRow* row = transcription_.motor_row();
  if (values == nullptr) {
    transcription_.JacobianStructure(iRow, jCol);
    ControlShapeJacobian(layout, layout.NumConstraints(), iRow + defect_nonzeros, jCol + defect_nonzeros, nullptr);
    if (row) MotorRateShapeJacobian(layout, transcription_.h(), *row, rate_row, iRow + shape_nonzeros, jCol + shape_nonzeros, nullptr);
    StiffnessShapeJacobian(layout, transcription_.h(), stiffness_row, iRow + stiffness_nonzeros,
                           jCol + stiffness_nonzeros, nullptr);
  } else {
    transcription_.JacobianValues(x, values);
    ControlShapeJacobian(layout, layout.NumConstraints(), nullptr, nullptr, values + defect_nonzeros);
    if (row) MotorRateShapeJacobian(layout, transcription_.h(), *row, rate_row, nullptr, nullptr, values + shape_nonzeros);
    StiffnessShapeJacobian(layout, transcription_.h(), stiffness_row, nullptr, nullptr, values + stiffness_nonzeros);
  }
  return true;
}

bool ThrowNlp::eval_h(Index, const Number* x, bool, Number obj_factor, Index,
                      const Number* lambda, bool, Index nele_hess, Index* iRow, Index* jCol,
                      Number* values) {
  XSTIFF_CHECK(nele_hess == transcription_.layout().HessianNonzeros());
  if (values == nullptr) {
    transcription_.HessianStructure(iRow, jCol);
  } else {
    transcription_.HessianValues(x, obj_factor, lambda, values);
  }
  return true;
}

void ThrowNlp::finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x,
                                 const Number*, const Number*, Index, const Number*,
                                 const Number*, Number, const Ipopt::IpoptData*,
                                 Ipopt::IpoptCalculatedQuantities*) {
  solver_return_ = status;
  z_ = Eigen::Map<const Eigen::VectorXd>(x, n);
}

bool ThrowNlp::intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number, Number,
                                     Number, Number, Index, const Ipopt::IpoptData*,
                                     Ipopt::IpoptCalculatedQuantities*) {
  return !Interrupted();
}

}  // namespace xstiff
