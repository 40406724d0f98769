#include "experiments/report/sweep_table.h"

#include <exception>

#include "experiments/report/run_metrics.h"
#include "experiments/sweep/toml_text.h"
#include "io/csv.h"

namespace overtake::experiments {

SweepTable ReadSweepTable(const std::filesystem::path& sweep_dir, const SweepManifest& manifest) {
  SweepTable table;
  table.grid = manifest.spec.grid;
  for (std::size_t i = 0; i < manifest.points.size(); ++i) {
    const SweepPoint& point = manifest.points[i];
    const PointResult& result = manifest.results.at(i);
    const std::filesystem::path folder = sweep_dir / "runs" / point.id;
    const bool usable = HasResults(result.status) ||
                        (result.status == PointStatus::kPending && std::filesystem::exists(folder / "metrics.json"));
    if (!usable) {
      table.missing.push_back(point.id + ": " + ToString(result.status) + " (" + result.message + ")");
      continue;
    }
    try {
      table.rows.push_back({point, ReadRunMetrics(folder)});
    } catch (const std::exception& e) {
      table.missing.push_back(point.id + ": " + e.what());
    }
  }
  return table;
}

void WriteSummaryCsv(const std::filesystem::path& path, const SweepTable& table) {
  std::vector<std::string> header = AxisLabels(table.grid);
  for (const MetricColumn& c : MetricColumns()) header.push_back(c.name);
  io::CsvFile csv(path, header);
  for (const SweepRow& row : table.rows) {
    std::vector<std::string> cells;
    for (const Assignment& a : row.point.values) cells.push_back(DisplayText(a.value));
    for (double x : row.metrics) cells.push_back(io::CsvRounded(x, kReportDigits));
    csv.Row(cells);
  }
  csv.Commit();
}

}  // namespace overtake::experiments
