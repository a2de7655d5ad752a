// A stiffness law's parameters are one plain struct, defined with the law, whose VisitFields
// lists every field once, with its key, unit and whether a scenario must give it:
//   struct ScaledInertiaParams {
//     double lambda = 0;                          // 1/s²
//     StiffnessMode mode = StiffnessMode::kFixed;
//     void VisitFields(ParamVisitor& v) {
//       v.Number("lambda", lambda, {"1/s²", /*required=*/true, /*positive=*/true});
//       v.Choice("mode", mode, kStiffnessModeNames);
//     }
//   };
// Every reader and writer of parameters walks that list: the scenario loader and the
// resolved-scenario writer (lib/scenario/stiffness_section.cc) and the model's <custom> fields
// (model_custom_stiffness.cc). A parameter is read and written by the same list, in its
// order, so no reader or writer can leave one out. No YAML here: stiffness sits below scenario.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "common/enum_names.h"

namespace xstiff {

struct FieldInfo {
  const char* unit = "";  // for messages: "N·m/rad", "1/s²"
  bool required = false;  // a scenario (or the model's <custom> fields) must give it
  bool positive = false;  // numbers: > 0
};

// What a reader or writer does with each kind of field. Keys are the scenario's keys.
class ParamVisitor {
 public:
  virtual ~ParamVisitor() = default;
  virtual void Number(const char* key, double& value, const FieldInfo& info) = 0;
  virtual void Flag(const char* key, bool& value, const FieldInfo& info) = 0;
  // one value for every joint of the law, or one per joint (a scenario may name the joints)
  virtual void JointValues(const char* key, std::vector<double>& values, const FieldInfo& info) = 0;
  // an n x n matrix over the law's joints, row by row
  virtual void Matrix(const char* key, std::vector<std::vector<double>>& rows, const FieldInfo& info) = 0;
  // one of `names`, as its index
  virtual void ChoiceIndex(const char* key, std::size_t& index, const std::vector<std::string>& names,
                           const FieldInfo& info) = 0;

  // An enum field, through its name table (common/enum_names.h).
  template <class E, std::size_t N>
  void Choice(const char* key, E& value, const EnumName<E> (&names)[N], const FieldInfo& info = {}) {
    std::size_t index = 0;
    while (index < N && names[index].value != value) ++index;
    XSTIFF_CHECK(index < N);
    ChoiceIndex(key, index, NamesOf(names), info);
    XSTIFF_CHECK(index < N);
    value = names[index].value;
  }
};

// The parameter struct of a law without parameters (law none).
struct NoParams {
  void VisitFields(ParamVisitor&) {}
};

// The parameters of whichever law a StiffnessSpec names: a copyable value holding that law's
// struct (or nothing: the law's defaults). Code that knows the law reads it with As<P>().
class LawParams {
 public:
  LawParams() = default;
  template <class P, class = std::enable_if_t<!std::is_same_v<std::decay_t<P>, LawParams>>>
  LawParams(P params) : self_(std::make_unique<Holder<P>>(std::move(params))) {}  // NOLINT: implicit on purpose
  LawParams(const LawParams& other) : self_(other.self_ ? other.self_->Clone() : nullptr) {}
  LawParams& operator=(const LawParams& other) {
    self_ = other.self_ ? other.self_->Clone() : nullptr;
    return *this;
  }
  LawParams(LawParams&&) = default;
  LawParams& operator=(LawParams&&) = default;

  bool empty() const { return !self_; }
  void VisitFields(ParamVisitor& v) {
    if (self_) self_->VisitFields(v);
  }
  // the struct if it is a P, else nullptr
  template <class P>
  P* As() {
    auto* holder = dynamic_cast<Holder<P>*>(self_.get());
    return holder ? &holder->params : nullptr;
  }
  template <class P>
  const P* As() const {
    auto* holder = dynamic_cast<const Holder<P>*>(self_.get());
    return holder ? &holder->params : nullptr;
  }

 private:
  struct Base {
    virtual ~Base() = default;
    virtual std::unique_ptr<Base> Clone() const = 0;
    virtual void VisitFields(ParamVisitor& v) = 0;
  };
  template <class P>
  struct Holder : Base {
    explicit Holder(P p) : params(std::move(p)) {}
    std::unique_ptr<Base> Clone() const override { return std::make_unique<Holder>(params); }
    void VisitFields(ParamVisitor& v) override { params.VisitFields(v); }
    P params;
  };
  std::unique_ptr<Base> self_;
};

// The keys of the parameters, in their order.
std::vector<std::string> ParamKeys(LawParams params);

// Whether any parameter is sized by the law's joints: more than one joint value, or a matrix.
bool HasPerJointValues(LawParams params);

}  // namespace xstiff
