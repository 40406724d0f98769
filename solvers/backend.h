// The seam between the problem and its solvers: every backend solves a
// formulation::Instance through this interface and nothing else.
#pragma once

#include <optional>
#include <string_view>

#include "formulation/instance.h"
#include "formulation/plan.h"
#include "solvers/deadline.h"
#include "solvers/solution.h"

namespace overtake::solvers {

struct SolveOptions {
  // Tighter wall-time limit for this solve, ms; the backend's own limit applies as well.
  std::optional<double> time_limit_ms;
  // A plan to try first (e.g. the previous MPC period's plan shifted by one step).
  // It may be infeasible or of the wrong length: backends only use it as a hint.
  const formulation::Plan* warm_start = nullptr;
};

class Backend {
 public:
  virtual ~Backend() = default;

  virtual std::string_view name() const = 0;
  // Whether a solve with these settings on `instance` searches the whole problem.
  virtual bool IsExact(const formulation::Instance& instance) const = 0;

  // Validates the instance, runs the backend, times it, and passes every plan through
  // the feasibility check on (C1)-(C4): a plan that fails it becomes status `error`. An
  // objective whose weights are all below 1e-3 is solved scaled to a largest weight of 1 (the
  // same minimisers); the objective and bounds are reported unscaled.
  // Never throws for bad input; the result says what went wrong.
  Solution Solve(const formulation::Instance& instance, const SolveOptions& options = {});

 protected:
  // The backend's own wall-time limit, ms.
  virtual double TimeLimitMs() const = 0;

 private:
  // The backend's work on a validated instance; `deadline` includes every time limit.
  virtual Solution SolveValidated(const formulation::Instance& instance, const SolveOptions& options,
                                  const Deadline& deadline) = 0;
};

}  // namespace overtake::solvers
