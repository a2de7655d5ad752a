#include "stiffness/law_registry.h"

namespace xstiff {

// Each law's entry, defined in its own file.
LawEntry NoStiffnessEntry();
LawEntry DiagonalEntry();
LawEntry ScaledInertiaEntry();
LawEntry MatrixEntry();
LawEntry UncoupledTwinEntry();

const std::vector<LawEntry>& StiffnessLaws() {
  static const std::vector<LawEntry> laws = {
      NoStiffnessEntry(),
      DiagonalEntry(),
      ScaledInertiaEntry(),
      MatrixEntry(),
      UncoupledTwinEntry(),
  };
  return laws;
}

const LawEntry* FindLaw(const std::string& name) {
  for (const LawEntry& entry : StiffnessLaws()) {
    if (entry.name == name) return &entry;
  }
  return nullptr;
}

std::string LawNames() {
  std::string names;
  for (const LawEntry& entry : StiffnessLaws()) {
    if (!names.empty()) names += " | ";
    names += entry.name;
  }
  return names;
}

}  // namespace xstiff
