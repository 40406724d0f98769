#include "solvers/condensed/condensed_qp.h"

#include <limits>

namespace overtake::solvers {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

CondensedQp::CondensedQp(const formulation::Instance& instance, int extra_rows)
    : model_(formulation::BuildCondensedModel(instance)) {
  formulation::SparseQp rows = model_.qp;
  for (int r = 0; r < extra_rows; ++r) rows.AddRow({}, -kInf, kInf);
  problem_ = qp::FromSparse(rows);
}

void CondensedQp::SetPositionRow(int r, int j, double ego_speed_coeff, double lower, double upper) {
  auto row = problem_.A.row(r);
  row.setZero();
  for (int i = 1; i <= j; ++i) row(i - 1) = model_.PositionCoefficient(j, i);
  row(j - 1) += ego_speed_coeff;
  SetPositionRowBounds(r, lower, upper);
}

void CondensedQp::ClearRow(int r) {
  problem_.A.row(r).setZero();
  problem_.row_lower(r) = -kInf;
  problem_.row_upper(r) = kInf;
}

}  // namespace overtake::solvers
