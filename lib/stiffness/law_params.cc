#include "stiffness/law_params.h"

namespace xstiff {
namespace {

class KeyLister : public ParamVisitor {
 public:
  void Number(const char* key, double&, const FieldInfo&) override { keys.push_back(key); }
  void Flag(const char* key, bool&, const FieldInfo&) override { keys.push_back(key); }
  void JointValues(const char* key, std::vector<double>&, const FieldInfo&) override { keys.push_back(key); }
  void Matrix(const char* key, std::vector<std::vector<double>>&, const FieldInfo&) override { keys.push_back(key); }
  void ChoiceIndex(const char* key, std::size_t&, const std::vector<std::string>&, const FieldInfo&) override {
    keys.push_back(key);
  }
  std::vector<std::string> keys;
};

class PerJointFinder : public ParamVisitor {
 public:
  void Number(const char*, double&, const FieldInfo&) override {}
  void Flag(const char*, bool&, const FieldInfo&) override {}
  void JointValues(const char*, std::vector<double>& values, const FieldInfo&) override {
    if (values.size() > 1) found = true;
  }
  void Matrix(const char*, std::vector<std::vector<double>>& rows, const FieldInfo&) override {
    if (!rows.empty()) found = true;
  }
  void ChoiceIndex(const char*, std::size_t&, const std::vector<std::string>&, const FieldInfo&) override {}
  bool found = false;
};

}  // namespace

std::vector<std::string> ParamKeys(LawParams params) {
  KeyLister lister;
  params.VisitFields(lister);
  return lister.keys;
}

bool HasPerJointValues(LawParams params) {
  PerJointFinder finder;
  params.VisitFields(finder);
  return finder.found;
}

}  // namespace xstiff
