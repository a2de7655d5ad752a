// A run's time series: named columns, one row per recorded sample, row-major.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace xstiff {

class Recording {
 public:
  explicit Recording(std::vector<std::string> columns = {}) : columns_(std::move(columns)) {}

  const std::vector<std::string>& columns() const { return columns_; }
  size_t rows() const { return columns_.empty() ? 0 : values_.size() / columns_.size(); }
  void Reserve(size_t rows) { values_.reserve(rows * columns_.size()); }
  // Appends one row; `row` must hold one value per column.
  void Append(const double* row) { values_.insert(values_.end(), row, row + columns_.size()); }

  double at(size_t row, size_t col) const { return values_[row * columns_.size() + col]; }
  // Index of a column, or -1.
  int Find(const std::string& name) const;
  // A column as a vector (throws std::out_of_range for an unknown name).
  Eigen::VectorXd Column(const std::string& name) const;
  // Several columns side by side (samples x names.size()).
  Eigen::MatrixXd Columns(const std::vector<std::string>& names) const;
  // Rows [first, rows()).
  Recording Tail(size_t first) const;

 private:
  std::vector<std::string> columns_;
  std::vector<double> values_;
};

}  // namespace xstiff
