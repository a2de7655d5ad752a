#include "figures/paper_words.h"

#include "plot/paper_figure.h"

#include <cctype>
#include <cstdio>

#include "stiffness/diagonal_law.h"
#include "stiffness/scaled_inertia_law.h"
#include "stiffness/uncoupled_twin_law.h"

namespace xstiff {
namespace {

std::string Number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%g", v);
  return buffer;
}

}  // namespace

bool CoupledLaw(const StiffnessSpec& k) { return k.law == "scaled_inertia" || k.law == "matrix"; }

std::string StiffnessWords(const StiffnessSpec& k, size_t joints) {
  if (const auto* p = k.params.As<ScaledInertiaParams>()) {
    const std::string l = Number(p->lambda);
    if (p->mode == StiffnessMode::kConfiguration) return "K(q) = " + l + "·M(q)";
    return "K = " + l + "·M(q0)" + (p->gravity_aware ? " − G(q0)" : "");
  }
  if (const auto* p = k.params.As<DiagonalParams>()) {
    std::vector<double> values = p->k;
    if (values.size() == 1 && joints > 1) values.assign(joints, values.front());
    bool equal = !values.empty();
    for (double v : values) equal = equal && v == values.front();
    // a long diagonal of one value reads better as a multiple of I
    if (equal && values.size() > 3) return "K = " + Number(values.front()) + "·I";
    std::string out = "K = diag(";
    for (size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + Number(values[i]);
    return out + ")";
  }
  if (const auto* p = k.params.As<UncoupledTwinParams>()) {
    const std::string l = Number(p->lambda);
    if (p->match == TwinMatch::kDiagonal) return "K = diag(" + l + "·M(q0))";
    const char* by = p->match == TwinMatch::kEnergy ? "energy" : p->match == TwinMatch::kFrobenius ? "norm" : "lowest frequency";
    return "K = k·I, matched to " + l + "·M(q0) by " + by;
  }
  if (k.law == "matrix") return "K = a given matrix";
  if (k.law == "none") return "no springs";
  return "law " + k.law;
}

std::string VariantShortWords(const Scenario& s) {
  if (s.stiffness.law == "none") return "no springs";
  return CoupledLaw(s.stiffness) ? "coupled" : "uncoupled";
}

std::string VariantWords(const Scenario& s, size_t joints) {
  // a variable stiffness (issue 30): the family and its rate, not the K it starts from
  if (s.optimal_control() && s.optimal_control()->vsa) {
    const OcpVsaSpec& v = *s.optimal_control()->vsa;
    char rate[32];
    std::snprintf(rate, sizeof(rate), "%.4g", v.w_max);
    // d/dt in letters: the combining dot of k̇ is lost at 8 pt in the PNG legends (looked at)
    if (v.kind == VsaKind::kCoupled) return "coupled VSA, λ(t)·M(q0), |dλ/dt| ≤ " + std::string(rate);
    return std::string("uncoupled VSA, ") + (v.kind == VsaKind::kUncoupledCommon ? "k(t)·I" : "diag(k_i(t))") +
           ", |dk/dt| ≤ " + rate;
  }
  const size_t n = !s.stiffness.joints.empty() ? s.stiffness.joints.size() : !s.joints.empty() ? s.joints.size() : joints;
  return VariantShortWords(s) + ", " + StiffnessWords(s.stiffness, n);
}

std::vector<int> VariantStyles(const std::vector<const Scenario*>& variants) {
  std::vector<int> styles;
  bool coupled_taken = false, uncoupled_taken = false;
  // further sides: green, purple, sky blue, orange, black, grey (plot/paper_plot.cc kColours)
  const int others[] = {4, 5, 7, 3, 2, 6};
  size_t next = 0;
  for (const Scenario* s : variants) {
    const bool coupled = s && CoupledLaw(s->stiffness);
    if (coupled && !coupled_taken) {
      styles.push_back(kCoupledStyle), coupled_taken = true;
    } else if (!coupled && !uncoupled_taken) {
      styles.push_back(kUncoupledStyle), uncoupled_taken = true;
    } else {
      styles.push_back(others[next % (kVariantColours - 2)]);
      ++next;
    }
  }
  return styles;
}

std::string JointWords(const std::string& joint) {
  // "joint1", "j1": the model numbers its joints, say so as a person would
  for (const std::string prefix : {"joint", "j"}) {
    if (joint.size() > prefix.size() && joint.compare(0, prefix.size(), prefix) == 0) {
      bool digits = true;
      for (size_t i = prefix.size(); i < joint.size(); ++i) digits = digits && std::isdigit(static_cast<unsigned char>(joint[i]));
      if (digits) return "joint " + joint.substr(prefix.size());
    }
  }
  std::string out = joint;
  for (char& c : out) c = c == '_' ? ' ' : c;
  return out;
}

}  // namespace xstiff
