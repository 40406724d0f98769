// Hand-built SUMO scenes for the cooperative perception of the oncoming lane (issue 20): a
// rear cover that closes the chain of covers lets a cooperative CAV pass, and an oncoming HDV
// in a hole of the chain keeps it in its lane until that HDV is behind it. Each scene was
// measured first; the comments give what it measured and what the switched-off mechanism gives,
// so that each assertion is known to be able to fail.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/sim/scene_runs.h"

namespace {

using namespace overtake::test_support;  // scene runs (scene_runs.h)

std::vector<std::string> Cooperative(const std::vector<std::string>& entries, const std::vector<std::string>& more = {}) {
  return SceneSets(entries, 40, Concat({"cav.mode=\"cooperative\""}, more));
}

// The ego CAV at 50 m behind an HDV at 90 m (both 6 m/s); a second CAV at 300 m behind an HDV at
// 340 m. The ego sees the oncoming lane up to L_v = 40 x 3.2 / 0.9 = 142 m ahead (to 192 m); the
// CAV ahead covers it from 300 m on (its forward L_v) and, with rear covers, back to 150 m (its
// follower, the HDV at 90, is beyond L_s: R_v = L_s). Only with the rear cover is the chain
// 50-442 m whole.
// Measured: rear covers on: 1 attempt at 4.1 s, a success; off: no attempt in 40 s.
const std::vector<std::string> kQueueAhead = {Cav(50, 6), Hdv("ab", 90, 6), Cav(300, 6), Hdv("ab", 340, 6)};

TEST(CooperativePerceptionScenes, ARearCoverClosesTheChainAndTheEgoPasses) {
  const nlohmann::json on = Simulate("rear_on", Cooperative(kQueueAhead));
  ASSERT_FALSE(on.empty());
  ExpectAllPlacedAtStart(ReadTrajectories("rear_on"), kQueueAhead.size());
  EXPECT_EQ(on["attempts"], 1);
  EXPECT_EQ(on["successes"], 1);
  EXPECT_EQ(on["conflicts"], 0);
  EXPECT_EQ(on["cav_collisions"], 0) << on["collisions"].dump();
  const nlohmann::json off = Simulate("rear_off", Cooperative(kQueueAhead, {"cav.rear_covers=false"}));
  ASSERT_FALSE(off.empty());
  EXPECT_EQ(off["attempts"], 0);
}

// The same queue with an HDV at 275 m just behind the CAV ahead: that follower hides most of
// the other lane behind the CAV (R_v = 25 x 3.2 / 0.9 = 89 m: its rear cover runs back to 211 m),
// so the chain has a hole at 192-211 m, and in it an oncoming HDV stands at 210 m.
// Measured: the ego's sight at the first decisions is 141 m (< 160 m to the standing HDV); it
// pulls out at 34.6 s, when that HDV is behind it; without the standing HDV it pulls out at
// 16.1 s.
const std::vector<std::string> kWithOccluder = {Cav(50, 6), Hdv("ab", 90, 6), Hdv("ab", 275, 6), Cav(300, 6),
                                                Hdv("ab", 340, 6)};

double FirstPullOut(const Trajectories& t, const std::string& id) {
  for (size_t k = 0; k < t.times.size(); ++k)
    for (const Sample& v : t.scenes[k])
      if (v.id == id && v.lane == 1) return t.times[k];
  return -1;
}

TEST(CooperativePerceptionScenes, AnOncomingHdvInAHoleOfTheChainKeepsTheEgoInItsLane) {
  const std::vector<std::string> hidden = Concat(kWithOccluder, {Hdv("ba", 1790, 0)});
  const nlohmann::json m = Simulate("hole_hidden", Cooperative(hidden));
  ASSERT_FALSE(m.empty());
  EXPECT_EQ(m["cav_collisions"], 0) << m["collisions"].dump();
  EXPECT_EQ(m["conflicts"], 0);
  const Trajectories t = ReadTrajectories("hole_hidden");
  ExpectAllPlacedAtStart(t, hidden.size());
  // The HDV was hidden: the first decision's sight ends short of it.
  const auto solves = ReadCsv(TempRoot() / "hole_hidden" / "solves.csv");
  ASSERT_FALSE(solves.empty());
  EXPECT_LT(std::stod(solves.front().at("sight_m")), 160.0);
  // The ego is never in the oncoming lane with the HDV ahead of it (x = 2000 - its position).
  for (size_t k = 0; k < t.times.size(); ++k) {
    const Sample* ego = nullptr;
    const Sample* hdv = nullptr;
    for (const Sample& v : t.scenes[k]) {
      if (v.id == "cav.ab.s0") ego = &v;
      if (v.id == "hdv.ba.s5") hdv = &v;
    }
    if (ego && hdv && ego->lane == 1) {
      EXPECT_GT(ego->pos, 2000 - hdv->pos) << "at " << t.times[k] << " s";
    }
  }
  // Without the hidden HDV the same scene passes earlier: the wait was for it.
  ASSERT_FALSE(Simulate("hole_empty", Cooperative(kWithOccluder)).empty());
  const double empty = FirstPullOut(ReadTrajectories("hole_empty"), "cav.ab.s0");
  const double with_hdv = FirstPullOut(t, "cav.ab.s0");
  ASSERT_GT(empty, 0);
  EXPECT_TRUE(with_hdv < 0 || with_hdv > empty + 5) << with_hdv << " vs " << empty;
}

}  // namespace
