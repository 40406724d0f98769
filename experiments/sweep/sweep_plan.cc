#include "experiments/sweep/sweep_plan.h"

#include "experiments/sweep/folder_lock.h"
#include "experiments/sweep/grid.h"
#include "experiments/sweep/point_validation.h"
#include "experiments/sweep/sweep_spec.h"
#include "io/output_folder.h"

namespace overtake::experiments {
namespace {

// What a sweep folder may hold: what a sweep and its report write (kept: runs/ is how a
// sweep resumes; the lock file of folder_lock.h). Anything else means DIR is not a sweep folder.
io::EntryKind ClassifySweepEntry(const std::string& name) {
  for (const char* kept : {"sweep.json", "summary.csv", "runs", "parallel", "slurm", "report", FolderLock::kFileName})
    if (name == kept) return io::EntryKind::kKept;
  return io::EntryKind::kForeign;
}

}  // namespace

SweepPlan PlanSweep(const std::filesystem::path& sweep_file, const std::filesystem::path& out) {
  io::CheckOutputFolder(out, ClassifySweepEntry, "overtake sweep");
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
  // A sweep killed while writing sweep.json, summary.csv or a job list left temporaries.
  for (const std::filesystem::path& dir : {out, out / "parallel", out / "slurm"}) io::RemoveTemporaries(dir);
  std::filesystem::create_directories(out);
  for (std::size_t i : plan.todo) PreparePointFolder(plan.commands[i]);
  WriteSweepManifest(out / "sweep.json", plan.manifest);
}

}  // namespace overtake::experiments
