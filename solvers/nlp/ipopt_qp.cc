#include "solvers/nlp/ipopt_qp.h"

#include <coin/IpIpoptApplication.hpp>

#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>

#include "solvers/nlp/sparse_qp_tnlp.h"

namespace overtake::nlp {
namespace {

// Checks sizes and indices: Ipopt would otherwise read out of bounds.
bool IsWellFormed(const formulation::SparseQp& qp, std::string* why) {
  const auto n = static_cast<std::size_t>(qp.num_variables);
  const auto m = static_cast<std::size_t>(qp.num_rows);
  if (qp.num_variables < 0 || qp.num_rows < 0) return *why = "negative size", false;
  if (qp.linear.size() != n || qp.lower.size() != n || qp.upper.size() != n)
    return *why = "linear/lower/upper must have num_variables entries", false;
  if (qp.row_lower.size() != m || qp.row_upper.size() != m)
    return *why = "row_lower/row_upper must have num_rows entries", false;
  for (const auto& e : qp.hessian) {
    if (e.row < 0 || e.col < 0 || e.row >= qp.num_variables || e.col >= qp.num_variables)
      return *why = "hessian entry out of range", false;
  }
  for (const auto& e : qp.rows) {
    if (e.row < 0 || e.col < 0 || e.row >= qp.num_rows || e.col >= qp.num_variables)
      return *why = "row entry out of range", false;
  }
  return true;
}

IpoptQpStatus FromIpopt(Ipopt::ApplicationReturnStatus status, bool wall_time_exceeded) {
  switch (status) {
    case Ipopt::Solve_Succeeded: return IpoptQpStatus::kOptimal;
    case Ipopt::Solved_To_Acceptable_Level: return IpoptQpStatus::kAcceptable;
    case Ipopt::Infeasible_Problem_Detected: return IpoptQpStatus::kInfeasible;
    case Ipopt::Maximum_Iterations_Exceeded: return IpoptQpStatus::kIterationLimit;
    case Ipopt::Maximum_CpuTime_Exceeded: return IpoptQpStatus::kTimeLimit;
    case Ipopt::Diverging_Iterates: return IpoptQpStatus::kDiverging;
    case Ipopt::User_Requested_Stop:
      return wall_time_exceeded ? IpoptQpStatus::kTimeLimit : IpoptQpStatus::kFailure;
    default: return IpoptQpStatus::kFailure;
  }
}

std::string_view IpoptName(Ipopt::ApplicationReturnStatus status) {
  switch (status) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "unknown Ipopt status";
}

void SetOptions(Ipopt::OptionsList& options, const IpoptQpSettings& settings) {
  options.SetIntegerValue("print_level", settings.print_level);
  options.SetStringValue("sb", "yes");  // no banner
  options.SetNumericValue("tol", settings.tolerance);
  options.SetIntegerValue("max_iter", settings.max_iterations);
  options.SetNumericValue("bound_relax_factor", settings.bound_relax_factor);
  options.SetNumericValue("max_cpu_time", settings.max_cpu_time);
  options.SetIntegerValue("mumps_pivot_order", settings.mumps_pivot_order);
  options.SetIntegerValue("min_refinement_steps", settings.min_refinement_steps);
  options.SetStringValue("mehrotra_algorithm", settings.mehrotra_algorithm ? "yes" : "no");
  // A QP's derivatives are constant: Ipopt evaluates them once.
  options.SetStringValue("hessian_constant", "yes");
  options.SetStringValue("jac_c_constant", "yes");
  options.SetStringValue("jac_d_constant", "yes");
}

}  // namespace

bool IpoptQpSettings::IsValid(std::string* why) const {
  if (!(tolerance > 0.0)) return *why = "tolerance must be > 0", false;
  if (max_iterations < 0) return *why = "max_iterations must be >= 0", false;
  if (!(max_cpu_time > 0.0)) return *why = "max_cpu_time must be > 0", false;
  if (!(max_wall_time > 0.0)) return *why = "max_wall_time must be > 0", false;
  if (print_level < 0 || print_level > 12) return *why = "print_level must be in 0..12", false;
  if (!(bound_relax_factor >= 0.0)) return *why = "bound_relax_factor must be >= 0", false;
  if (mumps_pivot_order < 0 || mumps_pivot_order > 7) return *why = "mumps_pivot_order must be in 0..7", false;
  if (min_refinement_steps < 0) return *why = "min_refinement_steps must be >= 0", false;
  return true;
}

std::string_view ToString(IpoptQpStatus status) {
  switch (status) {
    case IpoptQpStatus::kOptimal: return "optimal";
    case IpoptQpStatus::kAcceptable: return "acceptable";
    case IpoptQpStatus::kInfeasible: return "infeasible";
    case IpoptQpStatus::kIterationLimit: return "iteration_limit";
    case IpoptQpStatus::kTimeLimit: return "time_limit";
    case IpoptQpStatus::kDiverging: return "diverging";
    case IpoptQpStatus::kFailure: return "failure";
  }
  return "unknown";
}

std::string IpoptQpResult::BriefReport() const {
  std::ostringstream out;
  out << "Ipopt QP: " << ToString(status) << ", objective " << objective << ", " << iterations << " iterations, "
      << solve_time_ms << " ms (" << message << ")";
  return out.str();
}

IpoptQpResult SolveWithIpopt(const formulation::SparseQp& qp, const IpoptQpSettings& settings) {
  IpoptQpResult result;
  std::string why;
  if (!settings.IsValid(&why) || !IsWellFormed(qp, &why)) {
    result.message = "invalid input: " + why;
    return result;
  }
  const auto start = std::chrono::steady_clock::now();
  try {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->RethrowNonIpoptException(false);
    SetOptions(*app->Options(), settings);
    // Initialize() without arguments would read ./ipopt.opt; an empty stream reads nothing.
    std::istringstream no_options_file;
    Ipopt::ApplicationReturnStatus status = app->Initialize(no_options_file);
    if (status != Ipopt::Solve_Succeeded) {
      result.message = "Ipopt initialization failed: " + std::string(IpoptName(status));
      return result;
    }
    auto* tnlp = new SparseQpTnlp(qp, settings.max_wall_time, &result);
    Ipopt::SmartPtr<Ipopt::TNLP> owner = tnlp;
    status = app->OptimizeTNLP(owner);
    result.status = FromIpopt(status, tnlp->wall_time_exceeded());
    result.message = std::string(IpoptName(status));
    if (tnlp->wall_time_exceeded()) result.message += " (wall-time limit)";
    if (!result.x.empty()) result.objective = qp.Objective(result.x);
  } catch (const Ipopt::IpoptException& e) {
    result.status = IpoptQpStatus::kFailure;
    result.message = "Ipopt exception: " + e.Message();
  } catch (const std::exception& e) {
    result.status = IpoptQpStatus::kFailure;
    result.message = std::string("exception: ") + e.what();
  } catch (...) {
    result.status = IpoptQpStatus::kFailure;
    result.message = "unknown exception";
  }
  result.solve_time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace overtake::nlp
