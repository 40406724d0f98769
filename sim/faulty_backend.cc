#include "sim/faulty_backend.h"

#include <limits>

namespace overtake::sim {

double FaultyBackend::TimeLimitMs() const { return std::numeric_limits<double>::infinity(); }

solvers::Solution FaultyBackend::SolveValidated(const formulation::Instance& instance,
                                                const solvers::SolveOptions& options, const solvers::Deadline&) {
  if (fault_ == SolverFault::kFailure) {
    solvers::Solution failed;
    failed.status = solvers::Status::kError;
    failed.message = "injected fault: solver failure (faults.solver_failure)";
    return failed;
  }
  solvers::SolveOptions limited = options;
  if (fault_ == SolverFault::kTimeout) limited.time_limit_ms = 0.0;
  solvers::Solution s = inner_->Solve(instance, limited);
  if (fault_ == SolverFault::kTimeout) s.message = "injected fault: 0 ms time limit (faults.solver_timeout); " + s.message;
  return s;
}

}  // namespace overtake::sim
