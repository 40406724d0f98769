#include "experiments/sweep/sweep_plan.h"

#include "experiments/sweep/grid.h"
#include "experiments/sweep/point_validation.h"
#include "experiments/sweep/sweep_spec.h"

namespace overtake::experiments {

SweepPlan PlanSweep(const std::filesystem::path& sweep_file, const std::filesystem::path& out) {
  SweepPlan plan;
  SweepManifest& m = plan.manifest;
  m.spec = ReadSweepSpec(sweep_file);
  m.points = ExpandGrid(m.spec.grid);
  ValidatePoints(m.spec, m.points);
  m.results.assign(m.points.size(), PointResult{});
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    plan.commands.push_back(MakePointCommand(out, m.spec, m.points[i]));
    PointResult& r = m.results[i];
    r.status = ExistingResult(plan.commands[i]);
    if (r.status == PointStatus::kSkipped) r.message = "results already there";
    if (r.status == PointStatus::kStale) {
      r.message = "results from other overrides (" + (plan.commands[i].folder / "point.json").string() +
                  "); delete the folder to rerun";
    }
    if (r.status == PointStatus::kPending) plan.todo.push_back(i);
  }
  return plan;
}

void PrepareSweepFolder(const SweepPlan& plan, const std::filesystem::path& out) {
  std::filesystem::create_directories(out);
  for (std::size_t i : plan.todo) PreparePointFolder(plan.commands[i]);
  WriteSweepManifest(out / "sweep.json", plan.manifest);
}

}  // namespace overtake::experiments
