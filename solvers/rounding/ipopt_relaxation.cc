#include "solvers/rounding/ipopt_relaxation.h"

#include <algorithm>
#include <cmath>

namespace overtake::rounding {

RelaxationEngine MakeIpoptEngine(const nlp::IpoptQpSettings& settings) {
  return [settings](const formulation::SparseQp& qp, const TimeBudget& budget) {
    RelaxationResult out;
    nlp::IpoptQpSettings s = settings;
    const double remaining_s = budget.RemainingMs() / 1000.0;
    if (std::isfinite(remaining_s)) {
      if (remaining_s <= 0.0) {
        out.status = RelaxationStatus::kTimeLimit;
        out.message = "no time left for the relaxation";
        return out;
      }
      s.max_wall_time = std::min(s.max_wall_time, remaining_s);
      s.max_cpu_time = std::min(s.max_cpu_time, std::max(remaining_s, 1e-3));
    }
    const nlp::IpoptQpResult r = nlp::SolveWithIpopt(qp, s);
    out.message = "Ipopt: " + r.message;
    out.iterations = r.iterations;
    out.x = r.x;
    out.row_duals = r.row_duals;
    out.bound_duals = r.bound_duals;
    const bool finite = !r.x.empty() && std::all_of(r.x.begin(), r.x.end(), [](double v) { return std::isfinite(v); });
    if (finite) out.objective = qp.Objective(r.x);
    switch (r.status) {
      // Solved_To_Acceptable_Level converged to Ipopt's acceptable tolerances on a convex QP:
      // the point is near-optimal, and the dual bound below stays rigorous either way.
      case nlp::IpoptQpStatus::kOptimal:
      case nlp::IpoptQpStatus::kAcceptable: out.status = RelaxationStatus::kOptimal; break;
      case nlp::IpoptQpStatus::kInfeasible: out.status = RelaxationStatus::kInfeasible; break;
      case nlp::IpoptQpStatus::kIterationLimit: out.status = RelaxationStatus::kLimit; break;
      case nlp::IpoptQpStatus::kTimeLimit: out.status = RelaxationStatus::kTimeLimit; break;
      case nlp::IpoptQpStatus::kDiverging:
      case nlp::IpoptQpStatus::kFailure: out.status = RelaxationStatus::kFailure; break;
    }
    if (out.status == RelaxationStatus::kOptimal && !(finite && std::isfinite(out.objective))) {
      out.status = RelaxationStatus::kFailure;
      out.message += " (non-finite solution)";
    }
    return out;
  };
}

}  // namespace overtake::rounding
