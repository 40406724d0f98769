// Shared helpers of the QP tests: the Ipopt reference and the comparison of two answers.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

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

// Same status and objective; for positive definite P (unique minimizer) the same x.
inline void ExpectSameAnswer(const QpProblem& problem, const QpResult& warm, const QpResult& cold,
                             const std::string& where) {
  ASSERT_EQ(warm.status, cold.status) << where << ": warm " << warm.BriefReport() << " cold " << cold.BriefReport();
  if (cold.status != QpStatus::kOptimal) return;
  EXPECT_LE(RelativeGap(warm.objective, cold.objective), 1e-9) << where;
  ExpectKkt(problem, warm, where);
  const bool unique = Eigen::LLT<Eigen::MatrixXd>(problem.P).info() == Eigen::Success && problem.P.norm() > 0.0;
  if (unique) {
    EXPECT_LE((warm.x - cold.x).lpNorm<Eigen::Infinity>(), 1e-7 * std::max(1.0, cold.x.lpNorm<Eigen::Infinity>()))
        << where;
  }
}

// The parent: every row with probability 1/2 switched off (both bounds infinite).
inline QpProblem Parent(const QpProblem& child, std::mt19937_64& rng) {
  QpProblem parent = child;
  for (int r = 0; r < parent.num_rows(); ++r) {
    if (rng() % 2 == 0) {
      parent.row_lower(r) = -kInfinity;
      parent.row_upper(r) = kInfinity;
    }
  }
  return parent;
}

}  // namespace overtake::qp::testing
