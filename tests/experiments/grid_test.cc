// Grid expansion: the Cartesian product in nested-loop order, and point ids.
#include <gtest/gtest.h>

#include "experiments/sweep/grid.h"

namespace overtake::experiments {
namespace {

TEST(Grid, CartesianProductFirstAxisSlowest) {
  const std::vector<GridAxis> grid = {
      {"traffic.flow", {"2", "4"}}, {"cav.mode", {"\"single\"", "\"global\""}}, {"sim.seed", {"1", "2", "3"}}};
  const std::vector<SweepPoint> points = ExpandGrid(grid);
  ASSERT_EQ(points.size(), 2u * 2u * 3u);
  EXPECT_EQ(points[0].id, "flow=2_mode=single_seed=1");
  EXPECT_EQ(points[1].id, "flow=2_mode=single_seed=2");
  EXPECT_EQ(points[3].id, "flow=2_mode=global_seed=1");
  EXPECT_EQ(points[11].id, "flow=4_mode=global_seed=3");
  ASSERT_EQ(points[11].values.size(), 3u);
  EXPECT_EQ(points[11].values[1].key, "cav.mode");
  EXPECT_EQ(points[11].values[1].value, "\"global\"");
}

TEST(Grid, NoGridIsOnePoint) {
  const std::vector<SweepPoint> points = ExpandGrid({});
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].id, "base");
}

TEST(Grid, LabelsUseTheWholeKeyWhenLastSegmentsClash) {
  const std::vector<GridAxis> grid = {{"control.margins.lane", {"5"}}, {"road.lane_width", {"3"}},
                                      {"sim.lane", {"1"}}};
  EXPECT_EQ(AxisLabels(grid), (std::vector<std::string>{"control.margins.lane", "lane_width", "sim.lane"}));
}

TEST(Grid, IdValuesAreFolderSafe) {
  EXPECT_EQ(IdValue("\"a b/c,d\""), "a_b_c_d");
  EXPECT_EQ(IdValue("0.25"), "0.25");
  EXPECT_EQ(IdValue("-1e+3"), "-1e+3");
}

TEST(Grid, OverridesAreFixedThenGridValues) {
  SweepSpec spec;
  spec.fixed = {{"sim.duration", "20"}};
  const SweepPoint point{"mode=single", {{"cav.mode", "\"single\""}}};
  EXPECT_EQ(PointOverrides(spec, point), (std::vector<std::string>{"sim.duration=20", "cav.mode=\"single\""}));
}

}  // namespace
}  // namespace overtake::experiments
