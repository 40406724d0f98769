#include "tests/qp/random_qp.h"

#include <algorithm>
#include <cmath>

namespace overtake::qp::testing {
namespace {

using Rng = std::mt19937_64;

double Uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
int UniformInt(Rng& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
bool Chance(Rng& rng, double p) { return Uniform(rng, 0.0, 1.0) < p; }

Eigen::MatrixXd RandomMatrix(Rng& rng, int rows, int cols) {
  Eigen::MatrixXd m(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) m(i, j) = Uniform(rng, -1.0, 1.0);
  return m;
}

Eigen::VectorXd RandomVector(Rng& rng, int size, double scale) {
  return scale * RandomMatrix(rng, size, 1).col(0);
}

// Rows with random density, bounds around A x0 (so x0 is feasible), each side absent with
// probability 0.3, some equalities and switched-off rows; boxes around x0, some sides absent.
void FillConstraintsAround(Rng& rng, const Eigen::VectorXd& x0, int m, bool all_boxed, QpProblem& p) {
  const int n = static_cast<int>(x0.size());
  p.A = RandomMatrix(rng, m, n);
  for (int r = 0; r < m; ++r) {
    const double density = Uniform(rng, 0.2, 1.0);
    for (int j = 0; j < n; ++j)
      if (!Chance(rng, density)) p.A(r, j) = 0.0;
  }
  p.row_lower.resize(m);
  p.row_upper.resize(m);
  for (int r = 0; r < m; ++r) {
    const double activity = p.A.row(r).dot(x0);
    p.row_lower(r) = Chance(rng, 0.3) ? -kInfinity : activity - Uniform(rng, 0.0, 1.0);
    p.row_upper(r) = Chance(rng, 0.3) ? kInfinity : activity + Uniform(rng, 0.0, 1.0);
    if (Chance(rng, 0.08)) p.row_lower(r) = p.row_upper(r) = activity;
    if (Chance(rng, 0.08)) p.row_lower(r) = -kInfinity, p.row_upper(r) = kInfinity;
  }
  p.lower.resize(n);
  p.upper.resize(n);
  for (int j = 0; j < n; ++j) {
    p.lower(j) = !all_boxed && Chance(rng, 0.3) ? -kInfinity : x0(j) - Uniform(rng, 0.0, 2.0);
    p.upper(j) = !all_boxed && Chance(rng, 0.3) ? kInfinity : x0(j) + Uniform(rng, 0.0, 2.0);
  }
}

QpProblem Feasible(Rng& rng, bool positive_definite_P, int rank, bool all_boxed) {
  const int n = UniformInt(rng, 2, 16);
  const int m = UniformInt(rng, 0, 2 * n);
  QpProblem p;
  const Eigen::MatrixXd M = RandomMatrix(rng, n, positive_definite_P ? n : std::min(rank, n - 1));
  p.P = M * M.transpose();
  if (positive_definite_P) p.P += 0.1 * Eigen::MatrixXd::Identity(n, n);
  p.q = RandomVector(rng, n, 5.0);
  FillConstraintsAround(rng, RandomVector(rng, n, 2.0), m, all_boxed, p);
  return p;
}

void AppendRow(QpProblem& p, const Eigen::VectorXd& a, double lower, double upper) {
  const int m = p.num_rows();
  p.A.conservativeResize(m + 1, p.num_variables());
  p.A.row(m) = a.transpose();
  p.row_lower.conservativeResize(m + 1);
  p.row_upper.conservativeResize(m + 1);
  p.row_lower(m) = lower;
  p.row_upper(m) = upper;
}

QpProblem Infeasible(Rng& rng) {
  QpProblem p = Feasible(rng, true, 0, false);
  const int n = p.num_variables();
  const Eigen::VectorXd a = RandomVector(rng, n, 1.0);
  switch (UniformInt(rng, 0, 2)) {
    case 0:  // a'x >= 1 and 2a'x <= 1
      AppendRow(p, a, 1.0, kInfinity);
      AppendRow(p, 2.0 * a, -kInfinity, 1.0);
      break;
    case 1: {  // a'x >= c, b'x >= c, (a + b)'x <= 2c - 1
      const Eigen::VectorXd b = RandomVector(rng, n, 1.0);
      const double c = Uniform(rng, -2.0, 2.0);
      AppendRow(p, a, c, kInfinity);
      AppendRow(p, b, c, kInfinity);
      AppendRow(p, a + b, -kInfinity, 2.0 * c - 1.0);
      break;
    }
    default: {  // the sum of boxed variables beyond the sum of their upper bounds
      p.lower = p.lower.cwiseMax(-3.0);
      p.upper = p.upper.cwiseMin(3.0).cwiseMax(p.lower);
      AppendRow(p, Eigen::VectorXd::Ones(n), p.upper.sum() + 1.0, kInfinity);
      break;
    }
  }
  return p;
}

QpProblem Degenerate(Rng& rng) {
  QpProblem p = Feasible(rng, true, 0, false);
  const int n = p.num_variables();
  // Push the unconstrained minimizer far out so that many constraints bind.
  p.q *= 10.0;
  const int m = p.num_rows();
  for (int r = 0; r < m; ++r) {
    if (Chance(rng, 0.4)) AppendRow(p, p.A.row(r).transpose(), p.row_lower(r), p.row_upper(r));
    if (Chance(rng, 0.2)) AppendRow(p, 3.0 * p.A.row(r).transpose(), 3.0 * p.row_lower(r), 3.0 * p.row_upper(r));
  }
  AppendRow(p, Eigen::VectorXd::Zero(n), -1.0, 1.0);
  AppendRow(p, Eigen::VectorXd::Zero(n), 0.0, 0.0);
  // A row duplicating a variable bound.
  Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
  e(0) = 1.0;
  AppendRow(p, e, p.lower(0), p.upper(0));
  return p;
}

}  // namespace

std::string_view ToString(Family family) {
  switch (family) {
    case Family::kFeasible: return "feasible";
    case Family::kInfeasible: return "infeasible";
    case Family::kDegenerate: return "degenerate";
    case Family::kLp: return "lp";
    case Family::kPsd: return "psd";
    case Family::kMpc: return "mpc";
  }
  return "unknown";
}

QpProblem MpcProblem(int horizon, double smooth_weight, int vehicle_rows, std::uint64_t seed) {
  Rng rng(seed);
  const int H = horizon;
  const double ts = 0.5, v_max = 20.0, a_max = 4.0, a_min = -9.0, v0 = 15.0, speed_weight = 1.0;
  QpProblem p;
  // (u(j) - u(j-1))^2 summed, u(0) = v0:  u'D'Du - 2 v0 u(1) + const, D lower bidiagonal with unit diagonal.
  Eigen::MatrixXd D = Eigen::MatrixXd::Identity(H, H);
  for (int j = 1; j < H; ++j) D(j, j - 1) = -1.0;
  p.P = 2.0 * smooth_weight * D.transpose() * D;
  p.q = Eigen::VectorXd::Constant(H, -speed_weight);
  p.q(0) -= 2.0 * smooth_weight * v0;
  p.lower = Eigen::VectorXd::Zero(H);
  p.upper = Eigen::VectorXd::Constant(H, v_max);
  // Rate rows (C2): u(1) in v0 + [a_min, a_max] Ts, u(j) - u(j-1) in [a_min, a_max] Ts.
  p.A = D;
  p.row_lower = Eigen::VectorXd::Constant(H, a_min * ts);
  p.row_upper = Eigen::VectorXd::Constant(H, a_max * ts);
  p.row_lower(0) += v0;
  p.row_upper(0) += v0;
  // Position s(j) - s0 = Ts (v0/2 + u(1) + ... + u(j-1) + u(j)/2) = a_j'u + Ts v0 / 2.
  auto position_row = [&](int j) {
    Eigen::VectorXd a = Eigen::VectorXd::Zero(H);
    a.head(j).setConstant(ts);
    a(j - 1) = ts / 2.0;
    return a;
  };
  // Reachable positions: slowest and fastest speed profiles.
  Eigen::VectorXd slow(H), fast(H);
  for (int j = 0; j < H; ++j) {
    slow(j) = std::max(0.0, v0 + a_min * ts * (j + 1));
    fast(j) = std::min(v_max, v0 + a_max * ts * (j + 1));
  }
  for (int k = 0; k < vehicle_rows; ++k) {
    const int j = UniformInt(rng, std::max(1, H / 4), H);
    const Eigen::VectorXd a = position_row(j);
    const double lo = a.dot(slow), hi = a.dot(fast);
    // The optimum without vehicles drives fast: "stay behind" rows (upper bounds) bind;
    // "be ahead" rows (lower bounds) bind when the smooth term or another row slows the plan.
    if (Chance(rng, 0.75)) {
      AppendRow(p, a, -kInfinity, lo + Uniform(rng, 0.3, 0.9) * (hi - lo));
    } else {
      AppendRow(p, a, lo + Uniform(rng, 0.1, 0.6) * (hi - lo), kInfinity);
    }
  }
  return p;
}

QpProblem Generate(Family family, std::uint64_t seed) {
  Rng rng(seed * 7919 + static_cast<std::uint64_t>(family));
  switch (family) {
    case Family::kFeasible: return Feasible(rng, true, 0, false);
    case Family::kInfeasible: return Infeasible(rng);
    case Family::kDegenerate: return Degenerate(rng);
    case Family::kLp: {
      QpProblem p = Feasible(rng, true, 0, true);
      p.P.setZero();
      return p;
    }
    case Family::kPsd: return Feasible(rng, false, UniformInt(rng, 1, 4), true);
    case Family::kMpc: {
      const int horizon = UniformInt(rng, 10, 40);
      const double smooth = Chance(rng, 0.5) ? 0.0 : Uniform(rng, 0.05, 1.0);
      // Drawn one by one: in an argument list the order of the draws is the compiler's (this is
      // gcc's, right to left, which the tests' thresholds were set with).
      const auto seed = rng();
      const int vehicles = UniformInt(rng, 0, 6);
      return MpcProblem(horizon, smooth, vehicles, seed);
    }
  }
  return {};
}

QpProblem WithoutRedundantRows(const QpProblem& p) {
  QpProblem reduced = p;
  const int n = p.num_variables();
  reduced.A.resize(0, n);
  reduced.row_lower.resize(0);
  reduced.row_upper.resize(0);
  for (int r = 0; r < p.num_rows(); ++r) {
    const Eigen::VectorXd a = p.A.row(r).transpose();
    double lower = p.row_lower(r), upper = p.row_upper(r);
    if (a.lpNorm<Eigen::Infinity>() == 0.0) {
      if (lower <= 0.0 && upper >= 0.0) continue;  // 0 in bounds: no constraint
      AppendRow(reduced, a, lower, upper);          // a contradiction stays
      continue;
    }
    bool merged = false;
    for (int k = 0; k < reduced.num_rows() && !merged; ++k) {
      const Eigen::VectorXd b = reduced.A.row(k).transpose();
      Eigen::Index pivot;
      b.cwiseAbs().maxCoeff(&pivot);
      const double ratio = a(pivot) / b(pivot);  // a = ratio * b ?
      if (ratio == 0.0 || (a - ratio * b).lpNorm<Eigen::Infinity>() > 1e-14 * a.lpNorm<Eigen::Infinity>()) continue;
      double lo = lower / ratio, hi = upper / ratio;
      if (ratio < 0.0) std::swap(lo, hi);
      lo = std::max(reduced.row_lower(k), lo);
      hi = std::min(reduced.row_upper(k), hi);
      if (lo > hi && lo - hi > 1e-12 * std::max(1.0, std::abs(hi))) break;  // a contradiction stays two rows
      reduced.row_lower(k) = std::min(lo, hi);
      reduced.row_upper(k) = hi;
      merged = true;
    }
    if (!merged) AppendRow(reduced, a, lower, upper);
  }
  return reduced;
}

formulation::SparseQp ToSparse(const QpProblem& p) {
  formulation::SparseQp s;
  s.num_variables = p.num_variables();
  s.num_rows = p.num_rows();
  for (int j = 0; j < s.num_variables; ++j)
    for (int i = 0; i <= j; ++i)
      if (p.P(i, j) != 0.0) s.hessian.push_back({i, j, p.P(i, j)});
  for (int j = 0; j < s.num_variables; ++j)
    for (int r = 0; r < s.num_rows; ++r)
      if (p.A(r, j) != 0.0) s.rows.push_back({r, j, p.A(r, j)});
  auto to_std = [](const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); };
  s.linear = to_std(p.q);
  s.row_lower = to_std(p.row_lower);
  s.row_upper = to_std(p.row_upper);
  s.lower = to_std(p.lower);
  s.upper = to_std(p.upper);
  return s;
}

}  // namespace overtake::qp::testing
