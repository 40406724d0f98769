// Feasibility of a plan on (C1)-(C4) as written in docs/formulation.md, in their
// disjunctive form (never on an encoding's big-M rows).
#pragma once

#include <string>

#include "formulation/instance.h"
#include "formulation/plan.h"

namespace overtake::formulation {

inline constexpr double kFeasibilityTolerance = 1e-6;  // m, m/s

struct FeasibilityReport {
  bool feasible = false;
  double worst_violation = 0.0;  // largest violation found, in m or m/s (0 when none)
  std::string constraint;        // "C1", "C2", "C3", "C4" or "shape" for the worst one
  int vehicle = -1;              // index into Instance::vehicles for C3/C4, else -1
  int step = -1;                 // step j (1..H) of the worst violation, else -1
  std::string message;           // one line naming the worst violation

  std::string BriefReport() const;
};

// Checks (C1) 0 <= u(j) <= v̄, (C2) A_min Ts <= u(j)-u(j-1) <= A_max Ts,
// (C3) D(j)=0 => |ŝp(j)-s(j)| >= Lp+mp(j) for own-lane p,
// (C4) D(j)=1 => |ŝq(j)-s(j)| >= Lq+mq(j)+(Ml/v̄)u(j) for oncoming q,
// and that u and lane hold H values with lane in {0,1}.
FeasibilityReport CheckFeasibility(const Instance& instance, const Plan& plan,
                                   double tolerance = kFeasibilityTolerance);

}  // namespace overtake::formulation
