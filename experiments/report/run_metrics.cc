#include "experiments/report/run_metrics.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace overtake::experiments {
namespace {

using nlohmann::json;

json ReadJson(const std::filesystem::path& path, bool required) {
  std::ifstream in(path);
  if (!in) {
    if (required) throw std::runtime_error(path.string() + ": missing");
    return json::object();
  }
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

// Throws "<path>: format: expected "overtake-metrics/1", got ..." unless `doc` carries that tag.
void CheckFormat(const json& doc, const std::filesystem::path& path) {
  const json* format = doc.is_object() && doc.contains("format") ? &doc.at("format") : nullptr;
  if (format != nullptr && format->is_string() && format->get<std::string>() == kMetricsFormat) return;
  throw std::runtime_error(path.string() + ": format: expected \"" + kMetricsFormat + "\", got " +
                           (format != nullptr ? format->dump() : "no format (written by an older overtake?)"));
}

double NumberAt(const json& doc, const char* pointer) {
  const json::json_pointer p(pointer);
  if (!doc.contains(p) || !doc.at(p).is_number()) return std::numeric_limits<double>::quiet_NaN();
  return doc.at(p).get<double>();
}

}  // namespace

const std::vector<MetricColumn>& MetricColumns() {
  static const std::vector<MetricColumn> columns = {
      {"attempts_per_cav", "metrics", "/attempts_per_cav", "overtakes attempted per CAV"},
      {"success_ratio", "metrics", "/success_ratio", "overtake success ratio (successes / attempts)"},
      {"successes_per_cav", "metrics", "/successes_per_cav", "successful overtakes per CAV"},
      {"attempts", "metrics", "/attempts", "overtakes attempted"},
      {"successes", "metrics", "/successes", "successful overtakes"},
      {"cavs", "metrics", "/cavs", "CAVs on the road (measured window)"},
      {"cav_collisions", "metrics", "/cav_collisions", "collisions involving a CAV"},
      {"collisions_total", "metrics", "/collisions_total", "collisions, all vehicles"},
      {"min_gap_oncoming_m", "metrics", "/min_gap_oncoming_m", "smallest gap to an oncoming vehicle (m)"},
      {"time_in_oncoming_s", "metrics", "/time_in_oncoming_s", "CAV time in the oncoming lane (s)"},
      {"mean_speed_cav", "metrics", "/mean_speed_cav", "mean CAV speed (m/s)"},
      {"mean_speed_hdv", "metrics", "/mean_speed_hdv", "mean HDV speed (m/s)"},
      {"throughput_per_hour", "metrics", "/throughput_per_hour/total", "throughput, both directions (veh/h)"},
      {"fallbacks", "metrics", "/fallbacks", "controller fallbacks"},
      {"teleports", "metrics", "/teleports", "SUMO teleports (deadlocks)"},
      {"min_ttc_s", "metrics", "/min_ttc_s", "smallest time-to-collision, CAV-involved (s)"},
      {"conflicts", "metrics", "/conflicts", "conflicts (TTC <= 1.5 s), CAV-involved"},
      {"conflicts_head_on", "metrics", "/conflicts_head_on", "head-on conflicts, CAV-involved"},
      {"hdv_hard_brakes", "metrics", "/hdv_hard_brakes", "HDV hard brakes (> 4.5 m/s²)"},
      {"hdv_hard_brakes_cav_caused", "metrics", "/hdv_hard_brakes_cav_caused", "HDV hard brakes after a CAV lane change"},
      {"standoffs", "metrics", "/standoffs", "CAV standoffs in the oncoming lane"},
      {"short_aborts", "metrics", "/short_aborts", "attempts back within 2 s having passed nobody"},
      {"pass_decisions", "metrics", "/pass_decisions_behind_leader", "decisions behind a slower leader in the own lane"},
      {"pass_applied", "metrics", "/pass_outcomes/applied", "... of which the pass plan was applied"},
      {"pass_not_chosen", "metrics", "/pass_outcomes/not_chosen", "... the pass plan did not beat staying"},
      {"pass_infeasible", "metrics", "/pass_outcomes/infeasible", "... the pass problem was infeasible"},
      {"pass_unsolved", "metrics", "/pass_outcomes/unsolved", "... the pass problem was left without a plan by a limit"},
      {"pass_yield", "metrics", "/pass_outcomes/yield", "... no pass problem: yielding to an overtaker"},
      {"pass_no_exit", "metrics", "/pass_outcomes/no_exit", "... control.pass_rule = contingency: the pass plan's first step left no safe exit"},
      {"sight_p10_m", "metrics", "/sight_behind_leader_m/p10", "sight distance behind a slower leader, 10th percentile (m)"},
      {"sight_p50_m", "metrics", "/sight_behind_leader_m/p50", "sight distance behind a slower leader, median (m)"},
      {"sight_p90_m", "metrics", "/sight_behind_leader_m/p90", "sight distance behind a slower leader, 90th percentile (m)"},
      {"sight_needed_p50_m", "metrics", "/sight_needed_behind_leader_m/p50", "sight the pass needs (sampled, sim.sight_needed_every), median (m)"},
      {"sight_needed_count", "metrics", "/sight_needed_behind_leader_m/count", "sampled decisions that some sight would let pass"},
      {"sight_needed_blocked", "metrics", "/sight_needed_behind_leader_m/blocked", "sampled decisions that no sight would let pass (known traffic)"},
      {"sight_needed_blocked_oncoming", "metrics", "/sight_needed_behind_leader_m/blocked_by_oncoming", "... of which the known oncoming vehicles block the pass"},
      {"sight_needed_blocked_own_lane", "metrics", "/sight_needed_behind_leader_m/blocked_by_own_lane", "... of which the own lane blocks it (the queue, the gaps, the horizon)"},
      {"solve_mean_ms", "timing", "/solve/mean", "MPC solve time, mean (ms)"},
      {"solve_p50_ms", "timing", "/solve/p50", "MPC solve time, median (ms)"},
      {"solve_p99_ms", "timing", "/solve/p99", "MPC solve time, 99th percentile (ms)"},
      {"solve_max_ms", "timing", "/solve/max", "MPC solve time, max (ms)"},
      {"period_solve_p99_ms", "timing", "/period_solve_ms/p99", "all solves of a period, 99th percentile (ms)"},
      {"period_cpu_p99_ms", "timing", "/period_cpu_ms/p99", "all solves of a period in CPU time, 99th percentile (ms)"},
      {"wall_s", "timing", "/wall_s", "wall time of the run (s)"},
      {"real_time_factor", "timing", "/real_time_factor", "simulated s per wall s"},
  };
  return columns;
}

std::size_t MetricIndex(const std::string& name) {
  const auto& columns = MetricColumns();
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (name == columns[i].name) return i;
  }
  throw std::out_of_range("no metric column " + name);
}

std::vector<double> ReadRunMetrics(const std::filesystem::path& run_folder) {
  const json metrics = ReadJson(run_folder / "metrics.json", true);
  CheckFormat(metrics, run_folder / "metrics.json");
  json timing = ReadJson(run_folder / "timing.json", false);
  if (timing.contains("solve_ms") && timing["solve_ms"].is_object() && !timing["solve_ms"].empty()) {
    timing["solve"] = timing["solve_ms"].begin().value();
  }
  std::vector<double> values;
  for (const MetricColumn& c : MetricColumns()) {
    values.push_back(NumberAt(std::string(c.file) == "metrics" ? metrics : timing, c.pointer));
  }
  return values;
}

}  // namespace overtake::experiments
