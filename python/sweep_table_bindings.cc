// The tables of a sweep folder as `overtake report` computes them (summary.csv's rows and
// report/aggregate.csv's groups over seeds), columns as lists for pandas: the sweep's numbers
// come from the same C++ code whether or not the report was written.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <string>
#include <vector>

#include "experiments/report/run_metrics.h"
#include "experiments/report/seed_aggregation.h"
#include "experiments/report/sweep_table.h"
#include "experiments/sweep/grid.h"
#include "experiments/sweep/sweep_manifest.h"
#include "python/bindings.h"

namespace py = pybind11;
namespace ex = overtake::experiments;

namespace overtake::python {
namespace {

py::array_t<double> Column(const std::vector<double>& values) {
  return py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
}

// Columns in order: "id", the grid labels (TOML text of each value), then MetricColumns().
py::dict SummaryColumns(const ex::SweepTable& table) {
  py::dict columns;
  const std::vector<std::string> labels = ex::AxisLabels(table.grid);
  std::vector<std::string> ids;
  std::vector<std::vector<std::string>> values(labels.size());
  std::vector<std::vector<double>> metrics(ex::MetricColumns().size());
  for (const ex::SweepRow& row : table.rows) {
    ids.push_back(row.point.id);
    for (std::size_t k = 0; k < labels.size(); ++k) values[k].push_back(row.point.values[k].value);
    for (std::size_t c = 0; c < metrics.size(); ++c) metrics[c].push_back(row.metrics[c]);
  }
  columns["id"] = ids;
  for (std::size_t k = 0; k < labels.size(); ++k) columns[py::str(labels[k])] = values[k];
  for (std::size_t c = 0; c < metrics.size(); ++c) columns[py::str(ex::MetricColumns()[c].name)] = Column(metrics[c]);
  return columns;
}

// Columns in aggregate.csv's order: the labels without the seed's, "runs", then per metric
// <name>_mean, _lo, _hi, _min, _max.
py::dict AggregateColumns(const ex::SeedAggregate& aggregate) {
  py::dict columns;
  const std::size_t metric_count = ex::MetricColumns().size();
  std::vector<std::vector<std::string>> values(aggregate.labels.size());
  std::vector<int> runs;
  std::vector<std::vector<double>> stats(5 * metric_count);
  for (const ex::SeedGroup& g : aggregate.groups) {
    for (std::size_t k = 0; k < values.size(); ++k) values[k].push_back(g.values[k].value);
    runs.push_back(g.runs);
    for (std::size_t c = 0; c < metric_count; ++c) {
      const ex::SeedStatistics& s = g.metrics[c];
      const double parts[5] = {s.mean, s.lo, s.hi, s.min, s.max};
      for (int i = 0; i < 5; ++i) stats[5 * c + i].push_back(parts[i]);
    }
  }
  for (std::size_t k = 0; k < values.size(); ++k) columns[py::str(aggregate.labels[k])] = values[k];
  columns["runs"] = runs;
  const char* suffixes[5] = {"_mean", "_lo", "_hi", "_min", "_max"};
  for (std::size_t c = 0; c < metric_count; ++c)
    for (int i = 0; i < 5; ++i)
      columns[py::str(std::string(ex::MetricColumns()[c].name) + suffixes[i])] = Column(stats[5 * c + i]);
  return columns;
}

py::dict SweepTables(const std::filesystem::path& dir) {
  const ex::SweepManifest manifest = ex::ReadSweepManifest(dir / "sweep.json");
  const ex::SweepTable table = ex::ReadSweepTable(dir, manifest);
  py::dict metric_labels;
  for (const ex::MetricColumn& c : ex::MetricColumns()) metric_labels[c.name] = c.label;
  py::dict out;
  out["summary"] = SummaryColumns(table);
  out["aggregate"] = AggregateColumns(ex::AggregateOverSeeds(table));
  out["missing"] = table.missing;
  out["metric_labels"] = metric_labels;
  return out;
}

}  // namespace

void BindSweepTables(py::module_& m) {
  m.def("sweep_tables", &SweepTables, py::arg("dir"),
        "The sweep folder's summary and seed-aggregate tables as {column: values} (grid values as TOML "
        "text), the points without results ('id: why') and each metric's label; raises overtake.SweepError "
        "when DIR/sweep.json is missing or not overtake-sweep/1.");
}

}  // namespace overtake::python
