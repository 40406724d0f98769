#include "sim/run_outputs.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "formulation/instance_io.h"
#include "sim/choices.h"

namespace overtake::sim {
namespace {

std::string DirName(int dir) { return dir == control::kForward ? "ab" : "ba"; }

// "" (no change), "speed", "lane" or "speed+lane".
std::string ShieldText(const control::ShieldOutcome& o) {
  if (o.speed_capped && o.change_vetoed) return "speed+lane";
  return o.speed_capped ? "speed" : o.change_vetoed ? "lane" : "";
}

}  // namespace

RunOutputs::RunOutputs(const std::filesystem::path& out, std::filesystem::path dump_dir, int dump_every,
                       double road_length)
    : events_(out / "events.csv", {"cav", "direction", "start_s", "end_s", "duration_s", "start_pos_m", "end_pos_m",
                                   "outcome", "success", "ahead_at_start", "passed", "min_gap_oncoming_m", "measured",
                                   "ended_by", "min_ttc_s", "conflicts", "standoffs"}),
      solves_(out / "solves.csv", {"time_s", "vehicle", "backend", "status", "ms", "nodes", "objective", "fallback",
                                   "fallback_status", "fallback_ms", "lane", "target_lane", "speed", "target_speed",
                                   "vehicles", "plan", "shield", "period_ms", "period_cpu_ms", "sight_m", "pass",
                                   "sight_needed_m", "pass_blocked_by"}),
      trajectories_(out / "trajectories.csv",
                    {"time_s", "vehicle", "type", "direction", "position_m", "lane", "speed_mps"}),
      dump_dir_(std::move(dump_dir)),
      dump_every_(dump_every),
      road_length_(road_length) {
  if (!dump_dir_.empty()) std::filesystem::create_directories(dump_dir_);
}

void RunOutputs::Attempt(const sim::Attempt& a, bool measured, const AttemptSafety& safety) {
  events_.Row({a.cav, DirName(a.dir), io::CsvNumber(a.start), io::CsvNumber(a.end), io::CsvNumber(a.end - a.start), io::CsvNumber(a.start_s), io::CsvNumber(a.end_s),
               a.outcome, a.success ? "1" : "0", std::to_string(a.ahead_at_start.size()), std::to_string(a.passed),
               io::CsvNumber(a.min_gap_oncoming), measured ? "1" : "0", a.ended_by, io::CsvNumber(safety.min_ttc),
               std::to_string(safety.conflicts), std::to_string(safety.standoffs)});
}

void RunOutputs::Solve(double time, const control::VehicleState& cav, const std::string& backend,
                       const control::Situation& situation, const control::Decision& d,
                       const std::optional<control::NeededSight>& sight_needed) {
  const formulation::Instance& instance = situation.instance;
  // Unlimited sight (global mode: the whole road) is an empty cell.
  const double sight = situation.oncoming_sight;
  const std::optional<solvers::Solution>& relaxed = d.relaxed_solution;
  solves_.Row({io::CsvNumber(time), cav.id, backend, std::string(solvers::ToString(d.solution.status)),
               io::CsvNumber(d.solution.solve_time_ms), std::to_string(d.solution.nodes), io::CsvNumber(d.solution.objective),
               std::to_string(static_cast<int>(d.fallback)),
               relaxed ? std::string(solvers::ToString(relaxed->status)) : "", relaxed ? io::CsvNumber(relaxed->solve_time_ms) : "",
               std::to_string(instance.ego.lane), std::to_string(d.target_lane), io::CsvNumber(cav.speed), io::CsvNumber(d.target_speed),
               std::to_string(instance.vehicles.size()), std::string(config::ToString(d.plan)), ShieldText(d.shield),
               io::CsvNumber(control::PeriodSolveMs(d)), io::CsvNumber(control::PeriodCpuMs(d)),
               std::isfinite(sight) ? io::CsvNumber(sight) : "", std::string(config::ToString(d.pass)),
               !sight_needed ? "" : std::isfinite(sight_needed->sight) ? io::CsvNumber(sight_needed->sight) : "inf",
               std::string(config::ToString(sight_needed ? sight_needed->blocked : control::PassBlock::kNone))});
}

void RunOutputs::DumpInstance(double time, const std::string& cav, std::string_view problem,
                              const formulation::Instance& instance) {
  if (dump_dir_.empty()) return;
  if (dump_count_++ % dump_every_ != 0) return;
  std::ostringstream name;
  // The time in ms: distinct for every period of every grid (in 0.1 s, two 0.05 s periods collided).
  name << "t" << std::setw(8) << std::setfill('0') << std::lround(time * 1000) << "_" << cav << "_" << problem << ".json";
  io::AtomicWriteFile(dump_dir_ / name.str(), formulation::SerializeInstance(instance) + "\n");
}

void RunOutputs::Trajectories(double time, const control::Scene& scene) {
  for (const control::VehicleState& v : scene)
    trajectories_.Row({io::CsvNumber(time), v.id, v.cav ? "cav" : "hdv", DirName(v.dir),
                       io::CsvNumber(control::Frame{v.dir, road_length_}.S(v.x)), v.opposite ? "1" : "0", io::CsvNumber(v.speed)});
}

void RunOutputs::Commit() {
  events_.Commit();
  solves_.Commit();
  trajectories_.Commit();
}

}  // namespace overtake::sim
