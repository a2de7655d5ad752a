// Automatic differentiation on a recorded expression tape, the way CasADi's SX works: a
// function with no branches on its values (the rigid-body terms of dynamics/tree_dynamics.h
// are such) is evaluated once with the scalar type `Traced`, which records every operation;
// constants are folded as they are recorded (x·0 = 0, x·1 = x, x + 0 = x, c₁ ∘ c₂ evaluated),
// and operations no output depends on are dropped. The tape is then swept as flat arrays:
//   Forward       values at a point
//   Jacobian      ∂y/∂x: one forward sweep carrying a tangent per input
//   Hessian       ∇²(wᵀy) along chosen inputs: forward over reverse (Griewank & Walther,
//                 "Evaluating Derivatives", 2008, ch. 5), one reverse sweep carrying the
//                 tangents of the adjoints
// Exact to round-off. The tape is read-only once recorded and may be shared between threads;
// each caller brings its own TapeWork (the sweeps' arrays, sized once).
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

namespace xstiff {

struct TapeOp {
  enum Kind : std::uint8_t { kConstant, kInput, kAdd, kSub, kMul, kDiv, kNeg, kSin, kCos };
  Kind kind = kConstant;
  int a = -1, b = -1;   // operands (op indices)
  double value = 0;     // kConstant's value; kInput's input index
};

class ExpressionTape;

// A scalar that records itself on the tape being recorded (RecordingScope). Only +, −, ·, /,
// sin and cos exist, so a function that uses anything else does not compile.
struct Traced {
  int id = 0;  // op index; 0 is the constant 0 every tape starts with
  Traced() = default;
  Traced(double c);  // NOLINT: a constant, as Eigen writes T(0), T(1), .cast<T>()
  static Traced FromId(int id) {
    Traced t;
    t.id = id;
    return t;
  }
};

Traced operator+(const Traced& a, const Traced& b);
Traced operator-(const Traced& a, const Traced& b);
Traced operator*(const Traced& a, const Traced& b);
Traced operator/(const Traced& a, const Traced& b);
Traced operator-(const Traced& a);
Traced sin(const Traced& a);
Traced cos(const Traced& a);
inline Traced& operator+=(Traced& a, const Traced& b) { return a = a + b; }
inline Traced& operator-=(Traced& a, const Traced& b) { return a = a - b; }
inline Traced& operator*=(Traced& a, const Traced& b) { return a = a * b; }
inline Traced& operator/=(Traced& a, const Traced& b) { return a = a / b; }

// the arrays one caller's sweeps write (reused from call to call: no allocation per point)
struct TapeWork {
  std::vector<double> value, aux, tangent, adjoint, adjoint_tangent;
  Eigen::MatrixXd columns;  // a caller's Hessian columns (taped_acceleration.cc)
};

class ExpressionTape {
 public:
  // Records into this tape while alive (one recording per thread at a time).
  class RecordingScope {
   public:
    explicit RecordingScope(ExpressionTape& tape);
    ~RecordingScope();
    RecordingScope(const RecordingScope&) = delete;
    RecordingScope& operator=(const RecordingScope&) = delete;
  };

  ExpressionTape();
  Traced Input(int index);               // while recording: input `index` of the function
  void SetOutputs(const std::vector<Traced>& outputs);  // ends the tape: drops dead ops
  int inputs() const { return num_inputs_; }
  int outputs() const { return static_cast<int>(outputs_.size()); }
  int size() const { return static_cast<int>(ops_.size()); }

  // y = f(x)
  void Forward(const double* x, double* y, TapeWork& work) const;
  // y = f(x) and J = ∂y/∂x (outputs x inputs)
  void Jacobian(const double* x, double* y, Eigen::MatrixXd& J, TapeWork& work) const;
  // H = ∂²(wᵀf)/∂x ∂x_d for the inputs d in `directions`: H(i, k) = ∂²(wᵀf)/∂x_i ∂x_{directions[k]}
  // (inputs x directions.size())
  void Hessian(const double* x, const double* w, const std::vector<int>& directions, Eigen::MatrixXd& H,
               TapeWork& work) const;

  // appends op, or returns the op already recorded with the same kind and operands (common
  // subexpressions: the tree's terms repeat products like R·axis many times)
  int Push(const TapeOp& op);
  const TapeOp& op(int id) const { return ops_[id]; }

 private:
  void Values(const double* x, TapeWork& work) const;  // value, and aux (cos for sin, sin for cos)

  std::vector<TapeOp> ops_;
  std::unordered_map<std::uint64_t, int> recorded_;  // (kind, a, b) of an operation -> its op
  std::vector<int> outputs_;
  int num_inputs_ = 0;
};

}  // namespace xstiff

namespace Eigen {
template <>
struct NumTraits<xstiff::Traced> : NumTraits<double> {
  typedef xstiff::Traced Real;
  typedef xstiff::Traced NonInteger;
  typedef xstiff::Traced Nested;
  typedef xstiff::Traced Literal;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 1, AddCost = 1, MulCost = 1 };
};
}  // namespace Eigen
