#include "stiffness/model_custom_stiffness.h"

#include <string>
#include <vector>

#include "common/errors.h"

namespace xstiff {
namespace {

std::optional<std::string> Text(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_TEXT, name);
  if (id < 0) return std::nullopt;
  return std::string(m->text_data + m->text_adr[id]);
}

std::optional<std::vector<double>> Numeric(const mjModel* m, const char* name) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, name);
  if (id < 0) return std::nullopt;
  const mjtNum* data = m->numeric_data + m->numeric_adr[id];
  return std::vector<double>(data, data + m->numeric_size[id]);
}

double Scalar(const mjModel* m, const char* name, double fallback) {
  const auto values = Numeric(m, name);
  if (!values) return fallback;
  if (values->size() != 1) throw InputError(std::string("<custom> numeric ") + name + ": expected one value");
  return (*values)[0];
}

}  // namespace

std::optional<StiffnessSpec> StiffnessFromModel(const mjModel* m) {
  const auto law = Text(m, "xstiff_law");
  if (!law) return std::nullopt;
  StiffnessSpec spec;
  spec.law = *law;
  spec.lambda = Scalar(m, "xstiff_lambda", 0);
  spec.gravity_aware = Scalar(m, "xstiff_gravity_aware", 0) != 0;
  if (const auto mode = Text(m, "xstiff_mode")) spec.mode = *mode;
  if (const auto k = Numeric(m, "xstiff_k")) spec.k = *k;
  return spec;
}

}  // namespace xstiff
