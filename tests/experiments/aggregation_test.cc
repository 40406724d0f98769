// Per-run metrics from metrics.json / timing.json, and grouping over seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "experiments/report/run_metrics.h"
#include "experiments/report/seed_aggregation.h"
#include "experiments/report/sweep_figures.h"

namespace overtake::experiments {
namespace {

namespace fs = std::filesystem;

fs::path WriteRun(const std::string& name, const std::string& metrics, const std::string& timing) {
  const fs::path dir = fs::temp_directory_path() / ("overtake_agg_" + std::to_string(::getpid())) / name;
  fs::create_directories(dir);
  std::ofstream(dir / "metrics.json") << metrics;
  if (!timing.empty()) std::ofstream(dir / "timing.json") << timing;
  return dir;
}

TEST(RunMetrics, ReadsNestedValuesAndTheBackendsSolveTimes) {
  const fs::path dir = WriteRun("a",
                                R"({"format": "overtake-metrics/1", "attempts_per_cav": 1.5, "success_ratio": null,
                                    "throughput_per_hour": {"total": 720}, "cav_collisions": 0})",
                                R"({"wall_s": 3, "solve_ms": {"bnb": {"mean": 1.2, "p50": 0.1, "p99": 40, "max": 90}}})");
  const std::vector<double> m = ReadRunMetrics(dir);
  ASSERT_EQ(m.size(), MetricColumns().size());
  EXPECT_DOUBLE_EQ(m[MetricIndex("attempts_per_cav")], 1.5);
  EXPECT_TRUE(std::isnan(m[MetricIndex("success_ratio")]));      // null
  EXPECT_TRUE(std::isnan(m[MetricIndex("mean_speed_cav")]));     // absent
  EXPECT_DOUBLE_EQ(m[MetricIndex("throughput_per_hour")], 720);
  EXPECT_DOUBLE_EQ(m[MetricIndex("solve_p99_ms")], 40);
  EXPECT_DOUBLE_EQ(m[MetricIndex("wall_s")], 3);
}

TEST(RunMetrics, MissingMetricsIsAnError) {
  EXPECT_THROW(ReadRunMetrics(fs::temp_directory_path() / "overtake_agg_no_such_run"), std::runtime_error);
}

std::string ErrorOf(const fs::path& run) {
  try {
    ReadRunMetrics(run);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(RunMetrics, AMetricsFileWithoutTheFormatTagIsAnErrorNamingFileAndFormat) {
  const fs::path untagged = WriteRun("untagged", R"({"attempts_per_cav": 1.5})", "");
  EXPECT_EQ(ErrorOf(untagged), (untagged / "metrics.json").string() +
                                   ": format: expected \"overtake-metrics/1\", got no format (written by an older "
                                   "overtake?)");
  const fs::path other = WriteRun("other", R"({"format": "overtake-metrics/2", "attempts_per_cav": 1.5})", "");
  EXPECT_EQ(ErrorOf(other),
            (other / "metrics.json").string() + ": format: expected \"overtake-metrics/1\", got \"overtake-metrics/2\"");
  EXPECT_NE(ErrorOf(WriteRun("array", "[1, 2]", "")).find("format: expected"), std::string::npos);
}

SweepRow Row(const std::string& flow, const std::string& seed, double per_cav, double successes = 0,
             double attempts = 0) {
  std::vector<double> metrics(MetricColumns().size(), std::nan(""));
  metrics[MetricIndex("attempts_per_cav")] = per_cav;
  metrics[MetricIndex("successes")] = successes;
  metrics[MetricIndex("attempts")] = attempts;
  metrics[MetricIndex("success_ratio")] = attempts > 0 ? successes / attempts : std::nan("");
  return {{"flow=" + flow + "_seed=" + seed, {{"traffic.flow", flow}, {"sim.seed", seed}}}, metrics};
}

TEST(SeedAggregation, GroupsEveryAxisButTheSeed) {
  SweepTable table;
  table.grid = {{"traffic.flow", {"2", "4"}}, {"sim.seed", {"1", "2"}}};
  table.rows = {Row("2", "1", 0.5), Row("2", "2", 0.7), Row("4", "1", 0.9)};  // flow=4 seed=2 missing
  const SeedAggregate a = AggregateOverSeeds(table);
  ASSERT_EQ(a.labels, (std::vector<std::string>{"flow"}));
  ASSERT_EQ(a.groups.size(), 2u);
  EXPECT_EQ(a.groups[0].values[0].value, "2");
  EXPECT_EQ(a.groups[0].runs, 2);
  EXPECT_DOUBLE_EQ(a.groups[0].metrics[MetricIndex("attempts_per_cav")].mean, 0.6);
  EXPECT_EQ(a.groups[1].runs, 1);
  EXPECT_DOUBLE_EQ(a.groups[1].metrics[MetricIndex("attempts_per_cav")].hi, 0.9);
}

TEST(SeedAggregation, TheSuccessRatioIsPooledOverSeeds) {
  // 1/2 and 90/100: the mean of the ratios would be 0.7; pooled it is 91/102.
  SweepTable table;
  table.grid = {{"traffic.flow", {"2"}}, {"sim.seed", {"1", "2", "3"}}};
  table.rows = {Row("2", "1", 0, 1, 2), Row("2", "2", 0, 90, 100), Row("2", "3", 0, 0, 0)};
  const SeedStatistics s = AggregateOverSeeds(table).groups[0].metrics[MetricIndex("success_ratio")];
  EXPECT_EQ(s.kind, IntervalKind::kWilson);
  EXPECT_DOUBLE_EQ(s.mean, 91.0 / 102.0);
  EXPECT_EQ(s.n, 102);
  EXPECT_LT(s.lo, s.mean);
  EXPECT_GT(s.hi, s.mean);
  EXPECT_DOUBLE_EQ(s.min, 0.5);
}

TEST(SeedAggregation, WithoutASeedAxisEachRowIsAGroup) {
  SweepTable table;
  table.grid = {{"traffic.flow", {"2", "4"}}};
  table.rows = {Row("2", "1", 0.5), Row("4", "1", 0.9)};
  table.rows[0].point.values.pop_back();
  table.rows[1].point.values.pop_back();
  EXPECT_EQ(AggregateOverSeeds(table).groups.size(), 2u);
}

TEST(SeriesTitle, NamesModesAndPlanSharingLikeThePaper) {
  const std::vector<std::string> labels = {"flow", "mode", "share_plans"};
  auto title = [&](const std::string& mode, const std::string& plans) {
    return SeriesTitle({{"traffic.flow", "2"}, {"cav.mode", "\"" + mode + "\""}, {"v2v.share_plans", plans}}, 0, labels);
  };
  EXPECT_EQ(title("cooperative", "true"), "cooperative (V2V) + plans");
  EXPECT_EQ(title("cooperative", "false"), "cooperative (V2V)");
  EXPECT_EQ(title("single", "false"), "single agent (own sensors)");
  // One other key: its value alone; other keys: label=value.
  EXPECT_EQ(SeriesTitle({{"traffic.flow", "2"}, {"cav.mode", "\"global\""}}, 0, {"flow", "mode"}), "global info");
  EXPECT_EQ(SeriesTitle({{"traffic.flow", "2"}, {"cav.mode", "\"global\""}, {"cav.sensor_range", "100"}}, 0,
                        {"flow", "mode", "sensor_range"}),
            "mode=global info, sensor_range=100");
}

}  // namespace
}  // namespace overtake::experiments
