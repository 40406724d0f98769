// The event detector against an independent recount from trajectories. Every closed-loop
// success count comes from EventDetector, so a bug in it moves the tests that read those counts
// with it; here a small counter written from the definition in sim/events.h reads the same
// positions over time, on hand-built scenes with followers (vehicles behind the CAV when it
// leaves must never count as passed), in both directions of travel.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "sim/events.h"
#include "tests/control/scene_builders.h"

namespace overtake::sim {
namespace {

using control::DirSign;
using control::kBackward;
using control::kForward;
using control::Scene;
using control::testing::Veh;
constexpr double kRoad = 2000.0;
constexpr double kStep = 0.1;  // s, the simulation step

// A vehicle at constant speed, x(t) = x0 + DirSign(dir) speed t.
struct Mover {
  std::string id;
  int dir;
  double x0, speed;
};

using Intervals = std::vector<std::pair<double, double>>;  // [out, back) in s
using Trajectory = std::vector<std::pair<double, Scene>>;    // (time, everyone's state)

// Steps of kStep up to `duration`; the CAV is in the oncoming lane during each interval of `oncoming`.
Trajectory Drive(const Mover& cav, const Intervals& oncoming, const std::vector<Mover>& others, double duration) {
  Trajectory out;
  for (int k = 1; k * kStep <= duration + 1e-9; ++k) {
    const double t = k * kStep;
    bool opposite = false;
    for (const auto& [from, to] : oncoming) opposite = opposite || (t >= from - 1e-9 && t < to - 1e-9);
    Scene scene{Veh(cav.id, cav.dir, cav.x0 + DirSign(cav.dir) * cav.speed * t, cav.speed, opposite, true)};
    for (const Mover& m : others) scene.push_back(Veh(m.id, m.dir, m.x0 + DirSign(m.dir) * m.speed * t, m.speed));
    out.push_back({t, std::move(scene)});
  }
  return out;
}

// The recount, from the definition alone: an attempt runs from the first step the CAV is in the
// oncoming lane to the first step it is back; it passed every same-direction vehicle that was in
// its own lane with a front ahead of the CAV's front at the first step and is behind it at the
// return. "Ahead" is read on the travel axis DirSign(dir) x.
std::vector<int> RecountPassed(const Trajectory& trajectory, const std::string& cav_id) {
  auto find = [](const Scene& scene, const std::string& id) -> const control::VehicleState* {
    for (const auto& v : scene)
      if (v.id == id) return &v;
    return nullptr;
  };
  std::vector<int> passed;
  std::vector<std::string> ahead;
  bool out = false;
  for (const auto& [time, scene] : trajectory) {
    const control::VehicleState* cav = find(scene, cav_id);
    const double sign = DirSign(cav->dir);
    if (cav->opposite && !out) {
      ahead.clear();
      for (const auto& v : scene)
        if (v.id != cav_id && v.dir == cav->dir && !v.opposite && sign * v.x > sign * cav->x) ahead.push_back(v.id);
    } else if (!cav->opposite && out) {
      int n = 0;
      for (const std::string& id : ahead) {
        const control::VehicleState* v = find(scene, id);
        n += v != nullptr && sign * v->x < sign * cav->x;
      }
      passed.push_back(n);
    }
    out = cav->opposite;
  }
  return passed;
}

// The detector's attempts of the same trajectory agree with the recount, one by one.
void ExpectDetectorAgrees(const Trajectory& trajectory, const std::string& cav, const std::vector<int>& by_hand) {
  const std::vector<int> recount = RecountPassed(trajectory, cav);
  ASSERT_EQ(recount, by_hand) << "the recount disagrees with the scene's story";
  EventDetector detector(kRoad);
  for (const auto& [time, scene] : trajectory) detector.Update(time, scene);
  const std::vector<Attempt>& attempts = detector.attempts();
  ASSERT_EQ(attempts.size(), recount.size());
  for (std::size_t i = 0; i < attempts.size(); ++i) {
    SCOPED_TRACE("attempt " + std::to_string(i));
    EXPECT_EQ(attempts[i].passed, recount[i]);
    EXPECT_EQ(attempts[i].success, recount[i] > 0);
    EXPECT_EQ(attempts[i].outcome, recount[i] > 0 ? "success" : "failed");
  }
}

TEST(EventRecount, PassOneLeaderWithAFollowerBehindThenAnEmptyAttempt) {
  // CAV 20 m/s from x = 100; leader 8 m/s from 130; follower 10 m/s from 80; oncoming far.
  // Out at 0.5 s, back at 5 s: CAV 200, leader 170 (passed), follower 130 (was behind: not passed).
  // Out at 6 s, back at 8 s: nobody ahead at 6 s (leader 178 < CAV 220): passed 0.
  const Mover cav{"cav", kForward, 100.0, 20.0};
  const std::vector<Mover> others{{"leader", kForward, 130.0, 8.0}, {"follower", kForward, 80.0, 10.0},
                                  {"oncoming", kBackward, 1900.0, 10.0}};
  ExpectDetectorAgrees(Drive(cav, {{0.5, 5.0}, {6.0, 8.0}}, others, 9.0), "cav", {1, 0});
}

TEST(EventRecount, AbortWithAFollowerBehindPassesNobody) {
  // CAV 15 m/s from 100, leader 14 m/s from 140, follower 10 m/s from 90. Out 0.5 s, back 3 s:
  // CAV 145, leader 182 (still ahead), follower 120 (behind all along): passed 0, failed.
  const Mover cav{"cav", kForward, 100.0, 15.0};
  const std::vector<Mover> others{{"leader", kForward, 140.0, 14.0}, {"follower", kForward, 90.0, 10.0}};
  ExpectDetectorAgrees(Drive(cav, {{0.5, 3.0}}, others, 4.0), "cav", {0});
}

TEST(EventRecount, BackwardCavPassesOneOfTwoLeaders) {
  // B -> A (x decreasing). CAV 20 m/s from x = 1800; leaders 8 m/s from 1770 and 1700; a
  // follower 12 m/s from 1830. Out 0.5 s, back 6 s: CAV 1680, leader1 1722 (passed),
  // leader2 1652 (still ahead), follower 1758 (behind): passed 1.
  const Mover cav{"cav", kBackward, 1800.0, 20.0};
  const std::vector<Mover> others{{"leader1", kBackward, 1770.0, 8.0}, {"leader2", kBackward, 1700.0, 8.0},
                                  {"follower", kBackward, 1830.0, 12.0}, {"oncoming", kForward, 100.0, 10.0}};
  ExpectDetectorAgrees(Drive(cav, {{0.5, 6.0}}, others, 7.0), "cav", {1});
}

}  // namespace
}  // namespace overtake::sim
