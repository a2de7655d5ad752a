// A sparse symmetric LDLᵀ factorisation for Ipopt's KKT systems (kkt_linear_solver.h), with
// the inertia Ipopt needs: the signs of D. One fill-reducing ordering (AMD) for the pattern,
// then an up-looking factorisation with 1x1 pivots in that order (Davis, "Direct Methods for
// Sparse Linear Systems", 2006, ch. 4), reused for every matrix with the same pattern.
//
// The matrix is first equilibrated symmetrically, S A S with S diagonal and positive, so that
// no entry exceeds 1 and every row's largest is near 1 (Ruiz 2001): Ipopt's KKT matrices mix
// barrier terms near 1e9 with entries near 1e-3, and a pivot is only small or large against
// its own row. No pivoting for stability: a pivot of S A S smaller than `pivot_floor` is
// replaced by the floor with its sign kept (static pivoting, as Pardiso does for indefinite
// systems; Schenk & Gärtner 2006) and counted. Ipopt's iterative refinement on
// the unperturbed system removes the perturbation's error, and its inertia correction
// handles the rest: by Sylvester's law of inertia the signs of D are the inertia of the
// matrix factorised.
#pragma once

#include <vector>

namespace xstiff {

class SparseLdlt {
 public:
  // the pattern: `nnz` entries (row[k], col[k]) of an n x n symmetric matrix, 0-based, in either
  // triangle, duplicates allowed (their values are summed)
  void Analyse(int n, int nnz, const int* row, const int* col);

  // factorises the matrix with value[k] at (row[k], col[k]) of the pattern; false when a
  // value is not finite
  bool Factorise(const double* value, double pivot_floor);

  // x := A⁻¹ x for the last factorisation (n values)
  void Solve(double* x) const;

  int size() const { return n_; }
  int negative_pivots() const { return negative_; }
  int perturbed_pivots() const { return perturbed_; }
  long factor_nonzeros() const { return static_cast<long>(Li_.size()); }

 private:
  void Equilibrate();  // Ax_ := S Ax_ S, scale_ := S

  int n_ = 0;
  std::vector<int> perm_;      // perm_[k]: original index of the k-th pivot
  std::vector<int> Ap_, Ai_;   // permuted upper triangle, compressed columns (rows ≤ column)
  std::vector<int> slot_;      // slot_[k]: where input entry k goes in Ax_
  std::vector<double> Ax_;
  std::vector<int> parent_, Lp_, Li_;  // elimination tree; L's columns
  std::vector<int> row_start_, row_cols_;  // the pattern of each row of L, ascending (symbolic)
  std::vector<double> Lx_, D_;
  std::vector<double> scale_;  // S, by pivot position
  mutable std::vector<double> work_;
  std::vector<double> y_;
  std::vector<int> flag_, lnz_;
  int negative_ = 0;
  int perturbed_ = 0;
};

}  // namespace xstiff
