// MA27's four entry points over SparseLdlt (see kkt_linear_solver.h). MA27's contract as
// Ipopt 3.11.9 uses it (HSLLoader.h; IpMa27TSolverInterface): 1-based triplets; AD analyses
// and returns the workspace sizes it wants in INFO(5), INFO(6); BD factorises the values in
// A(1..NZ) and returns INFO(1) (0, or 3 when singular) and the negative pivots in INFO(15);
// CD overwrites RHS with the solution.
#include "ocp/kkt_linear_solver.h"

#include <memory>
#include <mutex>
#include <vector>

#include <HSLLoader.h>

#include "ocp/sparse_ldlt.h"

namespace xstiff {
namespace {

// Pivots of the equilibrated matrix below 1e-8 are floored (sparse_ldlt.h) and not reported
// as singular: Ipopt's iterative refinement absorbs the perturbation. Measured on the Fig. 10
// throw (‖v‖ and ‖v‖² objectives, both variants) and two shoulder starts (bench/ocp_bench.cc,
// ThrowSolve and ShoulderStart; equilibrated in three passes, and 1e-8 again with the one pass
// kept): 1e-8 to 1e-6 reach MUMPS's optima in 19-58 iterations; 1e-12
// and below let growth through that costs refinement and inertia corrections (up to 3000
// iterations at 1e-14). Reporting floored pivots as singular (MA27's IFLAG 3) made Ipopt
// regularise without end near the optimum. A start the LDLᵀ still fails is solved again with
// MUMPS (solve_throw.cc).
constexpr double kPivotFloor = 1e-8;

struct Table {
  std::mutex mutex;
  std::vector<std::unique_ptr<SparseLdlt>> factors;
  KktSolverCounts counts;
};
Table& Factors() {
  static Table table;
  return table;
}

SparseLdlt* Lookup(ipfint handle) {
  Table& t = Factors();
  std::lock_guard<std::mutex> lock(t.mutex);
  return handle >= 0 && handle < static_cast<ipfint>(t.factors.size()) ? t.factors[handle].get() : nullptr;
}

extern "C" void KktInit(ipfint* icntl, double* cntl) {
  for (int i = 0; i < 30; ++i) icntl[i] = 0;
  for (int i = 0; i < 5; ++i) cntl[i] = 0;
}

extern "C" void KktAnalyse(ipfint* N, ipfint* NZ, const ipfint* IRN, const ipfint* ICN, ipfint* IW, ipfint* LIW,
                           ipfint* IKEEP, ipfint* IW1, ipfint* NSTEPS, ipfint* IFLAG, ipfint* ICNTL, double* CNTL,
                           ipfint* INFO, double* OPS) {
  (void)IW; (void)LIW; (void)IW1; (void)IFLAG; (void)ICNTL; (void)CNTL;
  for (int i = 0; i < 20; ++i) INFO[i] = 0;
  const int n = *N, nnz = *NZ;
  std::vector<int> row(nnz), col(nnz);
  for (int k = 0; k < nnz; ++k) {
    if (IRN[k] < 1 || IRN[k] > n || ICN[k] < 1 || ICN[k] > n) {
      INFO[0] = 1;  // an index out of range, as MA27 reports it
      return;
    }
    row[k] = IRN[k] - 1;
    col[k] = ICN[k] - 1;
  }
  auto factor = std::make_unique<SparseLdlt>();
  factor->Analyse(n, nnz, row.data(), col.data());
  Table& t = Factors();
  std::lock_guard<std::mutex> lock(t.mutex);
  IKEEP[0] = static_cast<ipfint>(t.factors.size());  // the handle, read back by BD
  t.factors.push_back(std::move(factor));
  *NSTEPS = 1;
  *OPS = 0;
  INFO[4] = nnz + 1;  // LA: the values; LIW: room for the handle
  INFO[5] = 2;
}

extern "C" void KktFactorise(ipfint* N, ipfint* NZ, const ipfint* IRN, const ipfint* ICN, double* A, ipfint* LA,
                             ipfint* IW, ipfint* LIW, ipfint* IKEEP, ipfint* NSTEPS, ipfint* MAXFRT, ipfint* IW1,
                             ipfint* ICNTL, double* CNTL, ipfint* INFO) {
  (void)NZ; (void)IRN; (void)ICN; (void)LA; (void)NSTEPS; (void)IW1; (void)ICNTL; (void)CNTL;
  for (int i = 0; i < 20; ++i) INFO[i] = 0;
  SparseLdlt* factor = Lookup(IKEEP[0]);
  if (!factor || factor->size() != *N || *LIW < 1) {
    INFO[0] = -1;  // not the analysis this matrix was given to: a fatal error for Ipopt
    return;
  }
  IW[0] = IKEEP[0];  // CD gets IW, not IKEEP
  *MAXFRT = 1;
  if (!factor->Factorise(A, kPivotFloor)) {
    INFO[0] = -5;  // non-finite: singular for Ipopt, which then regularises or cuts the step
    return;
  }
  {
    Table& t = Factors();
    std::lock_guard<std::mutex> lock(t.mutex);
    ++t.counts.factorisations;
    t.counts.perturbed_pivots += factor->perturbed_pivots();
  }
  INFO[14] = factor->negative_pivots();  // rank-deficient: Ipopt regularises
}

extern "C" void KktSolve(ipfint* N, double* A, ipfint* LA, ipfint* IW, ipfint* LIW, double* W, ipfint* MAXFRT,
                         double* RHS, ipfint* IW1, ipfint* NSTEPS, ipfint* ICNTL, double* CNTL) {
  (void)N; (void)A; (void)LA; (void)LIW; (void)W; (void)MAXFRT; (void)IW1; (void)NSTEPS; (void)ICNTL; (void)CNTL;
  const SparseLdlt* factor = Lookup(IW[0]);
  if (factor) factor->Solve(RHS);
}

}  // namespace

void RegisterKktLinearSolver() {
  static std::once_flag once;
  std::call_once(once, [] { LSL_setMA27(&KktAnalyse, &KktFactorise, &KktSolve, &KktInit); });
}

void ReleaseKktFactorisations() {
  Table& t = Factors();
  std::lock_guard<std::mutex> lock(t.mutex);
  t.factors.clear();
  t.counts = KktSolverCounts();
}

KktSolverCounts KktLinearSolverCounts() {
  Table& t = Factors();
  std::lock_guard<std::mutex> lock(t.mutex);
  return t.counts;
}

}  // namespace xstiff
