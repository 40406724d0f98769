#include "tests/support/random_instance.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "formulation/reachable_set.h"
#include "tests/support/infeasibility.h"
#include "tests/support/rng.h"
#include "tests/support/scenes.h"

namespace overtake::test_support {
namespace {

using formulation::Instance;
using formulation::kOncomingLane;
using formulation::kOwnLane;
using formulation::Vehicle;

double Round3(double x) { return std::round(x * 1000.0) / 1000.0; }

// Draws one scene into an instance; distances go through Far() so they scale with H.
class SceneDrawer {
 public:
  SceneDrawer(std::uint64_t seed, const RandomInstanceOptions& options)
      : rng_(seed), seed_(seed), options_(options) {
    const double seconds = options.horizon * options.dt;
    scale_ = options.scale_distances ? std::clamp(seconds / 10.0, 0.25, 1.0) : 1.0;
    in_.horizon = options.horizon;
    in_.dt = options.dt;
    in_.weights = DrawWeights();
    in_.ego.s = Round3(rng_.Uniform(0.0, 1000.0));
    in_.ego.v = Round3(rng_.Uniform(5.0, 20.0));
  }

  Instance Draw() {
    switch (options_.kind) {
      case SceneKind::kTraffic: Traffic(); break;
      case SceneKind::kInfeasible: Infeasible(); break;
      case SceneKind::kTwoLeaders: TwoLeaders(); break;
      case SceneKind::kDenseOncoming: DenseOncoming(); break;
      case SceneKind::kDensePlatoons: DensePlatoons(); break;
      case SceneKind::kCountedTraffic: CountedTraffic(); break;
    }
    if (static_cast<int>(in_.vehicles.size()) > options_.max_vehicles)
      in_.vehicles.resize(std::max(0, options_.max_vehicles));
    for (Vehicle& veh : in_.vehicles) {
      for (double& x : veh.s) x = Round3(x);
      for (double& x : veh.v) x = Round3(x);
    }
    if (options_.kind == SceneKind::kInfeasible && InfeasibilityWitness(in_) < 0)
      throw std::logic_error("RandomInstance: an infeasible-by-construction scene has no witness");
    return in_;
  }

 private:
  formulation::Weights DrawWeights() {
    WeightChoice choice = options_.weights;
    if (choice == WeightChoice::kDataSet) {
      const double r = rng_.Uniform(0.0, 1.0);
      choice = r < 0.80 ? WeightChoice::kPaper : r < 0.95 ? WeightChoice::kZeroSmooth : WeightChoice::kRandom;
    }
    switch (choice) {
      case WeightChoice::kZeroSmooth: return {1.0, 2.0, 0.0};
      case WeightChoice::kRandom:
        return {Round3(rng_.Uniform(0.5, 2.0)), Round3(rng_.Uniform(0.0, 5.0)),
                rng_.Chance(0.25) ? 0.0 : Round3(rng_.Uniform(0.0, 1.0))};
      default: return {1.0, 2.0, 0.5};
    }
  }

  // A distance drawn for a 10 s horizon, scaled to this one.
  double Far(double lo, double hi) { return scale_ * rng_.Uniform(lo, hi); }

  // Constant speed (60 %) or a linear change of up to ±1.5 m/s² for H_a = 2..8 steps.
  // kCountedTraffic holds the change for 1-4 s (2..8 steps of 0.5 s) at every Ts, so that one
  // seed's scene is the same motion whatever the step length.
  SpeedProfile DrawSpeed(double lo, double hi) {
    SpeedProfile speed{.speed = rng_.Uniform(lo, hi)};
    if (!rng_.Chance(0.6)) {
      speed.slope = rng_.Uniform(-1.5, 1.5);
      speed.hold_steps = rng_.Int(2, 8);
      if (options_.kind == SceneKind::kCountedTraffic)
        speed.hold_steps = std::max(1, static_cast<int>(std::lround(speed.hold_steps * 0.5 / in_.dt)));
    }
    return speed;
  }

  double DrawLength() { return rng_.Chance(0.1) ? std::round(rng_.Uniform(7.0, 12.0) * 10.0) / 10.0 : 5.0; }

  // A call Add(..., s0 with a draw, speed with a draw) leaves the order of the draws to the
  // compiler (gcc: right to left; clang: left to right), so every caller draws the speed into
  // a variable first, the order in which gcc drew the committed data sets.
  void Add(const std::string& id, int lane, double s0, const SpeedProfile& speed) {
    in_.vehicles.push_back(PredictedVehicle(id, lane, s0, speed, in_.horizon, in_.dt, DrawLength()));
  }

  int Budget() const { return options_.max_vehicles - static_cast<int>(in_.vehicles.size()); }

