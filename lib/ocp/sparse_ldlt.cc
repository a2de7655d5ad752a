// Up-looking sparse LDLᵀ with static pivoting (see sparse_ldlt.h).
#include "ocp/sparse_ldlt.h"

#include <algorithm>
#include <cmath>

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>

#include "common/errors.h"

namespace xstiff {
namespace {

// One pass of Ruiz's scaling: |(S A S)_ij| ≤ 1, each row's largest entry between its
// geometric ratio to the others and 1. Measured (bench/ocp_bench.cc, the Fig. 10 and shoulder
// starts): one, two or three passes reach the same optima; one pass is 10 % faster per solve
// (the passes cost as much as the factorisation of the 3202-row Fig. 10 system) and took the
// uncoupled start in 45 iterations like three.
constexpr int kEquilibrationPasses = 1;

}  // namespace

void SparseLdlt::Analyse(int n, int nnz, const int* row, const int* col) {
  XSTIFF_CHECK(n >= 0 && nnz >= 0);
  n_ = n;
  // the pattern, symmetrised, for the fill-reducing ordering
  std::vector<Eigen::Triplet<double, int>> entries;
  entries.reserve(nnz + n);
  for (int k = 0; k < nnz; ++k) {
    XSTIFF_CHECK(row[k] >= 0 && row[k] < n && col[k] >= 0 && col[k] < n);
    entries.emplace_back(std::max(row[k], col[k]), std::min(row[k], col[k]), 1.0);
  }
  for (int i = 0; i < n; ++i) entries.emplace_back(i, i, 1.0);  // every pivot exists
  Eigen::SparseMatrix<double, Eigen::ColMajor, int> lower(n, n);
  lower.setFromTriplets(entries.begin(), entries.end());
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> order;
  Eigen::AMDOrdering<int>()(lower, order);  // order.indices()[k]: original index of pivot k
  perm_.assign(order.indices().data(), order.indices().data() + n);
  std::vector<int> position(n);  // original index -> pivot number
  for (int k = 0; k < n; ++k) position[perm_[k]] = k;

  // the permuted upper triangle: entry (i, j) of the input at (min, max) of their positions
  std::vector<int> count(n + 1, 0);
  std::vector<int> target_col(nnz + n), target_row(nnz + n);
  for (int k = 0; k < nnz + n; ++k) {
    const int a = k < nnz ? position[row[k]] : k - nnz;
    const int b = k < nnz ? position[col[k]] : k - nnz;
    target_row[k] = std::min(a, b);
    target_col[k] = std::max(a, b);
    ++count[target_col[k] + 1];
  }
  // columns sorted by row, duplicates merged: a slot per distinct (row, column)
  std::vector<std::vector<int>> rows_of(n);
  for (int k = 0; k < nnz + n; ++k) rows_of[target_col[k]].push_back(target_row[k]);
  Ap_.assign(n + 1, 0);
  Ai_.clear();
  for (int j = 0; j < n; ++j) {
    std::sort(rows_of[j].begin(), rows_of[j].end());
    rows_of[j].erase(std::unique(rows_of[j].begin(), rows_of[j].end()), rows_of[j].end());
    Ai_.insert(Ai_.end(), rows_of[j].begin(), rows_of[j].end());
    Ap_[j + 1] = static_cast<int>(Ai_.size());
  }
  slot_.resize(nnz);
  for (int k = 0; k < nnz; ++k) {
    const int j = target_col[k];
    slot_[k] = static_cast<int>(std::lower_bound(Ai_.begin() + Ap_[j], Ai_.begin() + Ap_[j + 1], target_row[k]) -
                                Ai_.begin());
  }
  Ax_.assign(Ai_.size(), 0.0);

  // elimination tree, the nonzeros of each column of L, and the pattern of each row of L: the
  // columns row k's triangular solve reaches (Davis 2006, Sec. 4.1), computed once here so
  // the numeric factorisation only follows it
  parent_.assign(n, -1);
  flag_.assign(n, -1);
  lnz_.assign(n, 0);
  row_start_.assign(n + 1, 0);
  row_cols_.clear();
  for (int k = 0; k < n; ++k) {
    flag_[k] = k;
    const size_t first = row_cols_.size();
    for (int p = Ap_[k]; p < Ap_[k + 1]; ++p) {
      for (int i = Ai_[p]; i < k && flag_[i] != k; i = parent_[i]) {
        if (parent_[i] == -1) parent_[i] = k;
        ++lnz_[i];
        flag_[i] = k;
        row_cols_.push_back(i);
      }
    }
    std::sort(row_cols_.begin() + first, row_cols_.end());  // ascending is a topological order
    row_start_[k + 1] = static_cast<int>(row_cols_.size());
  }
  Lp_.assign(n + 1, 0);
  for (int k = 0; k < n; ++k) Lp_[k + 1] = Lp_[k] + lnz_[k];
  Li_.assign(Lp_[n], 0);
  Lx_.assign(Lp_[n], 0.0);
  D_.assign(n, 0.0);
  y_.assign(n, 0.0);
  work_.assign(n, 0.0);
}

bool SparseLdlt::Factorise(const double* value, double pivot_floor) {
  const int n = n_;
  std::fill(Ax_.begin(), Ax_.end(), 0.0);
  for (size_t k = 0; k < slot_.size(); ++k) {
    if (!std::isfinite(value[k])) return false;
    Ax_[slot_[k]] += value[k];
  }
  Equilibrate();
  const double floor = pivot_floor;
  negative_ = 0;
  perturbed_ = 0;
  // row k of L from the triangular solve with the columns before it (Davis 2006, Sec. 4.4)
  std::fill(lnz_.begin(), lnz_.end(), 0);
  for (int k = 0; k < n; ++k) {
    for (int p = Ap_[k]; p < Ap_[k + 1]; ++p) y_[Ai_[p]] += Ax_[p];
    double d = y_[k];
    y_[k] = 0;
    for (int r = row_start_[k]; r < row_start_[k + 1]; ++r) {
      const int i = row_cols_[r];
      const double yi = y_[i];
      y_[i] = 0;
      const int end = Lp_[i] + lnz_[i];
      for (int p = Lp_[i]; p < end; ++p) y_[Li_[p]] -= Lx_[p] * yi;
      const double l_ki = yi / D_[i];
      d -= l_ki * yi;
      Li_[end] = k;
      Lx_[end] = l_ki;
      ++lnz_[i];
    }
    if (!std::isfinite(d)) return false;
    if (std::abs(d) < floor) {  // static pivot: keep the sign (a zero counts as positive)
      d = d < 0 ? -floor : floor;
      ++perturbed_;
    }
    if (d < 0) ++negative_;
    D_[k] = d;
  }
  return true;
}

void SparseLdlt::Equilibrate() {
  const int n = n_;
  scale_.assign(n, 1.0);
  std::vector<double>& row_max = y_;  // free between factorisations; left zero below
  for (int pass = 0; pass < kEquilibrationPasses; ++pass) {
    std::fill(row_max.begin(), row_max.end(), 0.0);
    for (int j = 0; j < n; ++j) {
      for (int p = Ap_[j]; p < Ap_[j + 1]; ++p) {
        const double a = std::abs(Ax_[p]);
        row_max[Ai_[p]] = std::max(row_max[Ai_[p]], a);
        row_max[j] = std::max(row_max[j], a);
      }
    }
    for (int i = 0; i < n; ++i) row_max[i] = row_max[i] > 0 ? 1 / std::sqrt(row_max[i]) : 1.0;
    for (int j = 0; j < n; ++j) {
      for (int p = Ap_[j]; p < Ap_[j + 1]; ++p) Ax_[p] *= row_max[Ai_[p]] * row_max[j];
      scale_[j] *= row_max[j];
    }
  }
  std::fill(row_max.begin(), row_max.end(), 0.0);
}

void SparseLdlt::Solve(double* x) const {
  const int n = n_;
  for (int k = 0; k < n; ++k) work_[k] = scale_[k] * x[perm_[k]];
  for (int j = 0; j < n; ++j) {  // L y = b
    const double yj = work_[j];
    for (int p = Lp_[j]; p < Lp_[j + 1]; ++p) work_[Li_[p]] -= Lx_[p] * yj;
  }
  for (int j = 0; j < n; ++j) work_[j] /= D_[j];
  for (int j = n - 1; j >= 0; --j) {  // Lᵀ x = y
    double xj = work_[j];
    for (int p = Lp_[j]; p < Lp_[j + 1]; ++p) xj -= Lx_[p] * work_[Li_[p]];
    work_[j] = xj;
  }
  for (int k = 0; k < n; ++k) x[perm_[k]] = scale_[k] * work_[k];
}

}  // namespace xstiff
