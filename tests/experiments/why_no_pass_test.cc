// The report's "Why no pass" section: the outcome shares of the decisions behind a slower
// leader, the sight, the sight the pass needs and what blocks it, per group.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "experiments/report/run_metrics.h"
#include "experiments/report/why_no_pass.h"

namespace overtake::experiments {
namespace {

SeedGroup Group(const std::string& mode, const std::map<std::string, double>& metrics) {
  SeedGroup g;
  g.values = {{"cav.mode", "\"" + mode + "\""}};
  g.metrics.resize(MetricColumns().size());
  for (SeedStatistics& m : g.metrics) m.mean = NAN, m.n = 0;
  for (const auto& [name, value] : metrics) {
    SeedStatistics& m = g.metrics[MetricIndex(name)];
    m.mean = value;
    m.n = 2;
  }
  g.runs = 2;
  return g;
}

TEST(WhyNoPass, SharesNeededSightAndWhatBlocksThePass) {
  SeedAggregate a;
  a.axes = {{"cav.mode", {"\"cooperative\"", "\"no-overtake\""}}};
  a.labels = {"mode"};
  a.groups.push_back(Group("cooperative", {{"pass_decisions", 200},
                                           {"pass_yield", 10},
                                           {"pass_infeasible", 150},
                                           {"pass_unsolved", 0},
                                           {"pass_not_chosen", 4},
                                           {"pass_no_exit", 6},
                                           {"pass_applied", 30},
                                           {"sight_p10_m", 120},
                                           {"sight_p50_m", 300},
                                           {"sight_p90_m", 600},
                                           {"sight_needed_p50_m", 330},
                                           {"sight_needed_count", 5},
                                           {"sight_needed_blocked", 15},
                                           {"sight_needed_blocked_oncoming", 5},
                                           {"sight_needed_blocked_own_lane", 10}}));
  a.groups.push_back(Group("no-overtake", {}));  // the baselines make no such decisions
  const std::string md = WhyNoPassMarkdown(a);
  EXPECT_NE(md.find("| cooperative | 200 | 5.0 % | 75.0 % | 0.0 % | 2.0 % | 3.0 % | 15.0 % | 120 / 300 / 600 | 330 | "
                    "25 % / 50 % |"),
            std::string::npos)
      << md;
  EXPECT_EQ(md.find("no-overtake"), std::string::npos) << md;
}

TEST(WhyNoPass, EmptyWhenNoGroupHasSuchDecisions) {
  SeedAggregate a;
  a.axes = {{"cav.mode", {"\"no-overtake\""}}};
  a.labels = {"mode"};
  a.groups.push_back(Group("no-overtake", {}));
  EXPECT_EQ(WhyNoPassMarkdown(a), "");
}

}  // namespace
}  // namespace overtake::experiments