  // Own-lane leaders 15-200 m ahead, then 25-120 m apart, at 5-15 m/s (HDV mean 10 m/s).
  void Leaders(int count, double first_lo = 15.0, double first_hi = 200.0) {
    double s = in_.ego.s + Far(first_lo, first_hi);
    for (int k = 1; k <= count; ++k, s += Far(25.0, 120.0))
      Add("own.lead" + std::to_string(k), kOwnLane, s, DrawSpeed(5.0, 15.0));
  }

  // Oncoming vehicles 40-700 m ahead (at least 40 m apart) at 8-20 m/s, closing in.
  void Oncoming(int count, double lo = 40.0, double hi = 700.0) {
    std::vector<double> s;
    for (int k = 0; k < count; ++k) s.push_back(in_.ego.s + Far(lo, hi));
    std::sort(s.begin(), s.end());
    for (int k = 1; k < count; ++k) s[k] = std::max(s[k], s[k - 1] + Far(40.0, 60.0));
    for (int k = 0; k < count; ++k)
      Add("onc." + std::to_string(k + 1), kOncomingLane, s[k], DrawSpeed(8.0, 20.0));
  }

  void Traffic() {
    int left = rng_.Int(0, std::max(0, options_.max_vehicles));
    if (rng_.Chance(options_.ego_oncoming_probability)) {
      // Mid-overtake: the ego is in the oncoming lane beside a slower own-lane vehicle.
      in_.ego.lane = kOncomingLane;
      if (left > 0) {
        const double v = std::max(3.0, in_.ego.v - rng_.Uniform(2.0, 6.0));
        Add("own.beside", kOwnLane, in_.ego.s + rng_.Uniform(-12.0, 8.0), {.speed = v});
        --left;
      }
    }
    if (left > 0 && rng_.Chance(0.35)) {
      const SpeedProfile speed = DrawSpeed(5.0, 15.0);
      Add("own.follow", kOwnLane, in_.ego.s - Far(15.0, 60.0), speed);
      --left;
    }
    const int leaders = rng_.Int(0, std::min(3, left));
    const int oncoming = std::min(3, left - leaders);
    Leaders(leaders);
    Oncoming(oncoming);
    if (left - leaders - oncoming > 0) {
      const SpeedProfile speed = DrawSpeed(8.0, 20.0);
      Add("onc.behind", kOncomingLane, in_.ego.s - Far(20.0, 100.0), speed);
    }
  }

  // Exactly max_vehicles vehicles around the ego, each drawn in turn into one of four places
  // with the shares of a two-lane road seen from a vehicle that wants to pass, and there
  // uniformly in a window of the stretch it can reach within 10 s: ahead in the own lane 40 %
  // (15-250 m ahead, 5-15 m/s), oncoming ahead 35 % (40-600 m ahead, closing in at 8-20 m/s),
  // behind in the own lane 15 % (15-120 m behind) and oncoming already passed 10 % (20-150 m
  // behind). A position closer than 15 m to a vehicle of the same lane is drawn again (at most
  // 100 times); like every distance, windows and gap are scaled with the horizon, and the test
  // is made before scaling so that a seed draws the same scene at every H Ts. More vehicles
  // therefore mean denser traffic on the same stretch, not traffic further away, and the draws
  // of vehicle k do not depend on how many follow: the first n vehicles of a seed's scene are
  // that seed's scene with n. When the ego is mid-overtake (drawn first), the first vehicle is
  // the one it is passing.
  void CountedTraffic() {
    constexpr double kGap = 15.0;  // m between ŝ(0) of two vehicles of one lane, before scaling
    const int count = std::max(0, options_.max_vehicles);
    const bool mid_overtake = rng_.Chance(options_.ego_oncoming_probability);
    if (mid_overtake) in_.ego.lane = kOncomingLane;
    std::vector<std::pair<int, double>> placed;  // lane, offset from the ego before scaling
    // An offset sign * U(lo, hi), drawn again while it is within kGap of a vehicle of `lane`.
    const auto place = [&](int lane, double sign, double lo, double hi) {
      const auto taken = [&](double x) {
        return std::any_of(placed.begin(), placed.end(),
                           [&](const auto& q) { return q.first == lane && std::abs(q.second - x) < kGap; });
      };
      double x = sign * rng_.Uniform(lo, hi);
      for (int tries = 1; tries < 100 && taken(x); ++tries) x = sign * rng_.Uniform(lo, hi);
      placed.emplace_back(lane, x);
      return in_.ego.s + scale_ * x;
    };
    int leads = 0, follows = 0, aheads = 0, passeds = 0;
    for (int k = 0; k < count; ++k) {
      if (k == 0 && mid_overtake) {
        const double v = std::max(3.0, in_.ego.v - rng_.Uniform(2.0, 6.0));
        const double x = rng_.Uniform(-12.0, 8.0);
        placed.emplace_back(kOwnLane, x / scale_);
        Add("own.beside", kOwnLane, in_.ego.s + x, {.speed = v});
        continue;
      }
      const double where = rng_.Uniform(0.0, 1.0);
      if (where < 0.40) {
        const double s = place(kOwnLane, 1.0, 15.0, 250.0);
        Add("own.lead" + std::to_string(++leads), kOwnLane, s, DrawSpeed(5.0, 15.0));
      } else if (where < 0.75) {
        const double s = place(kOncomingLane, 1.0, 40.0, 600.0);
        Add("onc." + std::to_string(++aheads), kOncomingLane, s, DrawSpeed(8.0, 20.0));
      } else if (where < 0.90) {
        const double s = place(kOwnLane, -1.0, 15.0, 120.0);
        Add("own.follow" + std::to_string(++follows), kOwnLane, s, DrawSpeed(5.0, 15.0));
      } else {
        const double s = place(kOncomingLane, -1.0, 20.0, 150.0);
        Add("onc.behind" + std::to_string(++passeds), kOncomingLane, s, DrawSpeed(8.0, 20.0));
      }
    }
  }

