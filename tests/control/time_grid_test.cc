// The controller stack on time grids that are not exact in binary (formulation/time_grid.h):
// controller periods Ts in {0.2, 0.3, 0.4, 0.6} s of SUMO steps of 0.05 or 0.1 s, horizons
// other than 20. Period times are made as the closed loop makes them, (n x steps per period) x
// step, and as a running sum of steps, so that ages such as 0.6 / 0.2 = 2.9999999999999996 or
// (t(7) - t(4)) / 0.3 occur. A truncated age, delay or timeout shifts a plan, a message or a
// track by one period on some pair of such times: every check below runs over all pairs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "control/perception.h"
#include "control/shared_plans.h"
#include "control/tracks.h"
#include "formulation/time_grid.h"
#include "tests/control/scene_builders.h"

namespace overtake::control {
namespace {

using formulation::WholePeriods;
using testing::Veh;

// A duration of `periods` periods as a config states it, a decimal (0.6 at Ts = 0.2 is
// 2.9999999999999996 periods), and as a product (3 x 0.1 = 0.30000000000000004): both kinds.
std::vector<double> Durations(long periods, double ts) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", static_cast<double>(periods) * ts);
  return {std::stod(text), static_cast<double>(periods) * ts};
}

constexpr int kPeriods = 60;  // period times t(0..kPeriods-1) per grid

// How period times are made: as the loop makes them (formulation::StepTime, the decimal k x
// step), as a plain product k x step, or as a running sum of steps.
enum class Clock { kDecimal, kProduct, kSummed };

struct GridCase {
  double ts, step;
  Clock clock;
};

std::string Name(const ::testing::TestParamInfo<GridCase>& info) {
  const GridCase& g = info.param;
  return "Ts" + std::to_string(static_cast<int>(g.ts * 10 + 0.5)) + "_step" +
         std::to_string(static_cast<int>(g.step * 100 + 0.5)) +
         (g.clock == Clock::kDecimal ? "_decimal" : g.clock == Clock::kProduct ? "_product" : "_summed");
}

class TimeGrid : public ::testing::TestWithParam<GridCase> {
 protected:
  void SetUp() override {
    const GridCase& g = GetParam();
    steps_per_period_ = WholePeriods(g.ts, g.step);
    double sum = 0.0;
    for (long k = 0; k < kPeriods * steps_per_period_; ++k) {
      if (k % steps_per_period_ == 0)
        t_.push_back(g.clock == Clock::kSummed    ? sum
                     : g.clock == Clock::kProduct ? static_cast<double>(k) * g.step
                                                  : formulation::StepTime(k, g.step));
      sum += g.step;
    }
  }
  double Ts() const { return GetParam().ts; }
  double T(long n) const { return t_.at(n); }

