// What the paper figures, their captions and the report's other plots call things: words,
// not ids (issue 28). A variant is named by what its stiffness law does ("coupled,
// K = 50·M(q0)", from the law and its λ as the scenario resolved them, never from the
// variant's name), a joint by its model name in words ("joint 1", "shoulder adduction").
// One colour per kind of law across the report: coupled blue, uncoupled vermillion.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace xstiff {

// Whether the law couples the joints (off-diagonal K): scaled_inertia, a full matrix.
bool CoupledLaw(const StiffnessSpec& k);

// The law as a formula: "K(q) = 10·M(q)", "K = 50·M(q0)", "K = 50·M(q0) − G(q0)",
// "K = diag(50, 50)", "K = 10·I", "K = diag(10·M(q0))"; `joints`: how many the law acts on.
std::string StiffnessWords(const StiffnessSpec& k, size_t joints);

// "coupled, K = 50·M(q0)" / "uncoupled, K = diag(50, 50)". `joints`: how many joints the law
// acts on when the scenario does not list them (the model's, e.g. from the recording).
std::string VariantWords(const Scenario& s, size_t joints = 0);

// "coupled" / "uncoupled": the short form for a panel too narrow for the formula.
std::string VariantShortWords(const Scenario& s);

// How many variants VariantStyles gives a colour of their own (coupled, uncoupled, six others).
constexpr size_t kVariantColours = 8;

// The colour (plot/paper_figure.h style) of each of `variants` in order: the first coupled
// law gets kCoupledStyle, the first uncoupled kUncoupledStyle, any further one its own.
std::vector<int> VariantStyles(const std::vector<const Scenario*>& variants);

// "joint1" → "joint 1", "j4" → "joint 4", "shoulder_adduction" → "shoulder adduction".
std::string JointWords(const std::string& joint);

}  // namespace xstiff
