#include "experiments/report/run_report.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>

#include "config/config.h"
#include "experiments/report/run_metrics.h"
#include "io/number_text.h"

namespace overtake::experiments {
namespace {

namespace fs = std::filesystem;

std::string Value(const std::vector<double>& m, const char* name, const char* format) {
  const double x = m[MetricIndex(name)];
  if (std::isnan(x)) return "–";
  char buf[48];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

}  // namespace

std::string RunSummaryText(const fs::path& run_folder) {
  const std::vector<double> m = ReadRunMetrics(run_folder);
  std::ostringstream s;
  s << "run " << run_folder.string() << "\n"
    << "  overtakes: " << Value(m, "attempts", "%.0f") << " attempted, " << Value(m, "successes", "%.0f")
    << " successful (success ratio " << Value(m, "success_ratio", "%.3f") << "), "
    << Value(m, "attempts_per_cav", "%.2f") << " attempts and " << Value(m, "successes_per_cav", "%.2f")
    << " successes per CAV (" << Value(m, "cavs", "%.0f") << " CAVs)\n"
    << "  safety: " << Value(m, "cav_collisions", "%.0f") << " CAV collisions, "
    << Value(m, "collisions_total", "%.0f") << " in all; smallest oncoming gap "
    << Value(m, "min_gap_oncoming_m", "%.1f") << " m; " << Value(m, "time_in_oncoming_s", "%.1f")
    << " s in the oncoming lane; " << Value(m, "fallbacks", "%.0f") << " fallbacks\n"
    << "  traffic: mean speed CAV " << Value(m, "mean_speed_cav", "%.2f") << " m/s, HDV "
    << Value(m, "mean_speed_hdv", "%.2f") << " m/s; throughput " << Value(m, "throughput_per_hour", "%.0f")
    << " veh/h\n"
    << "  solve time: mean " << Value(m, "solve_mean_ms", "%.2f") << " ms, p50 " << Value(m, "solve_p50_ms", "%.3f")
    << " ms, p99 " << Value(m, "solve_p99_ms", "%.1f") << " ms, max " << Value(m, "solve_max_ms", "%.1f")
    << " ms; real-time factor " << Value(m, "real_time_factor", "%.1f") << "x\n";
  return s.str();
}

fs::path FindSpaceTimeScript() {
  if (const char* env = std::getenv("OVERTAKE_SPACE_TIME_SCRIPT")) return env;
  const fs::path relative = "experiments/figures/space_time.sh";
  if (fs::exists(relative)) return fs::absolute(relative);
#ifdef OVERTAKE_SOURCE_DIR
  return fs::path(OVERTAKE_SOURCE_DIR) / relative;
#else
  return relative;
#endif
}

std::string DrawSpaceTime(const fs::path& run_folder, const RunReportSettings& settings, std::string* why) {
  if (!fs::exists(run_folder / "trajectories.csv")) {
    *why = "no trajectories.csv (sim.trajectory_interval = 0?)";
    return "";
  }
  double length = 2000;
  try {
    config::Config c = config::Config::FromFile(run_folder / "config.toml");
    length = c.Number("road.length", length);
  } catch (const std::exception&) {
    // No resolved config: the default road length.
  }
  const std::string cmd = "bash '" + settings.space_time_script.string() + "' '" + run_folder.string() + "' " +
                          io::NumberText(length) + " " + settings.direction + " > /dev/null";
  if (std::system(cmd.c_str()) != 0) {
    *why = "failed: " + cmd;
    return "";
  }
  return (run_folder / "space_time.png").string();
}

}  // namespace overtake::experiments
