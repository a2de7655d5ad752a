#include "scenario/run_kind_sections.h"

#include "scenario/optimal_control_section.h"
#include "scenario/virtual_coupling_section.h"

namespace xstiff {
namespace {

void OptimalControl(const KindSectionInput& in, Scenario& s) {
  ParseOptimalControl(in.r, in.doc["optimal_control"], in.label, in.m, in.names, s);
}

void VirtualCoupling(const KindSectionInput& in, Scenario& s) {
  ParseVirtualCoupling(in.r, in.doc, in.label, in.m, in.names, in.dir, s);  // robot:, virtual:, interactions:
}

}  // namespace

const std::vector<RunKindSection>& RunKindSections() {
  static const std::vector<RunKindSection> sections = {
      {"optimal_control", "a throw", "an optimal-control run", {}, OptimalControl},
      {"virtual", "the coupled robot", "a virtual-coupling run", {"robot", "interactions"}, VirtualCoupling},
  };
  static_assert(std::variant_size_v<RunKindSpec> == 3, "one section per RunKindSpec alternative but the default");
  return sections;
}

void ParseRunKindSection(const KindSectionInput& in, Scenario& s) {
  const RunKindSection* found = nullptr;
  for (const RunKindSection& section : RunKindSections()) {
    if (in.doc[section.key]) {
      if (found) {
        in.r.Fail(in.r.KeyOf(in.doc, section.key), section.key + in.label,
                  std::string("a scenario runs one kind of run: ") + found->key + " (" + found->what + ") or " +
                      section.key + " (" + section.what + "), not both; put them in separate scenario files");
      }
      found = &section;
      continue;
    }
    for (const char* key : section.companions) {
      if (in.doc[key]) {
        in.r.Fail(in.doc[key], key + in.label,
                  std::string("only for ") + section.run + ": add a `" + section.key + ":` section");
      }
    }
  }
  if (found) found->parse(in, s);
}

}  // namespace xstiff
