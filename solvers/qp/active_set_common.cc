#include "solvers/qp/active_set_common.h"

namespace overtake::qp {

FinalStatus FinalStatusOf(DualStatus status, bool proximal_limit, bool unbounded) {
  switch (status) {
    case DualStatus::kInfeasible:
      return {QpStatus::kInfeasible, "a violated constraint is a nonnegative combination of active ones"};
    case DualStatus::kIterationLimit: return {QpStatus::kIterationLimit, "max_iterations reached"};
    case DualStatus::kNumericalError:
      return {QpStatus::kNumericalError, "the KKT refinement did not converge (CHOLMOD factor)"};
    case DualStatus::kOptimal: break;
  }
  if (proximal_limit) return {QpStatus::kIterationLimit, "max_proximal_iterations reached"};
  if (unbounded) return {QpStatus::kUnbounded, "recession direction with P d = 0 and q'd < 0"};
  return {QpStatus::kOptimal, "optimal"};
}

void ResetResult(QpResult& result, int n, int m, QpStatus status, const char* message) {
  result.status = status;
  result.message = message;
  if (result.x.size() != n) result.x.resize(n);
  if (result.row_duals.size() != m) result.row_duals.resize(m);
  if (result.bound_duals.size() != n) result.bound_duals.resize(n);
  result.row_duals.setZero();
  result.bound_duals.setZero();
  result.working_set.bounds.assign(n, 0);
  result.working_set.rows.assign(m, 0);
}

void RecordActive(QpResult& result, int n, ConstraintRef ref, bool equality, double multiplier) {
  const double y = ref.side * multiplier;
  const signed char side = equality ? (y > 0.0 ? 1 : -1) : ref.side;
  if (ref.index < n) {
    result.bound_duals(ref.index) += y;
    result.working_set.bounds[ref.index] = side;
  } else {
    result.row_duals(ref.index - n) += y;
    result.working_set.rows[ref.index - n] = side;
  }
}

}  // namespace overtake::qp
