#include "solvers/rounding/nlopt_relaxation.h"

#include <nlopt.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <new>
#include <stdexcept>

#include "solvers/settings.h"

namespace overtake::rounding {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Row-wise compressed copies of P (full, symmetric) and A, and the inequality list.
struct QpData {
  int n = 0;
  double constant = 0.0;
  std::vector<double> linear;
  std::vector<std::vector<std::pair<int, double>>> hessian_rows;  // full symmetric P by row
  std::vector<std::vector<std::pair<int, double>>> rows;          // A by row
  // One inequality per finite row bound: sign * (a'x) - sign * bound <= 0 (sign +1 upper, -1 lower).
  struct Inequality {
    int row;
    double sign;
    double bound;
  };
  std::vector<Inequality> inequalities;
  int print_level = 0;
  int evaluations = 0;
  // The time limit as SLSQP sees it: NLopt checks its maxtime only when it evaluates, and one
  // SLSQP iteration (a dense least-squares subproblem) runs between two evaluations, so at long
  // horizons a limit checked at an evaluation is overrun by up to a whole iteration. The
  // objective forces a stop instead when the next evaluation is due past the limit: when the
  // time since the start plus the longest interval between two evaluations so far exceeds it.
  std::chrono::steady_clock::time_point start, last_evaluation;
  double limit_s = 0.0;            // wall-time limit of this relaxation, s from start
  double longest_interval_s = 0.0;  // longest time between two evaluations (or start and the first)
  bool stopped_for_time = false;   // the objective forced the stop for the limit
};

QpData Compress(const formulation::SparseQp& qp) {
  QpData d;
  d.n = qp.num_variables;
  d.constant = qp.constant;
  d.linear = qp.linear;
  d.hessian_rows.resize(d.n);
  for (const auto& e : qp.hessian) {
    d.hessian_rows[e.row].push_back({e.col, e.value});
    if (e.row != e.col) d.hessian_rows[e.col].push_back({e.row, e.value});
  }
  d.rows.resize(qp.num_rows);
  for (const auto& e : qp.rows) d.rows[e.row].push_back({e.col, e.value});
  for (int i = 0; i < qp.num_rows; ++i) {
    if (std::isfinite(qp.row_upper[i])) d.inequalities.push_back({i, 1.0, qp.row_upper[i]});
    if (std::isfinite(qp.row_lower[i])) d.inequalities.push_back({i, -1.0, qp.row_lower[i]});
  }
  return d;
}

double Objective(unsigned n, const double* x, double* grad, void* data) {
  auto* d = static_cast<QpData*>(data);
  ++d->evaluations;
  const auto now = std::chrono::steady_clock::now();
  d->longest_interval_s = std::max(d->longest_interval_s, std::chrono::duration<double>(now - d->last_evaluation).count());
  d->last_evaluation = now;
  if (std::chrono::duration<double>(now - d->start).count() + d->longest_interval_s > d->limit_s) {
    d->stopped_for_time = true;
    throw nlopt::forced_stop();  // NLopt's C++ wrapper turns it into force_stop, optimize() rethrows
  }
  double f = d->constant;
  for (unsigned i = 0; i < n; ++i) {
    double px = 0.0;
    for (auto [j, v] : d->hessian_rows[i]) px += v * x[j];
    f += x[i] * (0.5 * px + d->linear[i]);
    if (grad) grad[i] = px + d->linear[i];
  }
  if (d->print_level >= 2) std::fprintf(stderr, "nlopt-round: evaluation %d f = %.10g\n", d->evaluations, f);
  return f;
}

void Constraints(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto* d = static_cast<QpData*>(data);
  if (grad) std::fill(grad, grad + static_cast<std::size_t>(m) * n, 0.0);
  for (unsigned k = 0; k < m; ++k) {
    const auto& ineq = d->inequalities[k];
    double ax = 0.0;
    for (auto [j, v] : d->rows[ineq.row]) {
      ax += v * x[j];
      if (grad) grad[static_cast<std::size_t>(k) * n + j] += ineq.sign * v;
    }
    result[k] = ineq.sign * (ax - ineq.bound);
  }
}

const char* ResultName(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS: return "SUCCESS";
    case nlopt::STOPVAL_REACHED: return "STOPVAL_REACHED";
    case nlopt::FTOL_REACHED: return "FTOL_REACHED";
    case nlopt::XTOL_REACHED: return "XTOL_REACHED";
    case nlopt::MAXEVAL_REACHED: return "MAXEVAL_REACHED";
    case nlopt::MAXTIME_REACHED: return "MAXTIME_REACHED";
    default: return "failure code";
  }
}

}  // namespace

bool NloptRelaxationSettings::IsValid(std::string* why) const {
  using solvers::RejectSetting;
  if (!(ftol_rel >= 0.0 && std::isfinite(ftol_rel))) return RejectSetting(why, "ftol_rel", "a number >= 0", ftol_rel);
  if (!(xtol_rel >= 0.0 && std::isfinite(xtol_rel))) return RejectSetting(why, "xtol_rel", "a number >= 0", xtol_rel);
  if (!(constraint_tolerance >= 0.0 && std::isfinite(constraint_tolerance)))
    return RejectSetting(why, "constraint_tolerance", "a number >= 0", constraint_tolerance);
  if (max_evaluations < 1) return RejectSetting(why, "max_evaluations", "an integer >= 1", max_evaluations);
  if (!(max_time_s > 0.0)) return RejectSetting(why, "max_time_s", "a number > 0", max_time_s);
  if (print_level < 0 || print_level > 2) return RejectSetting(why, "print_level", "0, 1 or 2", print_level);
  if (!(feasibility_tolerance > 0.0 && std::isfinite(feasibility_tolerance)))
    return RejectSetting(why, "feasibility_tolerance", "a number > 0", feasibility_tolerance);
  return true;
}

