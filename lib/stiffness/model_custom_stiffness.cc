#include "stiffness/model_custom_stiffness.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "common/errors.h"
#include "common/join.h"
#include "stiffness/law_registry.h"

namespace xstiff {
namespace {

// A flag field: exactly one value, 0 or 1 (0.5 or 2 is a typo, not "true").
bool FlagValue(const std::vector<double>& values, const std::string& name) {
  if (values.size() != 1 || (values[0] != 0 && values[0] != 1)) {
    std::ostringstream got;
    for (size_t i = 0; i < values.size(); ++i) got << (i ? " " : "") << values[i];
    throw InputError("<custom> numeric " + name + ": expected a flag, 0 or 1, got '" + got.str() + "'");
  }
  return values[0] == 1;
}

// xstiff_joints: names separated by white space, at least one, none twice.
std::vector<std::string> JointList(const std::string& text) {
  std::vector<std::string> joints;
  std::istringstream names(text);
  for (std::string name; names >> name;) {
    if (std::find(joints.begin(), joints.end(), name) != joints.end()) {
      throw InputError("<custom> text xstiff_joints: joint '" + name +
                       "' is named twice; expected distinct joint names separated by spaces");
    }
    joints.push_back(name);
  }
  if (joints.empty()) {
    throw InputError("<custom> text xstiff_joints: no joint named (the text is empty or blank); expected joint names "
                     "separated by spaces, or leave the field out for every joint");
  }
  return joints;
}

std::optional<std::string> Text(const mjModel* m, const std::string& name) {
  const int id = mj_name2id(m, mjOBJ_TEXT, name.c_str());
  if (id < 0) return std::nullopt;
  return std::string(m->text_data + m->text_adr[id]);
}

std::optional<std::vector<double>> Numeric(const mjModel* m, const std::string& name) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name.c_str());
  if (id < 0) return std::nullopt;
  const mjtNum* data = m->numeric_data + m->numeric_adr[id];
  return std::vector<double>(data, data + m->numeric_size[id]);
}

// Reads each parameter of the law from xstiff_<key>; a missing one keeps its default unless
// it is required.
class CustomFieldReader : public ParamVisitor {
 public:
  CustomFieldReader(const mjModel* m, std::string law) : m_(m), law_(std::move(law)) {}

  void Number(const char* key, double& value, const FieldInfo& info) override {
    if (const auto values = Found(Numeric(m_, Name(key)), "numeric", key, info)) value = Scalar(*values, key);
  }
  void Flag(const char* key, bool& value, const FieldInfo& info) override {
    if (const auto values = Found(Numeric(m_, Name(key)), "numeric", key, info)) value = FlagValue(*values, Name(key));
  }
  void JointValues(const char* key, std::vector<double>& values, const FieldInfo& info) override {
    if (const auto found = Found(Numeric(m_, Name(key)), "numeric", key, info)) values = *found;
  }
  void Matrix(const char* key, std::vector<std::vector<double>>& rows, const FieldInfo& info) override {
    const auto values = Found(Numeric(m_, Name(key)), "numeric", key, info);
    if (!values) return;
    const size_t n = static_cast<size_t>(std::lround(std::sqrt(static_cast<double>(values->size()))));
    if (n * n != values->size()) {
      throw InputError("<custom> numeric " + Name(key) + ": expected n² values (an n x n matrix, row by row), got " +
                       std::to_string(values->size()));
    }
    rows.assign(n, std::vector<double>(n));
    for (size_t r = 0; r < n; ++r) {
      for (size_t c = 0; c < n; ++c) rows[r][c] = (*values)[r * n + c];
    }
  }
  void ChoiceIndex(const char* key, std::size_t& index, const std::vector<std::string>& names,
                   const FieldInfo& info) override {
    const auto text = Found(Text(m_, Name(key)), "text", key, info);
    if (!text) return;
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i] == *text) {
        index = i;
        return;
      }
    }
    throw InputError("<custom> text " + Name(key) + ": expected " + Join(names, " | ") + ", got '" + *text + "'");
  }

 private:
  static std::string Name(const char* key) { return std::string("xstiff_") + key; }

  template <class T>
  std::optional<T> Found(std::optional<T> field, const char* kind, const char* key, const FieldInfo& info) const {
    if (!field && info.required) {
      throw InputError("<custom> " + std::string(kind) + " " + Name(key) + ": missing; law " + law_ + " needs it" +
                       (*info.unit ? std::string(" (") + info.unit + ")" : ""));
    }
    return field;
  }
  static double Scalar(const std::vector<double>& values, const char* key) {
    if (values.size() != 1) throw InputError("<custom> numeric " + Name(key) + ": expected one value");
    return values[0];
  }

  const mjModel* m_;
  std::string law_;
};

}  // namespace

std::optional<StiffnessSpec> StiffnessFromModel(const mjModel* m) {
  const auto law = Text(m, "xstiff_law");
  if (!law) return std::nullopt;
  const LawEntry* entry = FindLaw(*law);
  if (!entry) throw InputError("<custom> text xstiff_law: unknown stiffness law '" + *law + "', expected " + LawNames());
  StiffnessSpec spec;
  spec.law = *law;
  // the keys every law shares (stiffness_spec.h); their checks against the model are BuildStiffness's
  if (const auto joints = Text(m, "xstiff_joints")) spec.joints = JointList(*joints);
  if (const auto q_ref = Numeric(m, "xstiff_q_ref")) spec.q_ref = *q_ref;
  if (const auto allow = Numeric(m, "xstiff_allow_indefinite")) {
    spec.allow_indefinite = FlagValue(*allow, "xstiff_allow_indefinite");
  }
  spec.params = entry->defaults;
  CustomFieldReader reader(m, *law);
  spec.params.VisitFields(reader);
  return spec;
}

}  // namespace xstiff
