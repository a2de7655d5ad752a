// Recording with constant folding, and the three sweeps (see expression_tape.h).
#include "ocp/expression_tape.h"

#include <algorithm>
#include <cmath>

#include "common/errors.h"

namespace xstiff {
namespace {

thread_local ExpressionTape* recording = nullptr;

ExpressionTape& Recording() {
  XSTIFF_CHECK(recording != nullptr);  // a Traced value outside a RecordingScope
  return *recording;
}

bool IsConstant(int id) { return Recording().op(id).kind == TapeOp::kConstant; }
double ConstantValue(int id) { return Recording().op(id).value; }
bool Is(int id, double c) { return IsConstant(id) && ConstantValue(id) == c; }

Traced Constant(double c) {
  if (c == 0) return Traced::FromId(0);
  TapeOp op;
  op.kind = TapeOp::kConstant;
  op.value = c;
  return Traced::FromId(Recording().Push(op));
}

Traced Binary(TapeOp::Kind kind, const Traced& a, const Traced& b) {
  TapeOp op;
  op.kind = kind;
  op.a = a.id;
  op.b = b.id;
  return Traced::FromId(Recording().Push(op));
}

Traced Unary(TapeOp::Kind kind, const Traced& a) {
  TapeOp op;
  op.kind = kind;
  op.a = a.id;
  return Traced::FromId(Recording().Push(op));
}

}  // namespace

Traced::Traced(double c) : id(Constant(c).id) {}

Traced operator+(const Traced& a, const Traced& b) {
  if (IsConstant(a.id) && IsConstant(b.id)) return Constant(ConstantValue(a.id) + ConstantValue(b.id));
  if (Is(a.id, 0)) return b;
  if (Is(b.id, 0)) return a;
  return Binary(TapeOp::kAdd, a, b);
}

Traced operator-(const Traced& a, const Traced& b) {
  if (IsConstant(a.id) && IsConstant(b.id)) return Constant(ConstantValue(a.id) - ConstantValue(b.id));
  if (Is(b.id, 0)) return a;
  if (Is(a.id, 0)) return -b;
  if (a.id == b.id) return Traced();
  return Binary(TapeOp::kSub, a, b);
}

Traced operator*(const Traced& a, const Traced& b) {
  if (IsConstant(a.id) && IsConstant(b.id)) return Constant(ConstantValue(a.id) * ConstantValue(b.id));
  if (Is(a.id, 0) || Is(b.id, 0)) return Traced();
  if (Is(a.id, 1)) return b;
  if (Is(b.id, 1)) return a;
  if (Is(a.id, -1)) return -b;
  if (Is(b.id, -1)) return -a;
  return Binary(TapeOp::kMul, a, b);
}

Traced operator/(const Traced& a, const Traced& b) {
  if (IsConstant(b.id)) return a * Constant(1 / ConstantValue(b.id));
  if (Is(a.id, 0)) return Traced();
  return Binary(TapeOp::kDiv, a, b);
}

Traced operator-(const Traced& a) {
  if (IsConstant(a.id)) return Constant(-ConstantValue(a.id));
  const TapeOp& op = Recording().op(a.id);
  if (op.kind == TapeOp::kNeg) return Traced::FromId(op.a);
  return Unary(TapeOp::kNeg, a);
}

Traced sin(const Traced& a) {
  if (IsConstant(a.id)) return Constant(std::sin(ConstantValue(a.id)));
  return Unary(TapeOp::kSin, a);
}

Traced cos(const Traced& a) {
  if (IsConstant(a.id)) return Constant(std::cos(ConstantValue(a.id)));
  return Unary(TapeOp::kCos, a);
}

ExpressionTape::RecordingScope::RecordingScope(ExpressionTape& tape) {
  XSTIFF_CHECK(recording == nullptr);
  recording = &tape;
}

ExpressionTape::RecordingScope::~RecordingScope() { recording = nullptr; }

ExpressionTape::ExpressionTape() { ops_.push_back(TapeOp{});  /* op 0: the constant 0 */ }

int ExpressionTape::Push(const TapeOp& op) {
  if (op.kind != TapeOp::kConstant && op.kind != TapeOp::kInput) {
    int a = op.a, b = op.b;
    if ((op.kind == TapeOp::kAdd || op.kind == TapeOp::kMul) && b < a) std::swap(a, b);  // commutative
    const std::uint64_t key = (static_cast<std::uint64_t>(op.kind) << 58) ^
                              (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 29) ^
                              static_cast<std::uint64_t>(static_cast<std::uint32_t>(b + 1));
    const auto found = recorded_.find(key);
    if (found != recorded_.end()) return found->second;
    TapeOp normal = op;
    normal.a = a;
    normal.b = b;
    ops_.push_back(normal);
    recorded_[key] = static_cast<int>(ops_.size()) - 1;
    return static_cast<int>(ops_.size()) - 1;
  }
  ops_.push_back(op);
  return static_cast<int>(ops_.size()) - 1;
}

Traced ExpressionTape::Input(int index) {
  XSTIFF_CHECK(recording == this && index >= 0);
  num_inputs_ = std::max(num_inputs_, index + 1);
  TapeOp op;
  op.kind = TapeOp::kInput;
  op.value = index;
  return Traced::FromId(Push(op));
}

void ExpressionTape::SetOutputs(const std::vector<Traced>& outputs) {
  // keep op 0 and what an output needs; ops only refer to earlier ops, so one backward pass
  std::vector<char> live(ops_.size(), 0);
  live[0] = 1;
  for (const Traced& y : outputs) live[y.id] = 1;
  for (int i = static_cast<int>(ops_.size()) - 1; i > 0; --i) {
    if (!live[i]) continue;
    if (ops_[i].a >= 0) live[ops_[i].a] = 1;
    if (ops_[i].b >= 0) live[ops_[i].b] = 1;
  }
  std::vector<int> renumber(ops_.size(), -1);
  std::vector<TapeOp> kept;
  for (size_t i = 0; i < ops_.size(); ++i) {
    if (!live[i]) continue;
    TapeOp op = ops_[i];
    if (op.a >= 0) op.a = renumber[op.a];
    if (op.b >= 0) op.b = renumber[op.b];
    renumber[i] = static_cast<int>(kept.size());
    kept.push_back(op);
  }
  ops_ = std::move(kept);
  recorded_.clear();
  outputs_.clear();
  for (const Traced& y : outputs) outputs_.push_back(renumber[y.id]);
}

void ExpressionTape::Values(const double* x, TapeWork& work) const {
  const int size = static_cast<int>(ops_.size());
  work.value.resize(size);
  work.aux.resize(size);
  std::vector<double>& value = work.value;
  std::vector<double>& aux = work.aux;
  for (int i = 0; i < size; ++i) {
    const TapeOp& op = ops_[i];
    double& v = value[i];
    switch (op.kind) {
      case TapeOp::kConstant: v = op.value; break;
      case TapeOp::kInput: v = x[static_cast<int>(op.value)]; break;
      case TapeOp::kAdd: v = value[op.a] + value[op.b]; break;
      case TapeOp::kSub: v = value[op.a] - value[op.b]; break;
      case TapeOp::kMul: v = value[op.a] * value[op.b]; break;
      case TapeOp::kDiv: v = value[op.a] / value[op.b]; break;
      case TapeOp::kNeg: v = -value[op.a]; break;
      case TapeOp::kSin: v = std::sin(value[op.a]); aux[i] = std::cos(value[op.a]); break;
      case TapeOp::kCos: v = std::cos(value[op.a]); aux[i] = std::sin(value[op.a]); break;
    }
  }
}

void ExpressionTape::Forward(const double* x, double* y, TapeWork& work) const {
  Values(x, work);
  for (size_t k = 0; k < outputs_.size(); ++k) y[k] = work.value[outputs_[k]];
}

namespace {

// t_i from the operands' tangents, D directions, for every op kind but inputs and constants
inline void TangentRule(const TapeOp& op, const std::vector<double>& value, const std::vector<double>& aux, int i,
                        int D, double* t) {
  double* ti = t + static_cast<size_t>(i) * D;
  const double* ta = op.a >= 0 ? t + static_cast<size_t>(op.a) * D : nullptr;
  const double* tb = op.b >= 0 ? t + static_cast<size_t>(op.b) * D : nullptr;
  switch (op.kind) {
    case TapeOp::kAdd: for (int k = 0; k < D; ++k) ti[k] = ta[k] + tb[k]; break;
    case TapeOp::kSub: for (int k = 0; k < D; ++k) ti[k] = ta[k] - tb[k]; break;
    case TapeOp::kMul: {
      const double va = value[op.a], vb = value[op.b];
      for (int k = 0; k < D; ++k) ti[k] = ta[k] * vb + va * tb[k];
      break;
    }
    case TapeOp::kDiv: {
      const double vb = value[op.b], f = value[i];
      for (int k = 0; k < D; ++k) ti[k] = (ta[k] - f * tb[k]) / vb;
      break;
    }
    case TapeOp::kNeg: for (int k = 0; k < D; ++k) ti[k] = -ta[k]; break;
    case TapeOp::kSin: for (int k = 0; k < D; ++k) ti[k] = aux[i] * ta[k]; break;
    case TapeOp::kCos: for (int k = 0; k < D; ++k) ti[k] = -aux[i] * ta[k]; break;
    default: for (int k = 0; k < D; ++k) ti[k] = 0; break;
  }
}

}  // namespace

void ExpressionTape::Jacobian(const double* x, double* y, Eigen::MatrixXd& J, TapeWork& work) const {
  Values(x, work);
  const std::vector<double>& value = work.value;
  const std::vector<double>& aux = work.aux;
  const int size = static_cast<int>(ops_.size()), D = num_inputs_;
  work.tangent.resize(static_cast<size_t>(size) * D);
  double* t = work.tangent.data();
  for (int i = 0; i < size; ++i) {
    const TapeOp& op = ops_[i];
    if (op.kind == TapeOp::kInput) {
      double* ti = t + static_cast<size_t>(i) * D;
      for (int k = 0; k < D; ++k) ti[k] = 0;
      ti[static_cast<int>(op.value)] = 1;
    } else {
      TangentRule(op, value, aux, i, D, t);
    }
  }
  J.resize(outputs(), D);
  for (int r = 0; r < outputs(); ++r) {
    y[r] = value[outputs_[r]];
    for (int k = 0; k < D; ++k) J(r, k) = t[static_cast<size_t>(outputs_[r]) * D + k];
  }
}

void ExpressionTape::Hessian(const double* x, const double* w, const std::vector<int>& directions,
                             Eigen::MatrixXd& H, TapeWork& work) const {
  Values(x, work);
  const std::vector<double>& value = work.value;
  const std::vector<double>& aux = work.aux;
  std::vector<double>& adjoint = work.adjoint;
  const int size = static_cast<int>(ops_.size()), D = static_cast<int>(directions.size());
  work.tangent.resize(static_cast<size_t>(size) * D);
  work.adjoint_tangent.assign(static_cast<size_t>(size) * D, 0.0);
  adjoint.assign(size, 0.0);
  double* t = work.tangent.data();
  for (int i = 0; i < size; ++i) {  // forward: tangents along the directions
    const TapeOp& op = ops_[i];
    if (op.kind == TapeOp::kInput) {
      double* ti = t + static_cast<size_t>(i) * D;
      for (int k = 0; k < D; ++k) ti[k] = directions[k] == static_cast<int>(op.value) ? 1 : 0;
    } else {
      TangentRule(op, value, aux, i, D, t);
    }
  }
  for (int r = 0; r < outputs(); ++r) adjoint[outputs_[r]] += w[r];
  double* at = work.adjoint_tangent.data();
  H.setZero(num_inputs_, D);
  for (int i = size - 1; i >= 0; --i) {  // reverse: adjoints and their tangents
    const TapeOp& op = ops_[i];
    const double A = adjoint[i];
    const double* Ai = at + static_cast<size_t>(i) * D;
    if (op.kind == TapeOp::kInput) {
      for (int k = 0; k < D; ++k) H(static_cast<int>(op.value), k) += Ai[k];
      continue;
    }
    if (op.kind == TapeOp::kConstant) continue;
    double* Aa = at + static_cast<size_t>(op.a) * D;
    const double* ta = t + static_cast<size_t>(op.a) * D;
    switch (op.kind) {
      case TapeOp::kAdd:
      case TapeOp::kSub: {
        const double sign = op.kind == TapeOp::kAdd ? 1 : -1;
        double* Ab = at + static_cast<size_t>(op.b) * D;
        adjoint[op.a] += A;
        adjoint[op.b] += sign * A;
        for (int k = 0; k < D; ++k) {
          Aa[k] += Ai[k];
          Ab[k] += sign * Ai[k];
        }
        break;
      }
      case TapeOp::kMul: {
        double* Ab = at + static_cast<size_t>(op.b) * D;
        const double* tb = t + static_cast<size_t>(op.b) * D;
        const double va = value[op.a], vb = value[op.b];
        adjoint[op.a] += A * vb;
        adjoint[op.b] += A * va;
        for (int k = 0; k < D; ++k) {
          Aa[k] += Ai[k] * vb + A * tb[k];
          Ab[k] += Ai[k] * va + A * ta[k];
        }
        break;
      }
      case TapeOp::kDiv: {  // f = a / b: ∂a = 1/b, ∂b = −f/b
        double* Ab = at + static_cast<size_t>(op.b) * D;
        const double* tb = t + static_cast<size_t>(op.b) * D;
        const double* tf = t + static_cast<size_t>(i) * D;
        const double vb = value[op.b], f = value[i];
        adjoint[op.a] += A / vb;
        adjoint[op.b] -= A * f / vb;
        for (int k = 0; k < D; ++k) {
          Aa[k] += Ai[k] / vb - A * tb[k] / (vb * vb);
          Ab[k] -= Ai[k] * f / vb + A * (tf[k] * vb - f * tb[k]) / (vb * vb);
        }
        break;
      }
      case TapeOp::kNeg:
        adjoint[op.a] -= A;
        for (int k = 0; k < D; ++k) Aa[k] -= Ai[k];
        break;
      case TapeOp::kSin: {  // ∂ = cos a, ∂² = −sin a
        const double c = aux[i], s = value[i];
        adjoint[op.a] += A * c;
        for (int k = 0; k < D; ++k) Aa[k] += Ai[k] * c - A * s * ta[k];
        break;
      }
      case TapeOp::kCos: {  // ∂ = −sin a, ∂² = −cos a
        const double s = aux[i], c = value[i];
        adjoint[op.a] -= A * s;
        for (int k = 0; k < D; ++k) Aa[k] += -Ai[k] * s - A * c * ta[k];
        break;
      }
      default: break;
    }
  }
}

}  // namespace xstiff