RelaxationResult SolveWithNlopt(const formulation::SparseQp& qp, const NloptRelaxationSettings& settings,
                                const TimeBudget& budget) {
  RelaxationResult out;
  std::string why;
  if (!settings.IsValid(&why)) {
    out.message = "NLopt: invalid settings: " + why;
    return out;
  }
  double max_time = settings.max_time_s;
  if (budget.deadline) {
    const double remaining_s = budget.RemainingMs() / 1000.0;
    if (remaining_s <= 0.0) {
      out.status = RelaxationStatus::kTimeLimit;
      out.message = "no time left for the relaxation";
      return out;
    }
    max_time = std::min(max_time, remaining_s);
  }
  const int n = qp.num_variables;
  QpData data = Compress(qp);
  data.print_level = settings.print_level;
  data.limit_s = max_time;
  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) {
    const double lo = qp.lower[i], hi = qp.upper[i];
    x[i] = std::isfinite(lo) && std::isfinite(hi) ? 0.5 * (lo + hi) : std::clamp(0.0, lo, hi);
  }
  double f = NAN;
  try {
    nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(n));
    opt.set_lower_bounds(qp.lower);
    opt.set_upper_bounds(qp.upper);
    opt.set_min_objective(Objective, &data);
    if (!data.inequalities.empty()) {
      const std::vector<double> tol(data.inequalities.size(), settings.constraint_tolerance);
      opt.add_inequality_mconstraint(Constraints, &data, tol);
    }
    opt.set_ftol_rel(settings.ftol_rel);
    opt.set_xtol_rel(settings.xtol_rel);
    opt.set_maxeval(settings.max_evaluations);
    opt.set_maxtime(max_time);
    data.start = data.last_evaluation = std::chrono::steady_clock::now();
    const nlopt::result r = opt.optimize(x, f);
    out.message = std::string("NLopt SLSQP: ") + ResultName(r);
    switch (r) {
      case nlopt::MAXEVAL_REACHED: out.status = RelaxationStatus::kLimit; break;
      case nlopt::MAXTIME_REACHED: out.status = RelaxationStatus::kTimeLimit; break;
      case nlopt::SUCCESS:
      case nlopt::STOPVAL_REACHED:
      case nlopt::FTOL_REACHED:
      case nlopt::XTOL_REACHED: out.status = RelaxationStatus::kOptimal; break;
      default: out.status = RelaxationStatus::kFailure; break;
    }
  } catch (const nlopt::roundoff_limited&) {
    out.status = RelaxationStatus::kFailure;
    out.message = "NLopt SLSQP: roundoff limited";
  } catch (const nlopt::forced_stop&) {
    out.status = data.stopped_for_time ? RelaxationStatus::kTimeLimit : RelaxationStatus::kFailure;
    out.message = data.stopped_for_time ? "NLopt SLSQP: stopped, the next evaluation was due past the time limit"
                                        : "NLopt SLSQP: forced stop";
  } catch (const std::invalid_argument& e) {
    out.status = RelaxationStatus::kFailure;
    out.message = std::string("NLopt SLSQP: invalid argument: ") + e.what();
  } catch (const std::bad_alloc&) {
    out.status = RelaxationStatus::kFailure;
    out.message = "NLopt SLSQP: out of memory";
  } catch (const std::exception& e) {
    out.status = RelaxationStatus::kFailure;
    out.message = std::string("NLopt SLSQP: ") + e.what();
  }
  out.iterations = data.evaluations;
  // x holds NLopt's last iterate even after an exception.
  const bool finite = std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
  if (finite) {
    out.x = x;
    out.objective = qp.Objective(x);
    if (out.status == RelaxationStatus::kOptimal) {
      const double violation = qp.MaxViolation(x);
      if (!(violation <= settings.feasibility_tolerance)) {
        // SLSQP "converged" onto a point that violates the rows: no optimum, no bound.
        out.status = RelaxationStatus::kInfeasible;
        out.message += " at a point violating the relaxation by " + std::to_string(violation);
      }
    }
  } else {
    out.status = RelaxationStatus::kFailure;
    out.message += " (non-finite iterate)";
  }
  if (!std::isfinite(out.objective) && out.status == RelaxationStatus::kOptimal) {
    out.status = RelaxationStatus::kFailure;
    out.message += " (non-finite objective)";
  }
  if (settings.print_level >= 1)
    std::fprintf(stderr, "nlopt-round: %s, %d evaluations, f = %.10g\n", out.message.c_str(), data.evaluations,
                 out.objective);
  return out;
}

RelaxationEngine MakeNloptEngine(const NloptRelaxationSettings& settings) {
  return [settings](const formulation::SparseQp& qp, const TimeBudget& budget) {
    return SolveWithNlopt(qp, settings, budget);
  };
}

}  // namespace overtake::rounding
