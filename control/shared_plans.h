// Plan sharing over V2V (v2v.share_plans, beyond the paper, which shares only what CAVs
// sense): every CAV broadcasts the plan it applies, and a CAV that receives it predicts the
// sender by the plan instead of regressing the sender's past speeds (plan_prediction.h).
#pragma once

#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "control/scene.h"
#include "control/v2v.h"
#include "formulation/plan.h"

namespace overtake::control {

inline constexpr double kNoClaim = std::numeric_limits<double>::infinity();

// One CAV's plan as broadcast: its trajectory over the horizon on the global axis. A plan
// with no steps is a retraction: the sender applies no plan this period (a fallback, or the
// safety shield changed the decision), and its receivers predict it by regression.
struct SharedPlan {
  std::string sender;
  double time = 0.0;      // when it was made (the controller period it was decided in), s
  double dt = 0.5;        // its step Ts, s
  int dir = kForward;     // the sender's direction of travel
  double length = 5.0;    // the sender's length, m
  std::vector<double> x;      // front bumper at steps 0..H (global axis), m
  std::vector<double> speed;  // speed along its direction at steps 0..H, m/s
  std::vector<int> lane;      // physical lane at steps 0..H (PhysicalLane: 0 the A->B lane)
  // Right of way in the oncoming lane: the time of the first of the sender's consecutive
  // plans that use its oncoming lane; kNoClaim when this one does not.
  double claim_time = kNoClaim;

  bool Retracted() const { return x.empty(); }
  int Horizon() const { return static_cast<int>(x.size()) - 1; }
  // True when the plan drives in the sender's oncoming lane at some step j >= 1.
  bool UsesOncomingLane() const;
};

// The plan a CAV applies from its state at `time`: speeds u(0) = v0 (measured, >= 0),
// u(1..H) = max(0, `u`), positions by the trapezoid rule of the MI-MPC (PredictPositions along the
// direction of travel), lanes lane(0) = its lane, lane(j) = dir XOR D(j).
SharedPlan EncodePlan(const VehicleState& cav, const std::vector<double>& u, const std::vector<int>& lanes,
                      double dt, double time);

// The plan as seen at `now`, shifted by its age k = round((now - time) / dt) steps: step j
// is the plan's step j + k; past its end the last speed and lane are held and the position
// advances at that speed. A plan made after `now` is returned as it is.
SharedPlan PlanAt(const SharedPlan& plan, double now);

// True when a received plan is still used at `now`: not a retraction, and at most `max_age` old.
bool Usable(const SharedPlan& plan, double now, double max_age);

// The plan medium. Plans go out as they are made (right after the sender's decision) over
// the same links as the tracks (ChannelSettings): a plan made at t reaches the receivers
// within range (at send time) at t + delay_periods Ts, each (plan, receiver) lost with
// probability `loss`. With no delay, a CAV deciding after the sender in the same period
// already has its new plan (as it sees its turn signal, perception.h); one deciding before
// it has the plan of the last period. Each receiver keeps the newest plan it received per
// sender. Deterministic for a given seed.
class PlanChannel {
 public:
  PlanChannel(ChannelSettings settings, double period, std::uint64_t seed)
      : settings_(settings), period_(period), rng_(seed) {}
  // Sends `plan` (made at plan.time by plan.sender); sets its claim_time from the sender's
  // previous plan (kept while consecutive plans use the oncoming lane).
  void Post(SharedPlan plan);
  // Delivers to `receiver` (at `receiver_x` now) what has arrived by `now`, and returns its
  // usable plans (Usable with `max_age`) by sender, shifted to `now` (PlanAt).
  std::map<std::string, SharedPlan> Deliver(const std::string& receiver, double receiver_x, double now,
                                            double max_age);
  // The right-of-way claim of `cav`'s last posted plan (kNoClaim: none).
  double ClaimOf(const std::string& cav) const;
  // Forgets a CAV that left the road, as a sender and as a receiver.
  void Forget(const std::string& cav);
  const LinkCounts& counts() const { return counts_; }

 private:
  ChannelSettings settings_;
  double period_;
  std::mt19937_64 rng_;
  LinkCounts counts_;
  std::map<std::string, std::deque<SharedPlan>> sent_;  // by sender, newest last
  struct Inbox {
    std::map<std::string, SharedPlan> plans;    // by sender: the newest received
    std::map<std::string, double> tried;        // by sender: time of the newest plan offered (loss drawn)
  };
  std::map<std::string, Inbox> inboxes_;        // by receiver
};

}  // namespace overtake::control
