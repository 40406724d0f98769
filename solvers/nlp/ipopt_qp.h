// Solves a formulation::SparseQp (continuous, convex) with Ipopt through its TNLP interface.
// Used as the independent reference for the project's QP solvers and by the `ipopt-round`
// backend for the continuous relaxation of the big-M MIQP.
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "formulation/sparse_qp.h"

namespace overtake::nlp {

struct IpoptQpSettings {
  double tolerance = 1e-8;          // Ipopt `tol`: desired (scaled) KKT error of the NLP
  int max_iterations = 3000;        // Ipopt `max_iter`: interior-point iterations
  double max_cpu_time = 60.0;       // Ipopt `max_cpu_time`, s of CPU time
  double max_wall_time = 60.0;      // s of wall time, checked by us in every iteration (3.11 has no option)
  int print_level = 0;              // Ipopt `print_level`: 0 silent .. 12 verbose
  double bound_relax_factor = 1e-8; // Ipopt `bound_relax_factor`: bounds relaxed by this (relative); 0 = exact bounds
  // Ipopt `mumps_pivot_order` (MUMPS ICNTL(7)): 0 AMD, 2 AMF, 3 SCOTCH, 4 PORD, 5 METIS, 6 QAMD,
  // 7 MUMPS's choice (Ipopt's default). QAMD: a third fewer instructions per relaxation of the
  // rounding backends than MUMPS's choice (docs/decisions/rounding.md).
  int mumps_pivot_order = 6;
  // Ipopt `min_refinement_steps`: iterative-refinement steps done on every KKT solve even when the
  // residual is already small (Ipopt's default 1); more are done whenever the residual needs them.
  int min_refinement_steps = 0;
  // Ipopt `mehrotra_algorithm`: Mehrotra's predictor-corrector with an adaptive barrier, for LPs
  // and convex QPs (Ipopt's default off).
  bool mehrotra_algorithm = false;
  bool IsValid(std::string* why) const;
};

enum class IpoptQpStatus {
  kOptimal,            // Solve_Succeeded
  kAcceptable,         // Solved_To_Acceptable_Level: converged to Ipopt's looser tolerances only
  kInfeasible,         // Infeasible_Problem_Detected (locally infeasible; for a convex QP: infeasible)
  kIterationLimit,     // Maximum_Iterations_Exceeded
  kTimeLimit,          // Maximum_CpuTime_Exceeded or our wall-time limit
  kDiverging,          // Diverging_Iterates: for a convex QP, a hint (no proof) of unboundedness
  kFailure,            // anything else (restoration failure, exception, bad problem), see message
};
std::string_view ToString(IpoptQpStatus status);

struct IpoptQpResult {
  IpoptQpStatus status = IpoptQpStatus::kFailure;
  std::string message = "Solve was not called";
  std::vector<double> x;            // last iterate Ipopt reported (empty if it never reported one)
  std::vector<double> row_duals;    // y with Px + q + A'y + w = 0: y >= 0 at row_upper, <= 0 at row_lower
  std::vector<double> bound_duals;  // w in the same stationarity: z_U - z_L
  double objective = std::numeric_limits<double>::quiet_NaN();  // includes SparseQp::constant
  int iterations = 0;
  double solve_time_ms = 0.0;       // wall time of OptimizeTNLP
  std::string BriefReport() const;
};

IpoptQpResult SolveWithIpopt(const formulation::SparseQp& qp, const IpoptQpSettings& settings = {});

}  // namespace overtake::nlp
