// Shared helpers of the QP tests: the Ipopt reference and the comparison of two answers.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "solvers/nlp/ipopt_qp.h"
#include "solvers/qp/active_set_solver.h"
#include "tests/qp/kkt_check.h"
#include "tests/qp/random_qp.h"

namespace overtake::qp::testing {

inline constexpr double kObjectiveTolerance = 1e-6;  // relative, max(1, |f|) scaling
inline constexpr double kKktTolerance = 1e-7;

inline double RelativeGap(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }

inline nlp::IpoptQpResult SolveReference(const QpProblem& problem) {
  nlp::IpoptQpSettings settings;
  settings.tolerance = 1e-10;
  settings.max_wall_time = 20.0;
  settings.bound_relax_factor = 0.0;  // exact bounds, so that objectives compare to 1e-6
  return nlp::SolveWithIpopt(ToSparse(problem), settings);
}

inline bool IsSolved(nlp::IpoptQpStatus status) {
  return status == nlp::IpoptQpStatus::kOptimal || status == nlp::IpoptQpStatus::kAcceptable;
}

// Our optimum satisfies the KKT conditions of `problem`, checked here and not by the solver.
inline void ExpectKkt(const QpProblem& problem, const QpResult& result, const std::string& where) {
  const KktErrors e = CheckKkt(problem, result.x, result.row_duals, result.bound_duals);
  EXPECT_LE(e.primal, kKktTolerance) << where;
  EXPECT_LE(e.stationarity, kKktTolerance) << where;
  EXPECT_LE(e.complementarity, kKktTolerance) << where;
  EXPECT_LE(e.dual_sign, kKktTolerance) << where;
}

}  // namespace overtake::qp::testing
