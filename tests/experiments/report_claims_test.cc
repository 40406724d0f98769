// The report's claims section: a verdict per metric that never rests on unchecked points.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "experiments/report/report_claims.h"
#include "experiments/report/run_metrics.h"

namespace overtake::experiments {
namespace {

// A flow x mode aggregate with the given success ratio and attempts per CAV per (flow, mode).
SeedAggregate Grid(const std::map<std::string, std::map<std::string, std::pair<double, double>>>& cells) {
  SeedAggregate a;
  a.axes = {{"traffic.flow", {}}, {"cav.mode", {}}};
  for (const auto& [flow, modes] : cells) {
    a.axes[0].values.push_back(flow);
    for (const auto& [mode, values] : modes) {
      SeedGroup g;
      g.values = {{"traffic.flow", flow}, {"cav.mode", "\"" + mode + "\""}};
      g.metrics.resize(MetricColumns().size());
      for (SeedStatistics& m : g.metrics) m.mean = NAN;
      g.metrics[MetricIndex("success_ratio")].mean = values.first;
      g.metrics[MetricIndex("attempts_per_cav")].mean = values.second;
      g.runs = 3;
      a.groups.push_back(g);
    }
  }
  a.axes[1].values = {"\"single\"", "\"cooperative\"", "\"global\""};
  return a;
}

TEST(ReportClaims, AMetricWithNoComparablePointIsNotCheckedRatherThanHolding) {
  // Single makes no attempts anywhere: its success ratio is NaN at every flow.
  const SeedAggregate a = Grid({{"2", {{"single", {NAN, 0.0}}, {"cooperative", {1.0, 0.1}}, {"global", {0.9, 1.0}}}},
                                {"4", {{"single", {NAN, 0.0}}, {"cooperative", {0.5, 0.2}}, {"global", {0.8, 2.0}}}}});
  const std::string md = ClaimsMarkdown(a, 500.0);
  EXPECT_NE(md.find("in success ratio: **not checked**"), std::string::npos) << md;
  EXPECT_NE(md.find("in attempts per CAV: **holds** (holds at 2 of 2 points)"), std::string::npos) << md;
}

TEST(ReportClaims, AFailingPointIsNamedWithItsValues) {
  const SeedAggregate a = Grid({{"2", {{"single", {0.5, 0.5}}, {"cooperative", {0.6, 0.7}}, {"global", {0.9, 1.0}}}},
                                {"4", {{"single", {0.5, 0.5}}, {"cooperative", {0.95, 0.7}}, {"global", {0.9, 1.0}}}},
                                {"6", {{"single", {NAN, 0.0}}, {"cooperative", {0.9, 0.7}}, {"global", {0.9, 1.0}}}}});
  const std::string md = ClaimsMarkdown(a, 500.0);
  EXPECT_NE(md.find("in success ratio: **does not hold** (holds at 1 of 3 points; not at: 4 (single 0.5, "
                    "cooperative 0.95, global 0.9); not checked at 6: a mode made no attempts)"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("in attempts per CAV: **holds** (holds at 3 of 3 points)"), std::string::npos) << md;
}

}  // namespace
}  // namespace overtake::experiments
