// Every stiffness law is one entry here: its name, the scenario keys it accepts, and its
// factory. Adding a law is one file defining its entry and one line in law_registry.cc.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "stiffness/stiffness_law.h"

namespace xstiff {

struct LawEntry {
  std::string name;
  std::string summary;                 // one line for docs and --help
  std::vector<std::string> keys;       // law-specific keys of the `stiffness:` mapping
  std::function<std::unique_ptr<StiffnessLaw>(const StiffnessSpec&, const LawContext&)> make;
};

const std::vector<LawEntry>& StiffnessLaws();

// The entry of that name, or nullptr.
const LawEntry* FindLaw(const std::string& name);

// Names of all laws, "a | b | c", for error messages.
std::string LawNames();

// Each law's entry, defined in its own file.
LawEntry NoStiffnessEntry();
LawEntry DiagonalEntry();
LawEntry ScaledInertiaEntry();
LawEntry MatrixEntry();

}  // namespace xstiff
