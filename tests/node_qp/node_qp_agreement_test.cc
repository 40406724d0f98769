// The dense (condensed, Eigen) and the sparse (states, CHOLMOD) node QP hold the same QP: on
// random instances across horizons, with random position rows that bind or contradict each
// other, position costs, cold and warm starts, both give the same status, the same objective
// and (γ3 > 0: the optimum is unique) the same speeds.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "solvers/node_qp/dense_node_qp.h"
#include "solvers/node_qp/sparse_node_qp.h"
#include "tests/support/random_instance.h"

namespace overtake::solvers {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kObjectiveTolerance = 1e-7;  // relative to max(1, |objective|)
constexpr double kSpeedTolerance = 1e-6;      // m/s, when the optimum is unique

struct Counts {
  int optimal = 0, infeasible = 0;
};

void ExpectSame(const NodeQpResult& dense, const NodeQpResult& sparse, bool unique, const std::string& where,
                Counts* counts) {
  ASSERT_EQ(qp::ToString(sparse.status), qp::ToString(dense.status)) << where << ": " << sparse.message;
  if (dense.status == qp::QpStatus::kInfeasible) ++counts->infeasible;
  if (dense.status != qp::QpStatus::kOptimal) return;
  ++counts->optimal;
  EXPECT_NEAR(sparse.objective, dense.objective, kObjectiveTolerance * std::max(1.0, std::abs(dense.objective))) << where;
  if (unique) {
    EXPECT_LE((sparse.x - dense.x).lpNorm<Eigen::Infinity>(), kSpeedTolerance) << where;
  }
}

// One row of the kind the searches set: s(j) + c u(j) against a bound near the given plan's value,
// so that it binds (or, drawn against another, contradicts it).
struct RandomRow {
  int j = 1;
  double coeff = 0.0, lower = -kInf, upper = kInf;
};

RandomRow DrawRow(std::mt19937_64& rng, const NodeQp& model, const Eigen::VectorXd& u, double f) {
  std::uniform_int_distribution<int> step(1, model.horizon());
  std::uniform_int_distribution<int> pick(0, 2);
  std::uniform_real_distribution<double> push(0.0, 15.0);
  RandomRow row;
  row.j = step(rng);
  row.coeff = std::array<double, 3>{0.0, f, -f}[pick(rng)];
  const double value = model.Position(row.j, u) + row.coeff * u(row.j - 1);
  if (pick(rng) == 0) row.lower = value + push(rng);
  else row.upper = value - push(rng);
  return row;
}

TEST(NodeQpAgreement, DenseAndSparseGiveTheSameSolutions) {
  const int horizons[] = {3, 5, 10, 20, 40, 80};
  Counts counts;
  for (std::uint64_t seed = 0; seed < 240; ++seed) {
    test_support::RandomInstanceOptions options;
    options.horizon = horizons[seed % 6];
    options.weights = test_support::WeightChoice::kDataSet;
    options.kind = seed % 5 == 4 ? test_support::SceneKind::kInfeasible : test_support::SceneKind::kTraffic;
    const formulation::Instance instance = test_support::RandomInstance(seed, options);
    const bool unique = instance.weights.smooth > 1e-3;
    const int rows = 6;
    DenseNodeQp dense(instance, rows);
    SparseNodeQp sparse(instance, rows);
    const std::string where = "seed " + std::to_string(seed) + " H " + std::to_string(options.horizon);
    ExpectSame(dense.Solve(nullptr), sparse.Solve(nullptr), unique, where + " no rows", &counts);
    std::mt19937_64 rng(seed);
    const double f = instance.EgoSpeedFactor();
    // A chain of nodes: each adds a row drawn against the last optimum and warm-starts from it.
    Eigen::VectorXd u = dense.Solve(nullptr).x;
    qp::WorkingSet dense_ws = dense.Solve(nullptr).working_set, sparse_ws = sparse.Solve(nullptr).working_set;
    std::vector<RandomRow> drawn;
    std::vector<double> weight(instance.horizon + 1, 0.0);
    for (int j = 1; j <= instance.horizon; j += 2) weight[j] = 0.1 * (j % 3);
    for (int r = 0; r < rows; ++r) {
      const RandomRow row = DrawRow(rng, dense, u, f);
      drawn.push_back(row);
      dense.SetPositionRow(r, row.j, row.coeff, row.lower, row.upper);
      sparse.SetPositionRow(r, row.j, row.coeff, row.lower, row.upper);
      if (r == 3) {  // the Lagrangian lane terms of bnb
        dense.SetPositionCosts(weight);
        sparse.SetPositionCosts(weight);
      }
      const NodeQpResult& d = dense.Solve(&dense_ws);
      const NodeQpResult& s = sparse.Solve(&sparse_ws);
      ExpectSame(d, s, unique, where + " row " + std::to_string(r) + " warm", &counts);
      if (HasFailure()) return;
      if (d.status != qp::QpStatus::kOptimal) break;
      // The same node cold on a new sparse path: the warm start changes the work, never the answer.
      SparseNodeQp cold(instance, rows);
      for (int k = 0; k <= r; ++k) cold.SetPositionRow(k, drawn[k].j, drawn[k].coeff, drawn[k].lower, drawn[k].upper);
      if (r == 3) cold.SetPositionCosts(weight);
      ExpectSame(d, cold.Solve(nullptr), unique, where + " row " + std::to_string(r) + " cold", &counts);
      u = d.x;
      dense_ws = d.working_set;
      sparse_ws = s.working_set;
      if (r == 3) {
        dense.ClearPositionCosts();
        sparse.ClearPositionCosts();
      }
    }
  }
  RecordProperty("optimal", counts.optimal);
  RecordProperty("infeasible", counts.infeasible);
  EXPECT_GE(counts.optimal, 500);
  EXPECT_GE(counts.infeasible, 60);
}

// A refinement that can never converge sends every node QP to the dense fallback: its answers,
// and the working sets it translates for the next warm start, are the dense path's.
TEST(NodeQpAgreement, DenseFallbackOfTheSparsePath) {
  qp::SparseQpSettings failing;
  failing.refinement_tolerance = 1e-300;
  failing.max_refinement_steps = 1;
  Counts counts;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    test_support::RandomInstanceOptions options;
    options.horizon = 5 + static_cast<int>(seed % 4) * 5;
    const formulation::Instance instance = test_support::RandomInstance(seed, options);
    DenseNodeQp dense(instance, 2);
    SparseNodeQp sparse(instance, 2, failing);
    const std::string where = "seed " + std::to_string(seed);
    const NodeQpResult& root = dense.Solve(nullptr);
    const qp::WorkingSet dense_ws = root.working_set;
    const Eigen::VectorXd u = root.x;
    ExpectSame(root, sparse.Solve(nullptr), true, where + " root", &counts);
    const qp::WorkingSet sparse_ws = sparse.Solve(nullptr).working_set;
    EXPECT_EQ(sparse_ws.bounds.size(), 2u * instance.horizon);
    const int j = 1 + instance.horizon / 2;
    dense.SetPositionRow(0, j, 0.0, -kInf, dense.Position(j, u) - 3.0);
    sparse.SetPositionRow(0, j, 0.0, -kInf, dense.Position(j, u) - 3.0);
    ExpectSame(dense.Solve(&dense_ws), sparse.Solve(&sparse_ws), true, where + " child", &counts);
    EXPECT_GE(sparse.dense_fallbacks(), 3) << where;
  }
  EXPECT_GE(counts.optimal, 60);
}

}  // namespace
}  // namespace overtake::solvers
