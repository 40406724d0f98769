// The run's metrics (deterministic: metrics.json) and its machine-dependent timing (timing.json).
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "control/controller.h"
#include "control/scene.h"
#include "formulation/time_grid.h"
#include "sim/collisions.h"
#include "sim/events.h"

namespace overtake::sim {

// The format tag of metrics.json, checked by every reader (experiments/report/run_metrics.h).
inline constexpr const char* kMetricsFormat = "overtake-metrics/1";

struct SampleStats {
  int count = 0;
  double mean = 0, std = 0, p10 = 0, p50 = 0, p90 = 0, p99 = 0, max = 0;
};
// mean, population std, nearest-rank percentiles p10 / p50 / p90 / p99 (value at rank
// ceil(q n)), max.
SampleStats ComputeStats(std::vector<double> samples);

class Metrics {
 public:
  Metrics(double warmup, double duration, double step) : warmup_(warmup), duration_(duration), step_(step) {}

  bool Measuring(double time) const { return formulation::AtOrBefore(warmup_, time); }
  // Per step: time-mean speeds of CAVs and HDVs and the vehicles seen in the measured window.
  void OnStep(double time, const control::Scene& scene);
  void OnArrived(double time, int dir);
  void OnTeleports(int count) { teleports_ += count; }
  // One controller decision: its solve times (the applied solve, the further candidate
  // solves and the fallback's re-solve), who decided, which problem, what the shield changed.
  void OnDecision(const std::string& backend, const control::Decision& decision, bool measured);
  // Why no pass (safe profile): the pass outcome of one decision and the sight distance it had
  // (m; infinite: unlimited), counted in the measured window; the sight is sampled at the
  // decisions behind a slower leader in the own lane.
  void OnPass(control::PassOutcome outcome, double sight, bool measured);
  // The sight one sampled pass needed (sim.sight_needed_every), or what blocks it.
  void OnNeededSight(const control::NeededSight& needed);
  // The vehicles selected for one decision: how its CAVs were predicted (shared plan or regression).
  void OnPrediction(const std::vector<control::Selected>& selected, bool measured);

  // metrics.json: attempts (started in the measured window), success ratio, collisions
  // (whole run), speeds, throughput, teleports and fallbacks (whole run).
  nlohmann::json MetricsJson(const std::vector<Attempt>& attempts, const CollisionLog& collisions) const;
  // timing.json: wall time, real-time factor and solve-time statistics per backend.
  nlohmann::json TimingJson(double wall_s, double simulated_s) const;

 private:
  double warmup_, duration_, step_;
  double cav_speed_sum_ = 0, hdv_speed_sum_ = 0;
  long cav_samples_ = 0, hdv_samples_ = 0;
  std::set<std::string> cavs_, hdvs_;
  int arrived_[2] = {0, 0};
  int teleports_ = 0, fallbacks_ = 0, fallbacks_measured_ = 0, solves_ = 0;
  std::map<control::FallbackKind, int> fallback_kinds_;
  std::map<control::PlanKind, long> plan_kinds_;
  long speed_caps_ = 0, changes_vetoed_ = 0;
  long sight_seeking_ = 0;  // measured decisions with the sight-seeking cap (control.seek_sight)
  long cav_predictions_by_plan_ = 0, cav_predictions_by_regression_ = 0;  // measured window
  std::map<control::PassOutcome, long> pass_outcomes_;  // measured window
  std::vector<double> sight_behind_leader_;          // m, decisions behind a slower leader, measured window
  std::vector<double> sight_needed_;                 // m, the sampled ones of them that a sight would unblock
  long blocked_by_oncoming_ = 0, blocked_by_own_lane_ = 0;  // sampled ones that no sight would unblock
  std::vector<double> period_ms_;  // every solve of a period together
  std::vector<double> period_cpu_ms_;  // the same, CPU time of the solving thread
  std::map<std::string, std::vector<double>> solve_ms_;
};

}  // namespace overtake::sim