  void Infeasible() {
    if (Budget() < 3 || seed_ % 3 == 0) {  // a third of them, by seed
      // (C1)-(C2) alone are infeasible: u(1) >= v0 + A_min Ts > v̄.
      const formulation::Limits& lim = in_.limits;
      in_.ego.v = Round3(lim.v_max - lim.a_min * in_.dt + rng_.Uniform(0.5, 5.0));
      Leaders(rng_.Int(0, std::min(2, Budget())));
      Oncoming(std::min(Budget(), rng_.Int(0, 2)));
      return;
    }
    Squeezed();
  }

  // The ego is in the oncoming lane between two own-lane vehicles whose gap is shorter than
  // the sum of their clearances, and an oncoming vehicle covers the ego's reachable
  // positions at a step j* in 1..3 (see InfeasibilityWitness).
  void Squeezed() {
    in_.ego.lane = kOncomingLane;
    in_.ego.v = Round3(rng_.Uniform(8.0, 16.0));
    const int step = rng_.Int(1, std::min(3, in_.horizon));
    const formulation::ReachableSet reach = formulation::ComputeReachableSet(in_);
    const double mid = (reach.s_min[step] + reach.s_max[step]) / 2.0;
    const double t = step * in_.dt;
    // Both own-lane vehicles at speed v, 5 + 10 + 5 v / 20 >= 17 m clearance each: a gap of
    // 20-30 m is shorter than the two together, and either one covers the ±8 m around it.
    const double v = std::max(4.0, in_.ego.v - rng_.Uniform(0.5, 4.0));
    const double gap = rng_.Uniform(20.0, 30.0);
    const double follower = mid - gap * rng_.Uniform(0.3, 0.7);
    Add("own.follow", kOwnLane, follower - v * t, {.speed = v});
    Add("own.lead1", kOwnLane, follower + gap - v * t, {.speed = v});
    // Oncoming at vq: clearance >= 15 + 0.75 vq >= 21 m, placed within ±5 m of mid at j*.
    const double vq = rng_.Uniform(8.0, 18.0);
    Add("onc.1", kOncomingLane, mid + rng_.Uniform(-5.0, 5.0) + vq * t, {.speed = vq});
    if (Budget() > 0 && rng_.Chance(0.5)) {
      const SpeedProfile speed = DrawSpeed(5.0, 15.0);
      Add("own.lead2", kOwnLane, follower + gap + Far(80.0, 150.0), speed);
    }
    if (Budget() > 0 && rng_.Chance(0.5)) {
      const SpeedProfile speed = DrawSpeed(8.0, 20.0);
      Add("onc.2", kOncomingLane, in_.ego.s + Far(250.0, 600.0), speed);
    }
  }

  // Two slow leaders with room for the ego between them, and an oncoming vehicle that meets
  // the ego about when it would be in that room: passing both in one block collides with it.
  void TwoLeaders() {
    in_.ego.v = Round3(rng_.Uniform(14.0, 20.0));
    const double v_lead = rng_.Uniform(6.0, 9.0);
    const double first = in_.ego.s + Far(25.0, 45.0);
    const double room = 2.0 * (15.0 + 5.0 * v_lead / 20.0) + Far(10.0, 40.0);
    Add("own.lead1", kOwnLane, first, {.speed = v_lead});
    Add("own.lead2", kOwnLane, first + room, {.speed = v_lead + rng_.Uniform(-0.5, 0.5)});
    // The ego (about 19 m/s) reaches the middle of the room after t = (first + room/2) / (19 - v).
    const double t = (first - in_.ego.s + room / 2.0) / (19.0 - v_lead);
    const double vq = rng_.Uniform(10.0, 18.0);
    Add("onc.1", kOncomingLane, first + room / 2.0 + v_lead * t + vq * t, {.speed = vq});
    if (Budget() > 0 && rng_.Chance(0.6)) {
      const SpeedProfile speed = DrawSpeed(8.0, 20.0);
      Add("onc.2", kOncomingLane, in_.ego.s + Far(350.0, 700.0), speed);
    }
  }

