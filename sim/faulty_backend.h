// A backend with injected faults (faults.solver_failure, faults.solver_timeout): it passes
// every solve to the backend it wraps, except while armed with a fault: then a solve fails
// (status error, "injected fault") or runs with a 0 ms time limit (the wrapped backend's own
// time-limit behaviour: a plan found by then, else time_limit). It keeps the wrapped name, so
// that metrics stay by backend.
#pragma once

#include <memory>

#include "sim/fault_injection.h"
#include "solvers/backend.h"

namespace overtake::sim {

class FaultyBackend : public solvers::Backend {
 public:
  explicit FaultyBackend(std::unique_ptr<solvers::Backend> inner) : inner_(std::move(inner)) {}

  std::string_view name() const override { return inner_->name(); }
  bool IsExact(const formulation::Instance& instance) const override { return inner_->IsExact(instance); }

  // The fault of the solves until the next Arm.
  void Arm(SolverFault fault) { fault_ = fault; }

 protected:
  // The wrapped backend applies its own limit.
  double TimeLimitMs() const override;

 private:
  solvers::Solution SolveValidated(const formulation::Instance& instance, const solvers::SolveOptions& options,
                                   const solvers::Deadline& deadline) override;

  std::unique_ptr<solvers::Backend> inner_;
  SolverFault fault_ = SolverFault::kNone;
};

}  // namespace overtake::sim
