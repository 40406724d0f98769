// The seam between the exact tree searches (bnb, enum) and the QP solver of their node
// relaxations: the speed-plan QP of one instance, for fixed lanes and disjunction sides,
//
//   minimize  Σ_j -γ1 u(j) + γ3 (u(j) - u(j-1))²  [+ Σ_j w_j s(j)]   s.t. (C1), (C2) and
//   `extra_rows` position rows  lower_r <= s(j_r) + c_r u(j_r) <= upper_r  (each off until set),
//
// with s(j) = s0 + Ts Σ (u(i-1) + u(i)) / 2. Two paths hold the same QP:
//   dense:  condensed, u(1..H) alone, positions as dense rows α_j·u (dense_node_qp.h, Eigen);
//   sparse: (s(j), u(j)) per step with the dynamics as equality rows, banded (sparse_node_qp.h,
//           CHOLMOD).
// Both return u(1..H), the objective without the constant γ3 v0² and their own working set
// (a warm start for the same path only).
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "config/choice.h"
#include "formulation/condensed_model.h"
#include "formulation/instance.h"
#include "solvers/qp/qp_result.h"
#include "solvers/settings.h"

namespace overtake::solvers {

// Which QP path a search uses (setting `qp` of bnb and enum).
enum class QpPath { kDense, kSparse, kAuto };

// "auto" picks the sparse path from this horizon on: the measured crossover of
// benchmarks/sparse_qp (docs/decisions/qp.md). The sparse path lost at every measured horizon
// up to 160, so "auto" never picks it.
inline constexpr int kSparseFromHorizon = std::numeric_limits<int>::max();

// kDense or kSparse for `horizon`.
QpPath ResolveQpPath(QpPath path, int horizon);

// The setting `qp` of a search backend (solver.<backend>.qp = "dense" | "sparse" | "auto").
SettingField QpPathField(QpPath* target);

struct NodeQpResult {
  qp::QpStatus status = qp::QpStatus::kNumericalError;
  std::string message = "Solve was not called";
  Eigen::VectorXd x;  // u(1..H) at 0..H-1
  // 1/2 u'Pu + q'u + Σ_j w_j s(j): the node objective without the constant (see constant()).
  double objective = std::numeric_limits<double>::quiet_NaN();
  qp::WorkingSet working_set;  // of this path's QP
  int iterations = 0;          // working-set changes
};

class NodeQp {
 public:
  explicit NodeQp(const formulation::Instance& instance);
  virtual ~NodeQp() = default;

  virtual QpPath path() const = 0;
  int horizon() const { return positions_.horizon; }
  double constant() const { return positions_.qp.constant; }
  // s(j) for the speeds u(1..H), 1 <= j <= H.
  double Position(int j, const Eigen::VectorXd& u) const { return positions_.Position(j, u); }

  // Extra row r (0-based) := lower <= s(j) + ego_speed_coeff u(j) <= upper; infinite bounds switch it off.
  virtual void SetPositionRow(int r, int j, double ego_speed_coeff, double lower, double upper) = 0;
  virtual void ClearRow(int r) = 0;
  // New bounds for a row set by SetPositionRow (coefficients unchanged).
  virtual void SetPositionRowBounds(int r, double lower, double upper) = 0;
  // Adds Σ_j weight[j] s(j) (weight[0] unused, H + 1 entries) to the objective until ClearPositionCosts.
  virtual void SetPositionCosts(const std::vector<double>& weight) = 0;
  virtual void ClearPositionCosts() = 0;

  // Solves the QP as set now, warm-started from a working set this path returned (or cold).
  virtual const NodeQpResult& Solve(const qp::WorkingSet* warm_start = nullptr) = 0;

 protected:
  formulation::CondensedModel positions_;
};

// The node QP of `instance` on the path `path` resolves to for its horizon.
std::unique_ptr<NodeQp> MakeNodeQp(QpPath path, const formulation::Instance& instance, int extra_rows);

}  // namespace overtake::solvers

template <>
struct overtake::config::ChoiceNames<overtake::solvers::QpPath> {
  static constexpr std::array<config::ChoiceOption<solvers::QpPath>, 3> options{{
      {solvers::QpPath::kDense, "dense", "condensed QP in u(1..H), dense active set on Eigen"},
      {solvers::QpPath::kSparse, "sparse", "QP in (s, u) per step with the dynamics as rows, CHOLMOD factor updated per working-set change"},
      {solvers::QpPath::kAuto, "auto", "sparse from the measured crossover horizon on (none up to H = 160: dense)"},
  }};
};