  // A slow leader and a platoon of 4-5 oncoming vehicles, 55-75 m apart except one window of
  // 110-160 m: the only chance to pass is to time that window.
  void DenseOncoming() {
    in_.ego.v = Round3(rng_.Uniform(12.0, 18.0));
    const double v_lead = rng_.Uniform(6.0, 9.0);
    Add("own.lead1", kOwnLane, in_.ego.s + Far(20.0, 40.0), {.speed = v_lead});
    const int count = std::min(Budget(), rng_.Int(4, 5));
    if (count <= 0) return;
    const int window = rng_.Int(0, count - 1);
    const double vq = rng_.Uniform(10.0, 16.0);
    double s = in_.ego.s + Far(60.0, 120.0);
    for (int k = 0; k < count; ++k) {
      Add("onc." + std::to_string(k + 1), kOncomingLane, s, {.speed = vq + rng_.Uniform(-1.0, 1.0)});
      s += k == window ? Far(110.0, 160.0) : Far(55.0, 75.0);
    }
  }

  // A queue in the own lane and a platoon in the oncoming lane, the way dense SUMO traffic
  // looks: a follower 8-25 m behind; up to 3 leaders in a queue (the first 10-40 m ahead,
  // then 10-30 m apart) at a common 3-12 m/s ±1, each braking or accelerating at up to
  // ±1.5 m/s² (stop-and-go); the rest oncoming, the first 60-300 m ahead, then 25-70 m apart
  // at 8-16 m/s ±1.5, one of them behind the ego. In a sixth of them (by draw) the ego is
  // mid-overtake beside the queue's last vehicle. Distances are not scaled: a queue is short.
  void DensePlatoons() {
    const double v_queue = rng_.Uniform(3.0, 12.0);
    auto queue_speed = [&] {
      SpeedProfile speed{.speed = std::max(0.5, v_queue + rng_.Uniform(-1.0, 1.0))};
      if (rng_.Chance(0.7)) speed.slope = rng_.Uniform(-1.5, 1.5), speed.hold_steps = rng_.Int(2, 8);
      return speed;
    };
    in_.ego.v = Round3(std::min(20.0, v_queue + rng_.Uniform(0.0, 6.0)));
    double s = in_.ego.s + rng_.Uniform(10.0, 40.0);
    if (rng_.Chance(1.0 / 6.0)) {
      in_.ego.lane = kOncomingLane;
      s = in_.ego.s + rng_.Uniform(-6.0, 6.0);
    }
    if (Budget() > 0) {
      const SpeedProfile speed = queue_speed();
      Add("own.follow", kOwnLane, in_.ego.s - rng_.Uniform(8.0, 25.0), speed);
    }
    for (int k = 1; k <= 3 && Budget() > 0; ++k, s += rng_.Uniform(10.0, 30.0))
      Add("own.lead" + std::to_string(k), kOwnLane, s, queue_speed());
    const double v_platoon = rng_.Uniform(8.0, 16.0);
    auto platoon_speed = [&] { return SpeedProfile{.speed = v_platoon + rng_.Uniform(-1.5, 1.5)}; };
    if (Budget() > 0) {
      const SpeedProfile speed = platoon_speed();
      Add("onc.behind", kOncomingLane, in_.ego.s - rng_.Uniform(15.0, 80.0), speed);
    }
    double q = in_.ego.s + rng_.Uniform(60.0, 300.0);
    for (int k = 1; Budget() > 0; ++k, q += rng_.Uniform(25.0, 70.0))
      Add("onc." + std::to_string(k), kOncomingLane, q, platoon_speed());
  }

  Rng rng_;
  std::uint64_t seed_;
  const RandomInstanceOptions& options_;
  double scale_ = 1.0;
  Instance in_;
};

}  // namespace

Instance RandomInstance(std::uint64_t seed, const RandomInstanceOptions& options) {
  if (options.horizon < 1) throw std::invalid_argument("RandomInstance: horizon must be >= 1");
  return SceneDrawer(seed, options).Draw();
}

std::string_view ToString(SceneKind kind) {
  switch (kind) {
    case SceneKind::kTraffic: return "traffic";
    case SceneKind::kInfeasible: return "infeasible";
    case SceneKind::kTwoLeaders: return "two_leaders";
    case SceneKind::kDenseOncoming: return "dense_oncoming";
    case SceneKind::kDensePlatoons: return "dense_platoons";
    case SceneKind::kCountedTraffic: return "counted_traffic";
  }
  return "unknown";
}

}  // namespace overtake::test_support
