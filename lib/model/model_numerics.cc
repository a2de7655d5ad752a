#include "model/model_numerics.h"

#include <string>

#include "common/errors.h"

namespace xstiff {

Eigen::VectorXd PerJointValues(const mjModel* m, const std::vector<double>& given, const char* numeric,
                               const char* key) {
  const int nv = m->nv;
  Eigen::VectorXd v(nv);
  if (given.size() == 1) return Eigen::VectorXd::Constant(nv, given[0]);
  if (static_cast<int>(given.size()) == nv) return Eigen::Map<const Eigen::VectorXd>(given.data(), nv);
  if (!given.empty()) {
    throw InputError(std::string(key) + ": expected one value or one per joint (" + std::to_string(nv) + ")");
  }
  const int id = mj_name2id(m, mjOBJ_NUMERIC, numeric);
  if (id < 0 || m->numeric_size[id] != nv) {
    throw InputError(std::string(key) + ": not given, and the model has no <custom><numeric name=\"" + numeric +
                     "\"> with " + std::to_string(nv) + " values; set robot." + key);
  }
  return Eigen::Map<const Eigen::VectorXd>(m->numeric_data + m->numeric_adr[id], nv);
}

}  // namespace xstiff
