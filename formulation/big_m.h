// Solver-neutral big-M MIQP encoding of the instance (the paper's equations), for the
// generic relaxation backends. Exact solvers of the project do not use it.
//
// Variables x = [u(1..H), D(1..H), z_k ...] where z_k is one side binary per
// (vehicle p, step j): z = 1 means "ego ahead of p" (the paper's a(j) for own-lane and
// b(j) for oncoming vehicles). With s(j) = s0 + Ts u0/2 + Ts Σ_{i<j} u(i) + Ts u(j)/2 and
// c = Lp + mp(j) (+ (Ml/v̄) u(j) for oncoming p), the two rows per (p, j) are
//   behind:  ŝp(j) - s(j) - c + N z          + N' g ≥ 0
//   ahead :  s(j) - ŝp(j) - c + N (1 - z)    + N' g ≥ 0
// where g = D(j) for own-lane p and g = 1 - D(j) for oncoming p. Each N is the
// tightest constant that relaxes its row over the reachable set: N = max(0, -min g(x)),
// with the minimum attained at the reachable set's extreme profiles.
#pragma once

#include <string>
#include <vector>

#include "formulation/instance.h"
#include "formulation/reachable_set.h"
#include "formulation/sparse_qp.h"

namespace overtake::formulation {

struct SideVariable {
  int vehicle = 0;  // index into Instance::vehicles
  int step = 0;     // j, 1..H
};

struct BigMEncoding {
  int horizon = 0;
  SparseQp qp;                         // the relaxation: all of the MIQP but integrality
  std::vector<bool> integer;           // true for D and side binaries
  std::vector<std::string> row_names;  // e.g. "C2[j=3]", "C3.behind[p=1,j=4]"
  std::vector<SideVariable> sides;     // sides[k] describes x[SideIndex(k)]

  int UIndex(int j) const { return j - 1; }
  int LaneIndex(int j) const { return horizon + j - 1; }
  int SideIndex(int k) const { return 2 * horizon + k; }
};

BigMEncoding EncodeBigM(const Instance& instance, const ReachableSet& reachable);

}  // namespace overtake::formulation
