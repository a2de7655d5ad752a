#include "record/recording.h"

#include <algorithm>
#include <stdexcept>

namespace xstiff {

int Recording::Find(const std::string& name) const {
  auto it = std::find(columns_.begin(), columns_.end(), name);
  return it == columns_.end() ? -1 : static_cast<int>(it - columns_.begin());
}

Eigen::VectorXd Recording::Column(const std::string& name) const {
  const int c = Find(name);
  if (c < 0) throw std::out_of_range("no column '" + name + "' in the recording");
  Eigen::VectorXd out(rows());
  for (size_t r = 0; r < rows(); ++r) out[r] = at(r, c);
  return out;
}

Eigen::MatrixXd Recording::Columns(const std::vector<std::string>& names) const {
  Eigen::MatrixXd out(rows(), names.size());
  for (size_t j = 0; j < names.size(); ++j) out.col(j) = Column(names[j]);
  return out;
}

Recording Recording::Tail(size_t first) const {
  Recording out(columns_);
  const size_t n = columns_.size();
  if (first < rows()) out.values_.assign(values_.begin() + first * n, values_.end());
  return out;
}

}  // namespace xstiff