  long steps_per_period_ = 0;
  std::vector<double> t_;
};

TEST_P(TimeGrid, HasAgesThatTruncationWouldGetWrong) {
  // The premise of every other test here: on this grid, some ages are not exact.
  EXPECT_EQ(steps_per_period_, std::lround(Ts() * 100) / std::lround(GetParam().step * 100));
  int inexact = 0;
  for (long m = 0; m < kPeriods; ++m)
    for (long n = m; n < kPeriods; ++n) {
      EXPECT_EQ(WholePeriods(T(n) - T(m), Ts()), n - m) << m << " " << n;
      EXPECT_TRUE(formulation::IsWholePeriods(T(n) - T(m), Ts()));
      inexact += static_cast<long>((T(n) - T(m)) / Ts()) != n - m;
    }
  EXPECT_GT(inexact, 0);
}

TEST_P(TimeGrid, SharedPlanShiftsByItsAgeInWholePeriods) {
  const VehicleState cav = Veh("cav.ab.1", kForward, 100, 10, false, true);
  for (int horizon : {7, 20, 33}) {
    // u(j) = 10 + j: the shifted plan's first speed names the step it starts from.
    std::vector<double> u;
    for (int j = 1; j <= horizon; ++j) u.push_back(10 + j);
    for (long m = 0; m < kPeriods; m += 3) {
      const SharedPlan p = EncodePlan(cav, u, std::vector<int>(horizon, 0), Ts(), T(m));
      for (long n = m; n < std::min<long>(kPeriods, m + horizon + 3); ++n) {
        const SharedPlan now = PlanAt(p, T(n));
        const long age = std::min<long>(n - m, horizon);
        EXPECT_DOUBLE_EQ(now.speed[0], p.speed[age]) << "H " << horizon << ", made at t(" << m << "), seen at t(" << n << ")";
        EXPECT_NEAR(now.time, T(n), 1e-9);
      }
    }
  }
}

TEST_P(TimeGrid, SharedPlanIsUsableForExactlyItsMaximumAge) {
  const VehicleState cav = Veh("c", kForward, 0, 10, false, true);
  for (long periods : {1, 2, 3, 5}) {
    for (double max_age : Durations(periods, Ts())) {
      for (long m = 0; m + periods + 1 < kPeriods; ++m) {
        const SharedPlan p = EncodePlan(cav, std::vector<double>(20, 10), std::vector<int>(20, 0), Ts(), T(m));
        EXPECT_TRUE(Usable(p, T(m + periods), max_age)) << max_age << " s, made at t(" << m << ")";
        EXPECT_FALSE(Usable(p, T(m + periods + 1), max_age)) << max_age << " s, made at t(" << m << ")";
      }
    }
  }
}

TEST_P(TimeGrid, PlanChannelDeliversEachPlanExactlyDelayPeriodsLate) {
  for (int delay : {0, 1, 2, 3}) {
    ChannelSettings links;
    links.range = 1000;
    links.delay_periods = delay;
    PlanChannel channel(links, Ts(), 7);
    for (long n = 0; n < kPeriods; ++n) {
      // The sender's plan of period n drives at n m/s throughout.
      const VehicleState sender = Veh("cav.ab.1", kForward, 100, static_cast<double>(n), false, true);
      channel.Post(EncodePlan(sender, std::vector<double>(20, static_cast<double>(n)), std::vector<int>(20, 0), Ts(), T(n)));
      const std::map<std::string, SharedPlan> got = channel.Deliver("cav.ab.2", 50, T(n), 100.0);
      if (n < delay) {
        EXPECT_TRUE(got.empty()) << "delay " << delay << ", t(" << n << ")";
        continue;
      }
      ASSERT_EQ(got.count("cav.ab.1"), 1u) << "delay " << delay << ", t(" << n << ")";
      EXPECT_DOUBLE_EQ(got.at("cav.ab.1").speed[0], static_cast<double>(n - delay)) << "delay " << delay << ", t(" << n << ")";
    }
  }
}

TEST_P(TimeGrid, OccludedTrackIsKeptForExactlyItsTimeout) {
  for (long periods : {1, 3, 4}) {
    for (double timeout : Durations(periods, Ts())) {
      for (long m = 0; m + periods + 1 < kPeriods; m += 2) {
        TrackStore store;
        store.Observe(T(m), Veh("hdv.ab.1", kForward, 100, 10), 4);
        EXPECT_EQ(store.ObservedAt(T(m)).size(), 1u);
        store.Expire(T(m + periods), timeout);
        EXPECT_EQ(store.tracks().size(), 1u) << timeout << " s, seen at t(" << m << ")";
        store.Expire(T(m + periods + 1), timeout);
        EXPECT_EQ(store.tracks().size(), 0u) << timeout << " s, seen at t(" << m << ")";
      }
    }
  }
}

// Cooperative perception on the grid: `far` is out of `ego`'s sensor range, within V2V range of
// it (or only of `relay`), so ego knows it only from messages: the track's time says which
// period's message arrived.
class PerceptionOnGrid : public TimeGrid {
 protected:
  CavSettings Cooperative(double delay) const {
    CavSettings s;
    s.mode = Mode::kCooperative;
    s.comm_range = 400;
    s.v2v_delay = delay;
    return s;
  }
  // The time of the track ego knows of `id` at t(n), or -1 when it knows none.
  static double TrackTime(Perception& p, const VehicleState& ego, const std::string& id, double now) {
    for (const Track& t : p.Know(ego, now).tracks)
      if (t.state.id == id) return t.time;
    return -1.0;
  }
};

TEST_P(PerceptionOnGrid, V2VDelayIsAWholeNumberOfPeriods) {
  const VehicleState ego = Veh("cav.ab.1", kForward, 600, 0, false, true);
  const VehicleState far = Veh("cav.ab.2", kForward, 300, 0, false, true);
  for (int delay : {0, 1, 2, 3}) {
    for (double v2v_delay : Durations(delay, Ts())) {
      Perception p(Cooperative(v2v_delay), 2000, 3.2, Ts(), 11);
      for (long n = 0; n < kPeriods; ++n) {
        p.Sense(T(n), Scene{ego, far});
        const double expected = n < delay ? -1.0 : T(n - delay);
        EXPECT_EQ(TrackTime(p, ego, far.id, T(n)), expected) << v2v_delay << " s delay, t(" << n << ")";
      }
    }
  }
}

TEST_P(PerceptionOnGrid, RelayForwardsLastPeriodsMessages) {
  // far -> relay -> ego: 350 m hops within the 400 m range, 700 m end to end.
  const VehicleState ego = Veh("cav.ab.1", kForward, 1000, 0, false, true);
  const VehicleState relay = Veh("cav.ab.2", kForward, 650, 0, false, true);
  const VehicleState far = Veh("cav.ab.3", kForward, 300, 0, false, true);
  Perception p(Cooperative(0.0), 2000, 3.2, Ts(), 13);
  for (long n = 0; n < kPeriods; ++n) {
    p.Sense(T(n), Scene{ego, relay, far});
    // The relay received far's message of t(n - 1) last period and forwards it now.
    const double expected = n < 1 ? -1.0 : T(n - 1);
    EXPECT_EQ(TrackTime(p, ego, far.id, T(n)), expected) << "t(" << n << ")";
    p.Know(relay, T(n));
    p.Know(far, T(n));
  }
}

constexpr Clock kD = Clock::kDecimal, kP = Clock::kProduct, kS = Clock::kSummed;
const std::vector<GridCase> kGrids = {{0.2, 0.1, kD},  {0.3, 0.1, kD},  {0.4, 0.1, kD}, {0.6, 0.1, kD},
                                      {0.3, 0.05, kD}, {0.6, 0.05, kD}, {0.3, 0.1, kP}, {0.6, 0.05, kP},
                                      {0.3, 0.1, kS},  {0.4, 0.05, kS}, {0.6, 0.1, kS}, {0.2, 0.05, kS}};
INSTANTIATE_TEST_SUITE_P(Grids, TimeGrid, ::testing::ValuesIn(kGrids), Name);
INSTANTIATE_TEST_SUITE_P(Grids, PerceptionOnGrid, ::testing::ValuesIn(kGrids), Name);

}  // namespace
}  // namespace overtake::control
