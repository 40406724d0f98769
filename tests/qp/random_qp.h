// Random convex QPs for the QP solver tests, one generator per family, deterministic in the seed.
#pragma once

#include <cstdint>
#include <random>
#include <string_view>

#include "formulation/sparse_qp.h"
#include "solvers/qp/qp_problem.h"

namespace overtake::qp::testing {

enum class Family {
  kFeasible,    // P positive definite, rows and bounds around a feasible point, some equalities / switched-off rows
  kInfeasible,  // kFeasible plus rows that contradict each other or the box (certainly infeasible)
  kDegenerate,  // duplicated and scaled copies of rows, zero rows, many constraints active at once
  kLp,          // P = 0, every variable boxed
  kPsd,         // P = M M' of rank < n, every variable boxed
  kMpc,         // speed plan: boxes, rate rows u(j) - u(j-1), prefix-sum position rows; gamma3 > 0 or = 0
};
std::string_view ToString(Family family);

QpProblem Generate(Family family, std::uint64_t seed);

// Speed-plan QP of the overtaking MPC with horizon H, v0 = 15, and `vehicle_rows` rows
// Ts * (trapezoid prefix sum of u) >= c or <= c chosen so that they bind.
QpProblem MpcProblem(int horizon, double smooth_weight, int vehicle_rows, std::uint64_t seed);

// The same feasible set without zero rows and without rows parallel to an earlier row (their
// bounds intersected into it): what the reference solver sees, since Ipopt's Newton systems are
// rank deficient on exactly the degeneracies the active-set solver must handle.
QpProblem WithoutRedundantRows(const QpProblem& problem);

// Sparse triplet copy (upper triangle of P) for Ipopt.
formulation::SparseQp ToSparse(const QpProblem& problem);

}  // namespace overtake::qp::testing
