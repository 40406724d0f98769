#include "sim/metrics.h"

#include <algorithm>
#include <cmath>

#include "sim/choices.h"

namespace overtake::sim {

SampleStats ComputeStats(std::vector<double> x) {
  SampleStats s;
  s.count = static_cast<int>(x.size());
  if (x.empty()) return s;
  std::sort(x.begin(), x.end());
  double sum = 0;
  for (double v : x) sum += v;
  s.mean = sum / x.size();
  double var = 0;
  for (double v : x) var += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(var / x.size());
  auto rank = [&](double q) { return x[std::max<size_t>(1, static_cast<size_t>(std::ceil(q * x.size()))) - 1]; };
  s.p10 = rank(0.10);
  s.p50 = rank(0.50);
  s.p90 = rank(0.90);
  s.p99 = rank(0.99);
  s.max = x.back();
  return s;
}

void Metrics::OnStep(double time, const control::Scene& scene) {
  if (!Measuring(time)) return;
  for (const control::VehicleState& v : scene) {
    if (v.cav) {
      cav_speed_sum_ += v.speed;
      ++cav_samples_;
      cavs_.insert(v.id);
    } else {
      hdv_speed_sum_ += v.speed;
      ++hdv_samples_;
      hdvs_.insert(v.id);
    }
  }
}

void Metrics::OnArrived(double time, int dir) {
  if (Measuring(time)) ++arrived_[dir];
}

void Metrics::OnDecision(const std::string& backend, const control::Decision& d, bool measured) {
  std::vector<double>& ms = solve_ms_[backend];
  if (d.candidate_solve_ms.empty()) ms.push_back(d.solution.solve_time_ms);
  ms.insert(ms.end(), d.candidate_solve_ms.begin(), d.candidate_solve_ms.end());
  if (d.relaxed_solution) ms.push_back(d.relaxed_solution->solve_time_ms);
  period_ms_.push_back(control::PeriodSolveMs(d));
  period_cpu_ms_.push_back(control::PeriodCpuMs(d));
  ++solves_;
  ++fallback_kinds_[d.fallback];
  ++plan_kinds_[d.plan];
  speed_caps_ += d.shield.speed_capped;
  changes_vetoed_ += d.shield.change_vetoed;
  if (measured) sight_seeking_ += d.seeks_sight;
  if (d.fallback != control::FallbackKind::kNone) {
    ++fallbacks_;
    if (measured) ++fallbacks_measured_;
  }
}

void Metrics::OnPass(control::PassOutcome outcome, double sight, bool measured) {
  if (!measured || outcome == control::PassOutcome::kNone) return;
  ++pass_outcomes_[outcome];
  if (outcome != control::PassOutcome::kInOncomingLane && outcome != control::PassOutcome::kNoSlowerLeader &&
      std::isfinite(sight))
    sight_behind_leader_.push_back(sight);
}

void Metrics::OnNeededSight(const control::NeededSight& needed) {
  if (needed.blocked == control::PassBlock::kOncoming) ++blocked_by_oncoming_;
  else if (needed.blocked == control::PassBlock::kOwnLane) ++blocked_by_own_lane_;
  else sight_needed_.push_back(needed.sight);
}

void Metrics::OnPrediction(const std::vector<control::Selected>& selected, bool measured) {
  if (!measured) return;
  for (const control::Selected& c : selected) {
    if (!c.track.state.cav) continue;
    ++(c.planned ? cav_predictions_by_plan_ : cav_predictions_by_regression_);
  }
}

nlohmann::json Metrics::MetricsJson(const std::vector<Attempt>& attempts, const CollisionLog& collisions) const {
  nlohmann::json j;
  const double measured = std::max(0.0, duration_ - warmup_);
  j["sim_duration_s"] = duration_;
  j["warmup_s"] = warmup_;
  j["measured_s"] = measured;
  j["cavs"] = cavs_.size();
  j["hdvs"] = hdvs_.size();
  int n = 0, ok = 0, unfinished = 0;
  double in_oncoming = 0, min_gap = INFINITY;
  std::map<std::string, int> outcomes;
  for (const Attempt& a : attempts) {
    if (!Measuring(a.start)) continue;
    ++n;
    ok += a.success;
    unfinished += a.outcome == "unfinished";
    ++outcomes[a.outcome];
    in_oncoming += a.end - a.start;
    min_gap = std::min(min_gap, a.min_gap_oncoming);
  }
  j["attempts"] = n;
  j["successes"] = ok;
  j["failed_attempts"] = n - ok;
  j["attempt_outcomes"] = outcomes;
  const double ncav = static_cast<double>(cavs_.size());
  j["attempts_per_cav"] = ncav > 0 ? n / ncav : 0.0;
  j["successes_per_cav"] = ncav > 0 ? ok / ncav : 0.0;
  j["success_ratio"] = n > 0 ? static_cast<double>(ok) / n : 0.0;
  j["min_gap_oncoming_m"] = std::isfinite(min_gap) ? nlohmann::json(min_gap) : nlohmann::json(nullptr);
  j["time_in_oncoming_s"] = in_oncoming;
  j["mean_time_per_attempt_s"] = n > 0 ? in_oncoming / n : 0.0;
  int cav = 0, by_sumo = 0, by_geo = 0;
  std::map<std::string, int> involved;
  for (const Collision& c : collisions.all()) {
    cav += c.involves_cav();
    (c.source == "sumo" ? by_sumo : by_geo)++;
    ++involved[c.Involved()];
  }
  for (const char* k : {"cav-cav", "cav-hdv", "hdv-hdv"}) involved.emplace(k, 0);
  j["cav_collisions"] = cav;
  j["collisions_total"] = collisions.all().size();
  j["collisions_by_involved"] = involved;
  j["collisions_by_source"] = {{"sumo", by_sumo}, {"geometric", by_geo}};
  // null, not 0, when no CAV was on the road in the measured window (0 would read as "stopped").
  j["mean_speed_cav"] = cav_samples_ > 0 ? nlohmann::json(cav_speed_sum_ / cav_samples_) : nlohmann::json(nullptr);
  j["mean_speed_hdv"] = hdv_samples_ > 0 ? hdv_speed_sum_ / hdv_samples_ : 0.0;
  const double hours = measured / 3600.0;
  j["throughput_per_hour"] = {{"ab", hours > 0 ? arrived_[0] / hours : 0.0},
                              {"ba", hours > 0 ? arrived_[1] / hours : 0.0},
                              {"total", hours > 0 ? (arrived_[0] + arrived_[1]) / hours : 0.0}};
  j["arrived"] = {{"ab", arrived_[0]}, {"ba", arrived_[1]}};
  j["teleports"] = teleports_;
  j["solves"] = solves_;
  j["fallbacks"] = fallbacks_;
  j["fallbacks_measured"] = fallbacks_measured_;
  j["fallbacks_by_kind"] = nlohmann::json::object();
  for (control::FallbackKind kind :
       {control::FallbackKind::kPrevious, control::FallbackKind::kRelaxed, control::FallbackKind::kBrake}) {
    auto it = fallback_kinds_.find(kind);
    j["fallbacks_by_kind"][std::string(config::ToString(kind))] = it == fallback_kinds_.end() ? 0 : it->second;
  }
  const bool safe_profile = plan_kinds_.count(control::PlanKind::kStay) || plan_kinds_.count(control::PlanKind::kPass) ||
                            plan_kinds_.count(control::PlanKind::kCommitted);
  if (safe_profile) {
    // The safe profile's bookkeeping (absent for the paper's profile, whose metrics stay as they were).
    nlohmann::json plans = nlohmann::json::object();
    for (const auto& [kind, count] : plan_kinds_) plans[std::string(config::ToString(kind))] = count;
    j["decisions_by_plan"] = plans;
    // Why no pass: the pass outcome of every measured decision, and the sight at those behind a slower leader.
    nlohmann::json pass = nlohmann::json::object();
    for (const auto& option : config::ChoiceNames<control::PassOutcome>::options) {
      if (option.value == control::PassOutcome::kNone) continue;
      auto it = pass_outcomes_.find(option.value);
      pass[std::string(option.name)] = it == pass_outcomes_.end() ? 0 : it->second;
    }
    j["pass_outcomes"] = pass;
    long behind = 0;  // decisions behind a slower leader in the own lane
    for (const auto& [outcome, count] : pass_outcomes_)
      if (outcome != control::PassOutcome::kInOncomingLane && outcome != control::PassOutcome::kNoSlowerLeader)
        behind += count;
    j["pass_decisions_behind_leader"] = behind;
    const SampleStats sight = ComputeStats(sight_behind_leader_);
    j["sight_behind_leader_m"] = {{"count", sight.count}, {"mean", sight.mean}, {"p10", sight.p10},
                                  {"p50", sight.p50}, {"p90", sight.p90}};
    const long blocked = blocked_by_oncoming_ + blocked_by_own_lane_;
    if (!sight_needed_.empty() || blocked > 0) {
      const SampleStats need = ComputeStats(sight_needed_);
      j["sight_needed_behind_leader_m"] = {{"count", need.count}, {"blocked", blocked},
                                           {"blocked_by_oncoming", blocked_by_oncoming_},
                                           {"blocked_by_own_lane", blocked_by_own_lane_},
                                           {"mean", need.mean}, {"p10", need.p10}, {"p50", need.p50},
                                           {"p90", need.p90}};
    }
    j["decisions_seeking_sight"] = sight_seeking_;  // control.seek_sight, measured window
    j["shield_speed_caps"] = speed_caps_;
    j["shield_changes_vetoed"] = changes_vetoed_;
  }
  // How the selected CAVs were predicted (measured window): by their shared plan (v2v.share_plans) or by regression.
  j["cav_predictions"] = {{"plan", cav_predictions_by_plan_}, {"regression", cav_predictions_by_regression_}};
  return j;
}

nlohmann::json Metrics::TimingJson(double wall_s, double simulated_s) const {
  nlohmann::json j;
  j["wall_s"] = wall_s;
  j["simulated_s"] = simulated_s;
  j["real_time_factor"] = wall_s > 0 ? simulated_s / wall_s : 0.0;
  nlohmann::json per = nlohmann::json::object();
  for (const auto& [backend, ms] : solve_ms_) {
    const SampleStats s = ComputeStats(ms);
    per[backend] = {{"count", s.count}, {"mean", s.mean}, {"std", s.std}, {"p50", s.p50}, {"p99", s.p99}, {"max", s.max}};
  }
  j["solve_ms"] = per;
  const auto period_stats = [](const std::vector<double>& ms) {
    const SampleStats p = ComputeStats(ms);
    return nlohmann::json{{"count", p.count}, {"mean", p.mean}, {"p50", p.p50}, {"p99", p.p99}, {"max", p.max}};
  };
  // Every solve of one period together (the safe profile solves up to three problems).
  j["period_solve_ms"] = period_stats(period_ms_);
  // The same periods in the solving thread's CPU time: the solver's cost without the machine's load.
  j["period_cpu_ms"] = period_stats(period_cpu_ms_);
  return j;
}

}  // namespace overtake::sim
