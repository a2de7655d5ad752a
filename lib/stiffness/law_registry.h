// Every stiffness law is one entry here: its name, its parameter struct (law_params.h) and
// its factory. Adding a law is one file defining its entry (its parameter struct with the
// fields it lists, and its factory) and one line in law_registry.cc; the scenario loader, the
// resolved-scenario writer and the model's <custom> fields all walk the struct's fields.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/errors.h"
#include "stiffness/stiffness_law.h"

namespace xstiff {

struct LawEntry {
  std::string name;
  std::string summary;   // one line for docs and --help
  LawParams defaults;    // the law's parameter struct at its defaults: what readers start from
  std::function<std::unique_ptr<StiffnessLaw>(const StiffnessSpec&, const LawContext&)> make;
  std::function<double(const StiffnessSpec&)> omega_nominal;  // rad/s the law sets (√λ, √k), 0 = none

  std::vector<std::string> keys() const { return ParamKeys(defaults); }  // law-specific keys of `stiffness:`
};

const std::vector<LawEntry>& StiffnessLaws();

// The entry of that name, or nullptr.
const LawEntry* FindLaw(const std::string& name);

// Names of all laws, "a | b | c", for error messages.
std::string LawNames();

// A spec's parameters as its law's struct P: P's defaults when the spec holds none. Parameters
// of another law are a programmer error.
template <class P>
const P& ParamsOf(const StiffnessSpec& spec) {
  static const P defaults{};
  if (spec.params.empty()) return defaults;
  const P* params = spec.params.As<P>();
  XSTIFF_CHECK(params != nullptr);
  return *params;
}

// The entry of a law whose parameters are a P. omega_nominal: the natural frequency its
// parameters set (rad/s), for metrics.omega_nominal; none = 0.
template <class P>
LawEntry MakeLawEntry(std::string name, std::string summary,
                      std::unique_ptr<StiffnessLaw> (*make)(const P&, const LawContext&),
                      double (*omega_nominal)(const P&) = nullptr) {
  LawEntry entry;
  entry.name = std::move(name);
  entry.summary = std::move(summary);
  entry.defaults = P{};
  entry.make = [make](const StiffnessSpec& spec, const LawContext& ctx) { return make(ParamsOf<P>(spec), ctx); };
  entry.omega_nominal = [omega_nominal](const StiffnessSpec& spec) {
    return omega_nominal ? omega_nominal(ParamsOf<P>(spec)) : 0.0;
  };
  return entry;
}

}  // namespace xstiff
