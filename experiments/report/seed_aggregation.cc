#include "experiments/report/seed_aggregation.h"

#include <map>

#include "experiments/report/run_metrics.h"
#include "experiments/sweep/toml_text.h"
#include "io/csv.h"

namespace overtake::experiments {

SeedAggregate AggregateOverSeeds(const SweepTable& table, const std::string& seed_key) {
  SeedAggregate out;
  const std::vector<std::string> all_labels = AxisLabels(table.grid);
  std::vector<std::size_t> kept;  // axis indices other than the seed
  for (std::size_t k = 0; k < table.grid.size(); ++k) {
    if (table.grid[k].key == seed_key) continue;
    kept.push_back(k);
    out.axes.push_back(table.grid[k]);
    out.labels.push_back(all_labels[k]);
  }
  std::map<std::vector<std::string>, std::size_t> group_of;  // kept values -> group index
  std::vector<std::vector<const SweepRow*>> members;
  for (const SweepRow& row : table.rows) {
    std::vector<std::string> key;
    for (std::size_t k : kept) key.push_back(row.point.values[k].value);
    auto [it, inserted] = group_of.emplace(key, out.groups.size());
    if (inserted) {
      SeedGroup g;
      for (std::size_t k : kept) g.values.push_back(row.point.values[k]);
      out.groups.push_back(g);
      members.emplace_back();
    }
    members[it->second].push_back(&row);
  }
  const std::size_t columns = MetricColumns().size();
  const std::size_t ratio = MetricIndex("success_ratio"), successes = MetricIndex("successes"),
                    attempts = MetricIndex("attempts");
  auto column = [&](std::size_t g, std::size_t m) {
    std::vector<double> values;
    for (const SweepRow* row : members[g]) values.push_back(row->metrics[m]);
    return values;
  };
  for (std::size_t g = 0; g < out.groups.size(); ++g) {
    out.groups[g].runs = static_cast<int>(members[g].size());
    for (std::size_t m = 0; m < columns; ++m) {
      // The success ratio pools the seeds' attempts (a Wilson interval): the mean of per-seed
      // ratios would weigh a seed with 2 attempts like one with 200, and skip seeds with none.
      out.groups[g].metrics.push_back(m == ratio ? PooledProportion(column(g, successes), column(g, attempts))
                                                 : Summarize(column(g, m)));
    }
  }
  return out;
}

void WriteAggregateCsv(const std::filesystem::path& path, const SeedAggregate& aggregate) {
  std::vector<std::string> header = aggregate.labels;
  header.push_back("runs");
  for (const MetricColumn& c : MetricColumns()) {
    for (const char* suffix : {"_mean", "_lo", "_hi", "_min", "_max"}) header.push_back(std::string(c.name) + suffix);
  }
  io::CsvFile csv(path, header);
  for (const SeedGroup& g : aggregate.groups) {
    std::vector<std::string> cells;
    for (const Assignment& a : g.values) cells.push_back(DisplayText(a.value));
    cells.push_back(std::to_string(g.runs));
    for (const SeedStatistics& s : g.metrics) {
      for (double x : {s.mean, s.lo, s.hi, s.min, s.max}) cells.push_back(io::CsvRounded(x, kReportDigits));
    }
    csv.Row(cells);
  }
  csv.Commit();
}

}  // namespace overtake::experiments
