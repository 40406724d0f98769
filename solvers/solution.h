// What a backend returns (format overtake-solution/1).
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "formulation/plan.h"
#include "solvers/status.h"

namespace overtake::solvers {

// How a rounding backend reached its result (docs/rounding.md): which step gave the plan,
// from which threshold and side rule, and which repairs ran.
struct RoundingTrail {
  // The step that gave the plan: "rounding" (D at `threshold`), "sweep" (the always-on
  // threshold sweep), "R1" (the sweep as a repair), "R2" (keep lane), "R3" (own lane from
  // step t); empty without a plan.
  std::string plan_step;
  // θ of the plan's lanes D(j) = [D_relaxed(j) >= θ] (for R3: of its lanes before step t);
  // none for R2.
  std::optional<double> threshold;
  bool consistent_sides = true;  // the plan's side rule: one side per run of steps, else per step
  int return_step = 0;           // R3: the step t from which the plan stays in the own lane
  std::vector<std::string> repairs_tried;  // repairs that polished a candidate, in order: "R1", "R2", "R3"
};

// Statistics of the search behind a Solution (in the spirit of Ceres' Solver::Summary), filled
// by each backend where they apply; zero / empty otherwise.
struct SearchStats {
  std::int64_t nodes_explored = 0;   // search nodes evaluated (the `nodes` of the solution)
  std::int64_t qps_solved = 0;       // QP solves: node relaxations and extra bound QPs (bnb), node QPs
                                     // (enum), the relaxation and every polish (rounding)
  std::int64_t nodes_inherited = 0;  // nodes that took their parent's QP optimum without a solve
  std::int64_t qp_iterations = 0;    // active-set iterations (working-set changes) over those QPs
                                     // (bnb, enum; 0 for the rounding backends)
  // Lower bound before any branching: the root relaxation (bnb), the least root bound over the
  // searched lane sequences (enum; a bound on the problem only when exact), the relaxation's
  // bound (rounding). None when there was no root QP or it was infeasible.
  std::optional<double> root_bound;
  // Wall time from the start of the solve to the first feasible plan, ms (0 for a feasible
  // warm start); none when no plan was found.
  std::optional<double> first_incumbent_ms;
  std::optional<RoundingTrail> rounding;  // the rounding backends only
};

struct Solution {
  Status status = Status::kError;
  std::string message = "Solve was not called";
  std::string backend;
  bool exact = false;           // the backend's search covers the whole problem
  double objective = NAN;       // objective of `plan` when HasPlan(status)
  std::optional<double> bound;  // proven lower bound on the global minimum, when known
  formulation::Plan plan;       // u(1..H), lane(1..H) when HasPlan(status)
  std::int64_t nodes = 0;       // search nodes (or QPs) the backend processed
  double solve_time_ms = 0.0;   // wall time of the solve alone, in process
  double cpu_time_ms = 0.0;     // CPU time of the solving thread over the same span: the wall
                                // time without what other processes took (a loaded machine)
  SearchStats stats;            // how the search went

  // One line: backend, status, objective, bound, nodes, time.
  std::string BriefReport() const;
};

// The overtake-solution/1 object; `instance` names the instance (path or name). Its `stats`
// object is SearchStatsToJson (docs/formulation.md, "Solution").
nlohmann::json SolutionToJson(const Solution& solution, const std::string& instance);
nlohmann::json SearchStatsToJson(const SearchStats& stats);

}  // namespace overtake::solvers
