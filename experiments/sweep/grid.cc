#include "experiments/sweep/grid.h"

#include <cctype>

namespace overtake::experiments {
namespace {

std::string LastSegment(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

}  // namespace

std::vector<std::string> AxisLabels(const std::vector<GridAxis>& grid) {
  std::vector<std::string> labels;
  for (const GridAxis& axis : grid) {
    int same = 0;
    for (const GridAxis& other : grid) same += LastSegment(other.key) == LastSegment(axis.key);
    labels.push_back(same > 1 ? axis.key : LastSegment(axis.key));
  }
  return labels;
}

std::string IdValue(const std::string& toml_value) {
  std::string v = toml_value;
  if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
  for (char& c : v) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '+' || c == '-';
    if (!ok) c = '_';
  }
  return v;
}

std::vector<SweepPoint> ExpandGrid(const std::vector<GridAxis>& grid) {
  if (grid.empty()) return {SweepPoint{"base", {}}};
  const std::vector<std::string> labels = AxisLabels(grid);
  std::vector<SweepPoint> points;
  // Mixed-radix counter over the axes, the last digit fastest.
  std::vector<std::size_t> digit(grid.size(), 0);
  while (true) {
    SweepPoint point;
    for (std::size_t k = 0; k < grid.size(); ++k) {
      const std::string& value = grid[k].values[digit[k]];
      point.values.push_back({grid[k].key, value});
      point.id += (k ? "_" : "") + labels[k] + "=" + IdValue(value);
    }
    points.push_back(std::move(point));
    std::size_t k = grid.size();
    while (k > 0 && ++digit[k - 1] == grid[k - 1].values.size()) digit[--k] = 0;
    if (k == 0) break;
  }
  return points;
}

std::vector<std::string> PointOverrides(const SweepSpec& spec, const SweepPoint& point) {
  std::vector<std::string> sets;
  for (const Assignment& a : spec.fixed) sets.push_back(a.key + "=" + a.value);
  for (const Assignment& a : point.values) sets.push_back(a.key + "=" + a.value);
  return sets;
}

}  // namespace overtake::experiments
