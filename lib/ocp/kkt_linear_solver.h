// xstiff's own linear solver for Ipopt's KKT systems (sparse_ldlt.h), plugged in where
// Debian's Ipopt 3.11.9 takes a runtime linear solver: its HSL loader accepts the four MA27
// entry points as function pointers (LSL_setMA27 in HSLLoader.h), and `linear_solver ma27`
// then calls them. The functions here keep MA27's calling convention and nothing else of it:
// the ordering and factorisation are SparseLdlt's, and their state lives in a table indexed
// by a handle written into Ipopt's workspace arrays.
//
// Why: MUMPS took 55-60 % of every throw's solve (perf, Fig. 10 uncoupled, one start), most
// of it in multifrontal bookkeeping for fronts a few dozen rows wide; an up-looking LDLᵀ of
// the same KKT matrix is several times cheaper (bench/ocp_bench.cc, KktFactorise).
#pragma once

namespace xstiff {

// Registers the solver with Ipopt's loader (idempotent, thread-safe). Call before
// IpoptApplication::Initialize with `linear_solver ma27`.
void RegisterKktLinearSolver();

// Drops every factorisation held for Ipopt solves that have ended. Only while no Ipopt solve
// is running (solve_throw.cc holds its one-solve-at-a-time lock).
void ReleaseKktFactorisations();

// statistics of the factorisations since the last release, for tests and the bench
struct KktSolverCounts {
  long factorisations = 0;
  long perturbed_pivots = 0;  // static pivots (sparse_ldlt.h)
};
KktSolverCounts KktLinearSolverCounts();

}  // namespace xstiff
